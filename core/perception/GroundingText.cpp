#include "core/perception/GroundingText.h"

#include <QString>

#include <algorithm>

namespace adarpg {

std::string groundingCaption(const std::string& text) {
  std::string c = QString::fromStdString(text).toLower().trimmed().toStdString();
  if (c.empty() || c.back() != '.') c += " .";
  return c;
}

GroundingTextInputs groundingTextInputs(const WordPieceTokenizer& tok, const std::string& caption) {
  GroundingTextInputs in;
  in.inputIds = tok.encode(caption);
  const std::size_t n = in.inputIds.size();
  const std::int64_t dot = tok.idOf("."), question = tok.idOf("?");
  auto special = [&](std::int64_t id) {
    return id == tok.clsId() || id == tok.sepId() || (dot >= 0 && id == dot) || (question >= 0 && id == question);
  };
  in.positionIds.assign(n, 0);
  in.selfAttention.assign(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) in.selfAttention[i * n + i] = 1;
  // Each phrase (the tokens after one special token up to and including the next) attends
  // only within itself and counts its positions from 0, so phrases do not read each other.
  std::size_t previous = 0;
  for (std::size_t col = 0; col < n; ++col) {
    if (!special(in.inputIds[col])) continue;
    if (col != 0 && col != n - 1) {
      for (std::size_t r = previous + 1; r <= col; ++r) {
        for (std::size_t c = previous + 1; c <= col; ++c) in.selfAttention[r * n + c] = 1;
        in.positionIds[r] = std::int64_t(r - previous - 1);
      }
    }
    previous = col;
  }
  // The official code builds the masks on the whole caption and then keeps the first 256.
  const std::size_t m = std::min<std::size_t>(n, kGroundingMaxTokens);
  if (m < n) {
    std::vector<std::uint8_t> cut(m * m);
    for (std::size_t r = 0; r < m; ++r)
      std::copy_n(in.selfAttention.begin() + std::ptrdiff_t(r * n), m, cut.begin() + std::ptrdiff_t(r * m));
    in.selfAttention = std::move(cut);
    in.inputIds.resize(m);
    in.positionIds.resize(m);
  }
  in.tokenMask.assign(m, 1);
  return in;
}

std::string groundingPhrase(const WordPieceTokenizer& tok, const GroundingTextInputs& text,
                            const std::vector<float>& scores, double textThreshold) {
  const std::int64_t dot = tok.idOf("."), question = tok.idOf("?");
  std::string phrase;
  const std::size_t n = std::min(text.size(), scores.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t id = text.inputIds[i];
    if (!(scores[i] > textThreshold)) continue;
    if (id == tok.clsId() || id == tok.sepId() || id == tok.padId() || id == dot || id == question) continue;
    const std::string& t = tok.tokenOf(id);
    if (t.rfind("##", 0) == 0) {
      phrase += t.substr(2);
    } else {
      const bool tight = t == "," || t == "!" || t == "'";
      if (!phrase.empty() && !tight) phrase += ' ';
      phrase += t;
    }
  }
  return phrase;
}

} // namespace adarpg
