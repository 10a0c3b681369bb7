#include "sim/physics/MeshHeader.h"
#include "core/common/Error.h"

#include <climits>
#include <cstring>
#include <sstream>
#include <vector>

namespace adarpg::sim {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw Error("object", path + ": " + why); }

/// Bytes of a PLY scalar type, 0 for a name that is not one.
int scalarBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" || type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t minBytes = 0;   ///< per element in binary: scalars, and the count of each list
  std::uint64_t minNumbers = 0; ///< per element in ASCII: one number a scalar or a list's count
};

void checkPly(const std::string& path, const std::string& head, std::uint64_t size) {
  const auto end = head.find("end_header");
  if (head.compare(0, 3, "ply") != 0) refuse(path, "not a PLY file (it does not start with 'ply')");
  if (end == std::string::npos)
    refuse(path, "no 'end_header' in the first " + std::to_string(kMeshHeadBytes) + " bytes: not a PLY header");
  const auto bodyStart = head.find('\n', end);
  if (bodyStart == std::string::npos && head.size() < size) refuse(path, "the 'end_header' line is cut off");
  const std::uint64_t body = bodyStart == std::string::npos ? 0 : size - (bodyStart + 1);
  std::istringstream lines(head.substr(0, end));
  std::string line, format;
  std::vector<Element> elements;
  int lineNo = 0;
  while (std::getline(lines, line)) {
    ++lineNo;
    std::istringstream words(line);
    std::string key;
    words >> key;
    const std::string where = "header line " + std::to_string(lineNo) + ": ";
    if (key == "format") {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        refuse(path, where + "unknown format '" + format + "'");
    } else if (key == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 19)
        refuse(path, where + "element '" + e.name + "' has no count of items ('" + count + "')");
      e.count = std::stoull(count);
      if (e.count > std::uint64_t(INT_MAX))
        refuse(path, where + "element '" + e.name + "' declares " + count + " items, more than a mesh reader can hold");
      elements.push_back(e);
    } else if (key == "property") {
      if (elements.empty()) refuse(path, where + "a property before any element");
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        if (!scalarBytes(countType) || !scalarBytes(itemType))
          refuse(path, where + "list property of unknown types '" + countType + " " + itemType + "'");
        elements.back().minBytes += std::uint64_t(scalarBytes(countType)); // a list may be empty
      } else {
        if (!scalarBytes(type)) refuse(path, where + "property of unknown type '" + type + "'");
        elements.back().minBytes += std::uint64_t(scalarBytes(type));
      }
      elements.back().minNumbers += 1;
    }
  }
  if (format.empty()) refuse(path, "the PLY header has no 'format' line");
  const bool ascii = format == "ascii";
  // The least the declared elements take; each term is kept under the file's size, so the
  // sum cannot overflow.
  std::uint64_t need = 0;
  for (const Element& e : elements) {
    if (e.count == 0) continue;
    const std::uint64_t per = ascii ? 2 * e.minNumbers : e.minBytes;
    if (per == 0)
      refuse(path, "element '" + e.name + "' declares " + std::to_string(e.count) + " items without properties");
    if (e.count > (body + 1) / per || need + e.count * per > body + 1) // +1: the last number needs no separator
      refuse(path, "the header declares " + std::to_string(e.count) + " " + e.name + " items (at least " +
                       std::to_string(per) + (ascii ? " characters" : " bytes") + " each), more than the file's " +
                       std::to_string(body) + " bytes after its header can hold (truncated or damaged)");
    need += e.count * per;
  }
}

void checkStl(const std::string& path, const std::string& head, std::uint64_t size) {
  if (size >= 84 && head.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, head.data() + 80, 4);           // little-endian, as STL is written
    if (84 + 50 * std::uint64_t(n) == size) return; // a binary STL of exactly its triangles
  }
  // Otherwise it must be ASCII STL: "solid" and text only, or VTK would read it as binary.
  const auto first = head.find_first_not_of(" \t\r\n");
  bool text = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  for (std::size_t i = 0; text && i < std::min<std::size_t>(head.size(), 4096); ++i) {
    const unsigned char c = static_cast<unsigned char>(head[i]);
    text = c == '\n' || c == '\r' || c == '\t' || (c >= 0x20 && c < 0x7f);
  }
  if (text) return;
  std::uint32_t n = 0;
  if (head.size() >= 84) std::memcpy(&n, head.data() + 80, 4);
  refuse(path, "a binary STL declaring " + std::to_string(n) + " triangles must be 84 + 50 x " + std::to_string(n) +
                   " = " + std::to_string(84 + 50 * std::uint64_t(n)) + " bytes; the file has " + std::to_string(size) +
                   " (truncated or damaged), and it is not ASCII STL either");
}

} // namespace

void checkMeshHeader(const std::string& path, const std::string& ext, const std::string& head, std::uint64_t size) {
  if (ext == "ply") checkPly(path, head, size);
  if (ext == "stl") checkStl(path, head, size);
}

} // namespace adarpg::sim
