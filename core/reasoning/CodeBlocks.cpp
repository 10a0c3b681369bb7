#include "core/reasoning/CodeBlocks.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace adarpg {
namespace {

struct Block {
  std::string language, code;
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A fence: up to three spaces, then three or more backticks or tildes. Returns its length.
std::size_t fenceAt(const std::string& line, char* mark, std::size_t* indent) {
  std::size_t i = 0;
  while (i < line.size() && i < 3 && line[i] == ' ') ++i;
  if (i >= line.size() || (line[i] != '`' && line[i] != '~')) return 0;
  const char c = line[i];
  std::size_t n = 0;
  while (i + n < line.size() && line[i + n] == c) ++n;
  if (n < 3) return 0;
  *mark = c;
  *indent = i;
  return n;
}

std::vector<Block> blocksOf(const std::string& text) {
  std::vector<Block> blocks;
  std::istringstream in(text);
  std::string line;
  bool open = false;
  char mark = 0;
  std::size_t length = 0;
  Block current;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    char m = 0;
    std::size_t indent = 0;
    const std::size_t n = fenceAt(line, &m, &indent);
    if (!open) {
      if (n == 0) continue;
      std::string info = line.substr(indent + n);
      info.erase(0, info.find_first_not_of(" \t"));
      current = {lower(info.substr(0, info.find_first_of(" \t{"))), {}};
      open = true;
      mark = m;
      length = n;
    } else if (n >= length && m == mark && line.find_first_not_of(" \t", indent + n) == std::string::npos) {
      blocks.push_back(current);
      open = false;
    } else {
      current.code += line + "\n";
    }
  }
  if (open) blocks.push_back(current);
  return blocks;
}

} // namespace

std::optional<std::string> extractPythonCode(const std::string& markdown) {
  const std::vector<Block> blocks = blocksOf(markdown);
  const Block* best = nullptr;
  for (const char* wanted : {"python", ""}) {
    for (const Block& b : blocks) {
      const bool python = b.language == "python" || b.language == "py" || b.language == "python3";
      const bool match = std::string(wanted).empty() ? b.language.empty() : python;
      if (match && (!best || b.code.size() > best->code.size())) best = &b;
    }
    if (best) break;
  }
  if (!best || best->code.find_first_not_of(" \t\n") == std::string::npos) return std::nullopt;
  return best->code;
}

} // namespace adarpg
