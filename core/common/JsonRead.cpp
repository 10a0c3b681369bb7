#include "common/JsonRead.h"

namespace adarpg {

std::size_t jsonNestingDepth(std::string_view text, std::size_t maxDepth, std::size_t* at) {
  std::size_t depth = 0, deepest = 0;
  bool inString = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\')
        ++i; // the escaped character, a quote included, does not end the string
      else if (c == '"')
        inString = false;
      continue;
    }
    switch (c) {
    case '"': inString = true; break;
    case '[':
    case '{':
      if (++depth > deepest) deepest = depth;
      if (depth > maxDepth) {
        if (at) *at = i;
        return maxDepth + 1;
      }
      break;
    case ']':
    case '}':
      if (depth > 0) --depth; // unbalanced: the parser says so
      break;
    default: break;
    }
  }
  return deepest;
}

} // namespace adarpg
