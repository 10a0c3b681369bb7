#include "widgets/panels/PythonHighlighter.h"
#include "core/skills/SkillApi.h"

#include <QRegularExpression>

namespace adarpg::widgets {
namespace {

const QSet<QString>& keywords() {
  static const QSet<QString> k = {"False",  "None",   "True",    "and",      "as",       "assert", "async",
                                  "await",  "break",  "class",   "continue", "def",      "del",    "elif",
                                  "else",   "except", "finally", "for",      "from",     "global", "if",
                                  "import", "in",     "is",      "lambda",   "nonlocal", "not",    "or",
                                  "pass",   "raise",  "return",  "try",      "while",    "with",   "yield"};
  return k;
}

const QSet<QString>& builtins() {
  static const QSet<QString> b = {"abs", "all", "any",   "bool",  "dict",  "enumerate", "float", "int",   "len", "list",
                                  "max", "min", "print", "range", "round", "str",       "sum",   "tuple", "zip"};
  return b;
}

bool isStringPrefix(const QString& w) {
  static const QSet<QString> p = {"r", "u", "f", "b", "rb", "br", "fr", "rf"};
  return p.contains(w.toLower());
}

QTextCharFormat makeFormat(const QColor& colour, bool bold = false, bool italic = false) {
  QTextCharFormat f;
  f.setForeground(colour);
  if (bold) f.setFontWeight(QFont::Bold);
  f.setFontItalic(italic);
  return f;
}

} // namespace

const QSet<QString>& PythonHighlighter::skillNames() {
  static const QSet<QString> s = [] {
    QSet<QString> names;
    for (const std::string& n : apiNames()) names.insert(QString::fromStdString(n));
    return names;
  }();
  return s;
}

PythonHighlighter::PythonHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
  keyword_ = makeFormat(QColor(0x00, 0x33, 0x99), true);
  builtin_ = makeFormat(QColor(0x66, 0x33, 0x99));
  skill_ = makeFormat(QColor(0xc0, 0x39, 0x00), true);
  string_ = makeFormat(QColor(0x06, 0x7d, 0x17));
  comment_ = makeFormat(QColor(0x80, 0x80, 0x80), false, true);
  number_ = makeFormat(QColor(0x17, 0x50, 0xeb));
  definition_ = makeFormat(QColor(0x00, 0x62, 0x7a), true);
}

int PythonHighlighter::string(const QString& text, int start, int quote) {
  const QChar q = text.at(quote);
  const bool triple = text.mid(quote, 3) == QString(3, q);
  if (triple) {
    const int close = text.indexOf(QString(3, q), quote + 3);
    if (close < 0) {
      setFormat(start, text.size() - start, string_);
      setCurrentBlockState(q == '\'' ? InSingleTriple : InDoubleTriple);
      return text.size();
    }
    setFormat(start, close + 3 - start, string_);
    return close + 3;
  }
  int i = quote + 1;
  while (i < text.size() && text.at(i) != q) i += text.at(i) == '\\' ? 2 : 1;
  const int end = std::min<int>(i + 1, text.size()); // an unterminated string runs to the end
  setFormat(start, end - start, string_);
  return end;
}

void PythonHighlighter::highlightBlock(const QString& text) {
  static const QRegularExpression number(QStringLiteral(
      R"((0[xX][0-9a-fA-F_]+|0[oO][0-7_]+|0[bB][01_]+|(\d[\d_]*\.?[\d_]*|\.\d[\d_]*)([eE][+-]?\d+)?[jJ]?))"));
  setCurrentBlockState(Normal);
  int i = 0;
  const int prev = previousBlockState();
  if (prev == InSingleTriple || prev == InDoubleTriple) {
    const QString close(3, prev == InSingleTriple ? QChar('\'') : QChar('"'));
    const int end = text.indexOf(close);
    if (end < 0) {
      setFormat(0, text.size(), string_);
      setCurrentBlockState(prev);
      return;
    }
    setFormat(0, end + 3, string_);
    i = end + 3;
  }
  bool afterDef = false;
  while (i < text.size()) {
    const QChar c = text.at(i);
    if (c == '#') {
      setFormat(i, text.size() - i, comment_);
      return;
    }
    if (c == '\'' || c == '"') {
      i = string(text, i, i);
      if (currentBlockState() != Normal) return;
      continue;
    }
    if (c.isLetter() || c == '_') {
      int j = i + 1;
      while (j < text.size() && (text.at(j).isLetterOrNumber() || text.at(j) == '_')) ++j;
      const QString word = text.mid(i, j - i);
      if (j < text.size() && (text.at(j) == '\'' || text.at(j) == '"') && isStringPrefix(word)) {
        i = string(text, i, j);
        if (currentBlockState() != Normal) return;
        continue;
      }
      if (afterDef)
        setFormat(i, j - i, definition_);
      else if (keywords().contains(word))
        setFormat(i, j - i, keyword_);
      else if (skillNames().contains(word))
        setFormat(i, j - i, skill_);
      else if (builtins().contains(word))
        setFormat(i, j - i, builtin_);
      afterDef = word == QLatin1String("def") || word == QLatin1String("class");
      i = j;
      continue;
    }
    if (c.isDigit() || (c == '.' && i + 1 < text.size() && text.at(i + 1).isDigit())) {
      const auto m = number.match(text, i, QRegularExpression::NormalMatch,
                                  QRegularExpression::AnchorAtOffsetMatchOption);
      const int len = m.hasMatch() ? static_cast<int>(m.capturedLength()) : 1;
      setFormat(i, len, number_);
      i += len;
      continue;
    }
    if (!c.isSpace()) afterDef = false;
    ++i;
  }
}

} // namespace adarpg::widgets
