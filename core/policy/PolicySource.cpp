#include "core/policy/PolicySource.h"
#include "core/common/Error.h"
#include "core/common/PrintableText.h"

#include <QRegularExpression>
#include <QString>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>

namespace adarpg {
namespace {

enum class Encoding { Utf8, Latin1, Windows1252, Ascii };

// Windows-1252's 0x80-0x9F; 0 where the code page leaves a byte undefined.
constexpr char16_t kWindows1252High[32] = {0x20AC, 0,      0x201A, 0x0192, 0x201E, 0x2026, 0x2020, 0x2021,
                                           0x02C6, 0x2030, 0x0160, 0x2039, 0x0152, 0,      0x017D, 0,
                                           0,      0x2018, 0x2019, 0x201C, 0x201D, 0x2022, 0x2013, 0x2014,
                                           0x02DC, 0x2122, 0x0161, 0x203A, 0x0153, 0,      0x017E, 0x0178};

int lineAt(std::string_view bytes, std::size_t offset) {
  return 1 + int(std::count(bytes.begin(), bytes.begin() + std::min(offset, bytes.size()), '\n'));
}

std::string byteText(unsigned char b) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", b);
  return buf;
}

/// The encoding named on line 1 or 2 as PEP 263 reads it (line 2 only below a comment or
/// blank line 1), with the line it is on; nullopt when none is named.
std::optional<std::pair<std::string, int>> codingLine(std::string_view bytes) {
  static const QRegularExpression cookie(QStringLiteral("^[ \\t\\f]*#.*?coding[:=][ \\t]*([-\\w.]+)"));
  static const QRegularExpression blankOrComment(QStringLiteral("^[ \\t\\f]*(#.*)?$"));
  std::size_t start = 0;
  for (int line = 1; line <= 2 && start <= bytes.size(); ++line) {
    std::size_t end = bytes.find('\n', start);
    if (end == std::string_view::npos) end = bytes.size();
    // The cookie is ASCII, so reading the line as Latin-1 never fails and finds it.
    const QString text = QString::fromLatin1(bytes.data() + start, qsizetype(end - start)).remove(QLatin1Char('\r'));
    const QRegularExpressionMatch m = cookie.match(text);
    if (m.hasMatch()) return std::make_pair(m.captured(1).toStdString(), line);
    if (!blankOrComment.match(text).hasMatch()) break;
    start = end + 1;
  }
  return std::nullopt;
}

/// Python's normalisation of an encoding name (tokenizer.c: get_normal_name), widened by the
/// spellings of Windows-1252 and ASCII.
std::optional<Encoding> encodingNamed(std::string name) {
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return c == '_' ? '-' : char(std::tolower(c)); });
  const auto is = [&](const char* base) {
    const std::string b = base;
    return name == b || name.rfind(b + "-", 0) == 0;
  };
  if (is("utf-8") || name == "utf8") return Encoding::Utf8;
  if (is("latin-1") || is("iso-8859-1") || is("iso-latin-1") || name == "latin1" || name == "iso8859-1" || name == "l1")
    return Encoding::Latin1;
  if (name == "cp1252" || name == "windows-1252") return Encoding::Windows1252;
  if (name == "ascii" || name == "us-ascii") return Encoding::Ascii;
  return std::nullopt;
}

void appendUtf8(std::string& out, char32_t cp) {
  if (cp < 0x80) {
    out += char(cp);
  } else if (cp < 0x800) {
    out += char(0xC0 | (cp >> 6));
    out += char(0x80 | (cp & 0x3F));
  } else {
    out += char(0xE0 | (cp >> 12));
    out += char(0x80 | ((cp >> 6) & 0x3F));
    out += char(0x80 | (cp & 0x3F));
  }
}

} // namespace

std::string decodePolicySource(std::string_view bytes, const std::string& origin) {
  const std::string where = printable(origin);
  const bool bom = bytes.size() >= 3 && bytes.substr(0, 3) == "\xEF\xBB\xBF";
  if (bom) bytes.remove_prefix(3); // editors on some systems start every UTF-8 file with one
  Encoding encoding = Encoding::Utf8;
  std::string declared = "UTF-8";
  if (const auto named = codingLine(bytes)) {
    const auto e = encodingNamed(named->first);
    if (!e)
      throw Error("config",
                  where + ": line " + std::to_string(named->second) + " declares the encoding '" +
                      printable(named->first) +
                      "', which is not read here; save the policy as UTF-8 (or declare latin-1, cp1252 or ascii)");
    if (bom && *e != Encoding::Utf8)
      throw Error("config", where + ": it starts with a UTF-8 byte-order mark but line " +
                                std::to_string(named->second) + " declares the encoding '" + printable(named->first) +
                                "'");
    encoding = *e;
    declared = named->first;
  }
  const auto refuse = [&](std::size_t at, const std::string& why) {
    const std::size_t offset = at + (bom ? 3 : 0);
    return Error("config", where + ": byte " + std::to_string(offset) + " (line " + std::to_string(lineAt(bytes, at)) +
                               ", " + byteText(static_cast<unsigned char>(bytes[at])) + ") " + why);
  };
  switch (encoding) {
  case Encoding::Utf8:
    if (const auto bad = invalidUtf8At(bytes))
      throw refuse(*bad, "is not valid UTF-8; save the policy as UTF-8, or declare its encoding on its first line "
                         "(# -*- coding: latin-1 -*-)");
    return std::string(bytes);
  case Encoding::Ascii:
    for (std::size_t i = 0; i < bytes.size(); ++i)
      if (static_cast<unsigned char>(bytes[i]) >= 0x80)
        throw refuse(i, "is not ASCII, as line 1 or 2 declares ('" + printable(declared) + "')");
    return std::string(bytes);
  case Encoding::Latin1:
  case Encoding::Windows1252: {
    std::string out;
    out.reserve(bytes.size() + bytes.size() / 8);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      const auto b = static_cast<unsigned char>(bytes[i]);
      char32_t cp = b;
      if (encoding == Encoding::Windows1252 && b >= 0x80 && b < 0xA0) {
        cp = kWindows1252High[b - 0x80];
        if (cp == 0) throw refuse(i, "has no character in Windows-1252, as line 1 or 2 declares");
      }
      appendUtf8(out, cp);
    }
    return out;
  }
  }
  return std::string(bytes);
}

} // namespace adarpg
