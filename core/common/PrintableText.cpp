#include "core/common/PrintableText.h"

#include <cstdint>
#include <cstdio>

namespace adarpg {
namespace {

/// The length of the well-formed UTF-8 sequence at `i` and its code point, or 0 when the
/// bytes there are not one (RFC 3629: no overlong forms, no surrogates, nothing past U+10FFFF).
std::size_t sequenceAt(std::string_view s, std::size_t i, char32_t* cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) {
    *cp = c;
    return 1;
  }
  std::size_t n = 0;
  char32_t v = 0, min = 0;
  if ((c & 0xE0) == 0xC0)
    n = 2, v = c & 0x1F, min = 0x80;
  else if ((c & 0xF0) == 0xE0)
    n = 3, v = c & 0x0F, min = 0x800;
  else if ((c & 0xF8) == 0xF0)
    n = 4, v = c & 0x07, min = 0x10000;
  else
    return 0;
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((b(k) & 0xC0) != 0x80) return 0;
    v = (v << 6) | (b(k) & 0x3F);
  }
  if (v < min || v > 0x10FFFF || (v >= 0xD800 && v <= 0xDFFF)) return 0;
  *cp = v;
  return n;
}

bool isBidiControl(char32_t cp) {
  return (cp >= 0x202A && cp <= 0x202E) || (cp >= 0x2066 && cp <= 0x2069) || cp == 0x200E || cp == 0x200F ||
         cp == 0x061C;
}

void appendHex(std::string& out, const char* form, unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, form, value);
  out += buf;
}

} // namespace

std::optional<std::size_t> invalidUtf8At(std::string_view text) {
  char32_t cp = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceAt(text, i, &cp);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

std::string validUtf8(std::string_view text) {
  if (!invalidUtf8At(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() + 16);
  char32_t cp = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceAt(text, i, &cp);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string printable(std::string_view text, bool keepNewlines) {
  std::string out;
  out.reserve(text.size());
  char32_t cp = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = sequenceAt(text, i, &cp);
    if (n == 0) { // a stray byte: shown as its value
      appendHex(out, "\\x%02x", static_cast<unsigned char>(text[i]));
      ++i;
      continue;
    }
    if (cp == '\n' && keepNewlines)
      out += '\n';
    else if (cp == '\t' && keepNewlines)
      out += '\t';
    else if (cp == '\n')
      out += "\\n";
    else if (cp == '\r')
      out += "\\r";
    else if (cp == '\t')
      out += "\\t";
    else if (cp == 0x1B)
      out += "\\e";
    else if (cp < 0x20 || cp == 0x7F)
      appendHex(out, "\\x%02x", static_cast<unsigned>(cp));
    else if ((cp >= 0x80 && cp < 0xA0) || isBidiControl(cp))
      appendHex(out, "\\u%04x", static_cast<unsigned>(cp));
    else
      out.append(text, i, n);
    i += n;
  }
  return out;
}

} // namespace adarpg
