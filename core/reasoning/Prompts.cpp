#include "core/reasoning/Prompts.h"
#include "core/common/FileRead.h"
#include "core/common/Error.h"

#include <QDir>
#include <QFile>

#include <sstream>

namespace adarpg {
namespace {

std::string readPrompt(const QString& path) {
  try {
    return readRegularFile(path.toStdString(), kMaxTextFileBytes, "a prompt", "config");
  } catch (const Error& e) {
    throw Error("config", std::string("the prompt: ") + e.what());
  }
}

std::string trimmedLines(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

} // namespace

Prompt parsePrompt(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line, system, user;
  std::string* section = nullptr;
  bool sawSystem = false, sawUser = false;
  while (std::getline(in, line)) {
    std::string bare = line;
    if (!bare.empty() && bare.back() == '\r') bare.pop_back();
    if (bare == "[system]") {
      section = &system;
      sawSystem = true;
    } else if (bare == "[user]") {
      section = &user;
      sawUser = true;
    } else if (section) {
      *section += bare + "\n";
    }
  }
  if (!sawSystem || !sawUser)
    throw Error("config", "the prompt " + origin + " needs a [system] and a [user] section, each on a line of its own");
  Prompt p{trimmedLines(system), trimmedLines(user)};
  if (p.system.empty() || p.user.empty())
    throw Error("config", "the prompt " + origin + " has an empty [system] or [user] section");
  return p;
}

PromptSet loadPrompts(const std::string& dir) {
  const QString base = dir.empty() ? QStringLiteral(":/prompts") : QString::fromStdString(dir);
  const auto load = [&](const char* name) {
    const QString path = QDir(base).filePath(QString::fromLatin1(name));
    return parsePrompt(readPrompt(path), path.toStdString());
  };
  return {load("part_description.txt"), load("code_generation.txt")};
}

std::string fillPrompt(std::string tmpl, const std::map<std::string, std::string>& values) {
  for (const auto& [name, value] : values) {
    const std::string key = "{" + name + "}";
    for (std::size_t at = 0; (at = tmpl.find(key, at)) != std::string::npos; at += value.size())
      tmpl.replace(at, key.size(), value);
  }
  return tmpl;
}

} // namespace adarpg
