#include "core/perception/WordPiece.h"
#include "core/common/FileRead.h"
#include "core/common/Error.h"

#include <QChar>
#include <QFile>
#include <QString>

namespace adarpg {
namespace {

// BERT's notion of whitespace, control and punctuation (its BasicTokenizer), on code points.
bool isWhitespace(char32_t c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || QChar::category(c) == QChar::Separator_Space;
}

bool isControl(char32_t c) {
  if (c == '\t' || c == '\n' || c == '\r') return false;
  const auto cat = QChar::category(c);
  return cat == QChar::Other_Control || cat == QChar::Other_Format;
}

bool isPunctuation(char32_t c) {
  // Every ASCII non-letter, non-digit symbol counts ("$", "^", "`"), as BERT does.
  if ((c >= 33 && c <= 47) || (c >= 58 && c <= 64) || (c >= 91 && c <= 96) || (c >= 123 && c <= 126)) return true;
  switch (QChar::category(c)) {
  case QChar::Punctuation_Connector:
  case QChar::Punctuation_Dash:
  case QChar::Punctuation_Open:
  case QChar::Punctuation_Close:
  case QChar::Punctuation_InitialQuote:
  case QChar::Punctuation_FinalQuote:
  case QChar::Punctuation_Other: return true;
  default: return false;
  }
}

bool isCjk(char32_t c) {
  return (c >= 0x4E00 && c <= 0x9FFF) || (c >= 0x3400 && c <= 0x4DBF) || (c >= 0x20000 && c <= 0x2A6DF) ||
         (c >= 0x2A700 && c <= 0x2B73F) || (c >= 0x2B740 && c <= 0x2B81F) || (c >= 0x2B820 && c <= 0x2CEAF) ||
         (c >= 0xF900 && c <= 0xFAFF) || (c >= 0x2F800 && c <= 0x2FA1F);
}

std::string utf8(const std::u32string& s) { return QString::fromUcs4(s.data(), qsizetype(s.size())).toStdString(); }

std::u32string codePoints(const QString& s) {
  const QList<uint> v = s.toUcs4();
  return std::u32string(v.begin(), v.end());
}

} // namespace

WordPieceTokenizer WordPieceTokenizer::fromFile(const std::string& vocabPath) {
  QFile f(QString::fromStdString(vocabPath));
  if (!f.exists()) throw Error("config", "the BERT vocabulary file does not exist: " + vocabPath);
  // Read line by line below: a FIFO or a device there would hang it or never end.
  checkRegularFile(vocabPath, kMaxTextFileBytes, "a BERT vocabulary", "config");
  if (!f.open(QIODevice::ReadOnly)) throw Error("config", "cannot read the BERT vocabulary file " + vocabPath);
  std::vector<std::string> vocab;
  while (!f.atEnd()) {
    QByteArray line = f.readLine();
    while (line.endsWith('\n') || line.endsWith('\r')) line.chop(1);
    vocab.push_back(line.toStdString());
  }
  return WordPieceTokenizer(std::move(vocab), vocabPath);
}

WordPieceTokenizer::WordPieceTokenizer(std::vector<std::string> vocab, const std::string& source)
    : vocab_(std::move(vocab)) {
  // A trailing empty line is the file's last newline, not a token.
  while (!vocab_.empty() && vocab_.back().empty()) vocab_.pop_back();
  if (vocab_.empty()) throw Error("config", "the BERT vocabulary " + source + " is empty");
  for (std::size_t i = 0; i < vocab_.size(); ++i) {
    if (!ids_.emplace(vocab_[i], std::int64_t(i)).second)
      throw Error("config", "the BERT vocabulary " + source + " lists '" + vocab_[i] + "' twice (lines " +
                                std::to_string(ids_[vocab_[i]] + 1) + " and " + std::to_string(i + 1) + ")");
  }
  cls_ = idOf("[CLS]"), sep_ = idOf("[SEP]"), unk_ = idOf("[UNK]"), pad_ = idOf("[PAD]");
  for (const auto& [name, id] : {std::pair{"[CLS]", cls_}, {"[SEP]", sep_}, {"[UNK]", unk_}, {"[PAD]", pad_}})
    if (id < 0)
      throw Error("config", "the BERT vocabulary " + source + " has no " + name + " token: is it a BERT vocab.txt?");
}

std::int64_t WordPieceTokenizer::idOf(const std::string& token) const {
  const auto it = ids_.find(token);
  return it == ids_.end() ? -1 : it->second;
}

std::vector<std::string> WordPieceTokenizer::basicTokens(const std::string& text) {
  // Clean, space out CJK characters, lower-case and strip accents (uncased BERT), then split
  // at whitespace and around every punctuation mark.
  std::u32string cleaned;
  for (char32_t c : codePoints(QString::fromStdString(text))) {
    if (c == 0 || c == 0xFFFD || isControl(c)) continue;
    if (isWhitespace(c))
      cleaned += U' ';
    else if (isCjk(c))
      cleaned += std::u32string{U' ', c, U' '};
    else
      cleaned += c;
  }
  const QString lowered = QString::fromUcs4(cleaned.data(), qsizetype(cleaned.size())).toLower();
  std::u32string plain;
  for (char32_t c : codePoints(lowered.normalized(QString::NormalizationForm_D)))
    if (QChar::category(c) != QChar::Mark_NonSpacing) plain += c;

  std::vector<std::string> out;
  std::u32string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(utf8(word));
    word.clear();
  };
  for (char32_t c : plain) {
    if (c == U' ') {
      flush();
    } else if (isPunctuation(c)) {
      flush();
      out.push_back(utf8(std::u32string(1, c)));
    } else {
      word += c;
    }
  }
  flush();
  return out;
}

std::vector<std::string> WordPieceTokenizer::tokenize(const std::string& text) const {
  constexpr std::size_t kMaxCharsPerWord = 100;
  std::vector<std::string> out;
  for (const std::string& word : basicTokens(text)) {
    const std::u32string cps = codePoints(QString::fromStdString(word));
    if (cps.size() > kMaxCharsPerWord) {
      out.push_back("[UNK]");
      continue;
    }
    std::vector<std::string> pieces;
    std::size_t start = 0;
    bool bad = false;
    while (start < cps.size()) {
      // Longest vocabulary entry from `start`; later pieces carry the "##" prefix.
      std::size_t end = cps.size();
      std::string match;
      for (; end > start; --end) {
        std::string piece = utf8(cps.substr(start, end - start));
        if (start > 0) piece = "##" + piece;
        if (ids_.count(piece)) {
          match = std::move(piece);
          break;
        }
      }
      if (match.empty()) {
        bad = true;
        break;
      }
      pieces.push_back(std::move(match));
      start = end;
    }
    if (bad)
      out.push_back("[UNK]");
    else
      out.insert(out.end(), pieces.begin(), pieces.end());
  }
  return out;
}

std::vector<std::int64_t> WordPieceTokenizer::encode(const std::string& text) const {
  std::vector<std::int64_t> ids{cls_};
  for (const std::string& t : tokenize(text)) ids.push_back(idOf(t)); // every token is in the vocab or [UNK]
  ids.push_back(sep_);
  return ids;
}

} // namespace adarpg
