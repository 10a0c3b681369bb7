#pragma once
/// The text side of GroundingDINO, without torch: the caption as the official inference
/// code prepares it, its token ids, the phrase-wise self-attention mask and position ids of
/// the official export, and phrases recovered from the tokens a query scores highly.
#include "core/perception/WordPiece.h"

#include <cstdint>
#include <string>
#include <vector>

namespace adarpg {

/// GroundingDINO's text length: token ids, logits and masks have at most this many columns.
inline constexpr int kGroundingMaxTokens = 256;

/// Lower-cased, trimmed, and ended with " ." when it does not end with "." already
/// ("The Lid" -> "the lid .").
std::string groundingCaption(const std::string& text);

/// The inputs of the text encoder for one caption, N tokens (N <= kGroundingMaxTokens).
struct GroundingTextInputs {
  std::vector<std::int64_t> inputIds;    ///< [CLS] caption tokens [SEP]
  std::vector<std::uint8_t> tokenMask;   ///< N ones (one caption, no padding)
  std::vector<std::int64_t> positionIds; ///< restart at 0 after each phrase separator
  /// N x N row-major: a token attends to the tokens of its own phrase (the phrase and the
  /// separator that ends it); [CLS] and a final [SEP] attend only to themselves.
  std::vector<std::uint8_t> selfAttention;
  std::size_t size() const { return inputIds.size(); }
};

/// Tokenises `caption` (already prepared by groundingCaption) and builds the masks the way
/// the official `generate_masks_with_special_tokens_and_transfer_map` does, with [CLS],
/// [SEP], "." and "?" as the special tokens; truncated to kGroundingMaxTokens afterwards.
GroundingTextInputs groundingTextInputs(const WordPieceTokenizer& tok, const std::string& caption);

/// The phrase of the tokens whose score exceeds `textThreshold` (scores[i] is token i's
/// probability), in caption order: word pieces joined ("##" continuations glued on), special
/// tokens and phrase separators left out, no space before punctuation. Empty when none.
std::string groundingPhrase(const WordPieceTokenizer& tok, const GroundingTextInputs& text,
                            const std::vector<float>& scores, double textThreshold);

} // namespace adarpg
