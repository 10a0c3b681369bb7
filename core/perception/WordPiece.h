#pragma once
/// BERT (uncased) WordPiece tokenisation from a vocab.txt, as GroundingDINO's text encoder
/// expects it: basic tokenisation (clean, lower case, strip accents, split on whitespace and
/// punctuation, CJK characters on their own), then greedy longest-match-first WordPiece with
/// "##" continuations; a word with no full match, or longer than 100 characters, is [UNK].
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace adarpg {

class WordPieceTokenizer {
public:
  /// Reads one token a line; the line number (from 0) is the token id. Throws
  /// adarpg::Error("config", ...) naming the file when it cannot be read, is empty, has a
  /// token twice, or lacks [CLS], [SEP], [UNK] or [PAD].
  static WordPieceTokenizer fromFile(const std::string& vocabPath);
  /// The same from tokens in id order; `source` names them in errors.
  WordPieceTokenizer(std::vector<std::string> vocab, const std::string& source);

  /// Basic tokenisation alone: lower-cased, accent-free words and punctuation marks.
  static std::vector<std::string> basicTokens(const std::string& text);
  /// WordPiece tokens of `text` (no [CLS]/[SEP]).
  std::vector<std::string> tokenize(const std::string& text) const;
  /// Ids of [CLS] + tokenize(text) + [SEP].
  std::vector<std::int64_t> encode(const std::string& text) const;

  /// The id of `token`, or -1 when it is not in the vocabulary.
  std::int64_t idOf(const std::string& token) const;
  /// The token of `id`; throws std::out_of_range for an id outside the vocabulary.
  const std::string& tokenOf(std::int64_t id) const { return vocab_.at(std::size_t(id)); }
  std::size_t size() const { return vocab_.size(); }

  std::int64_t clsId() const { return cls_; }
  std::int64_t sepId() const { return sep_; }
  std::int64_t unkId() const { return unk_; }
  std::int64_t padId() const { return pad_; }

private:
  std::vector<std::string> vocab_;
  std::unordered_map<std::string, std::int64_t> ids_;
  std::int64_t cls_ = -1, sep_ = -1, unk_ = -1, pad_ = -1;
};

} // namespace adarpg
