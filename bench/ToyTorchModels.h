#pragma once
/// Small TorchScript modules, written in TorchScript source and saved from C++, that honour
/// the input/output contracts of SAM's image encoder and prompt decoder and of GroundingDINO
/// (see docs/perception.md). They are test and benchmark stand-ins for the real
/// models, not models: their outputs are simple functions of their inputs, chosen so that a
/// test can tell whether the backend prepared the inputs and read the outputs correctly.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace adarpg::toy {

/// Encoder: 16x16 block means of the normalised input, repeated over 256 channels:
/// 1x3x1024x1024 -> 1x256xGxG with G = 1024 / 16 = 64 (another `grid` breaks the contract on
/// purpose, for shape-error tests).
void saveSamEncoder(const std::string& path, int grid = 64);

/// Decoder: three masks in orig_im_size and their IoU predictions (0.2, 0.9, 0.5): the whole
/// image; the pixels whose centres, mapped into the resized frame, lie in the prompted box
/// (two points labelled 2 and 3) and whose embedding (channel 0) exceeds 1, i.e. pixels that
/// were bright (R > 182) in the encoder's input (empty when the labels are not 2, 3 or a
/// mask input is given); and nothing. `heightDivisor` > 1 returns masks of the wrong height.
void saveSamDecoder(const std::string& path, int heightDivisor = 1);

/// A query of the grounding stand-in: its logit for each listed token id (others -10) and its
/// normalised cxcywh box. Query 0's box is replaced by the bright region of the image (the
/// columns and rows holding a pixel with normalised red > 0).
struct DinoQuery {
  int query = 0;
  std::vector<std::pair<std::int64_t, float>> tokenLogits;
  float cx = 0.5f, cy = 0.5f, w = 0.1f, h = 0.1f;
};

/// GroundingDINO stand-in over a vocabulary of `vocabSize` ids: 900 queries whose logits
/// over the caption's tokens come from `queries` (gated by attention_mask and the diagonal of
/// text_token_mask, -100 beyond the caption), padded to `tokenColumns` (256 honours the
/// contract). Returns (pred_logits, pred_boxes), or a dict of them when `dictOutput`.
void saveGroundingDino(const std::string& path, int vocabSize, const std::vector<DinoQuery>& queries,
                       bool dictOutput = false, int tokenColumns = 256);

} // namespace adarpg::toy
