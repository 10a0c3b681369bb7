#pragma once
/// Grounding and segmentation by the real models exported to TorchScript (libtorch, CPU):
/// GroundingDINO for text -> boxes and SAM (image encoder + prompt decoder) for box -> mask.
/// The model files are the user's (see docs/perception.md for the export); this
/// header keeps torch out of its includers.
#include "core/perception/Grounding.h"

#include <memory>
#include <string>

namespace adarpg {

/// Wall time of the last call, split where the model runs.
struct TorchStageTimes {
  double preprocessMs = 0;  ///< image resize, normalisation, tokens, tensors
  double modelMs = 0;       ///< the TorchScript forward passes
  double postprocessMs = 0; ///< thresholds, coordinates, phrases, masks
  bool cached = false;      ///< SAM: the image embedding of this frame was reused
};

struct SamConfig {
  std::string encoderPath; ///< image encoder: 1x3x1024x1024 -> 1x256x64x64
  std::string decoderPath; ///< prompt decoder of SAM's ONNX export, traced to TorchScript
  int threads = 0;         ///< torch intra-op threads; 0 leaves the process setting alone
};

/// SAM prompted by a box: the frame's longest side resized to 1024 (bilinear), normalised
/// with ImageNet mean/std on 0-255 values and zero-padded bottom/right; the box corners in
/// that resized frame with labels 2 and 3, no mask input; of the decoder's masks (logits
/// thresholded at 0, in the frame's size) the one with the highest predicted IoU, whose
/// IoU is the mask's score. The embedding of the last frame is kept, so a new box on the
/// same frame runs only the decoder. Throws adarpg::Error("config", ...) naming the file
/// when a model cannot be loaded, and Error("segment", ...) naming the expected shape when
/// a model's output does not have it.
class SamSegmenter : public Segmenter {
public:
  explicit SamSegmenter(SamConfig config);
  ~SamSegmenter() override;
  std::string name() const override;
  Mask segment(const Frame& frame, const Box& box) override;
  TorchStageTimes lastTimes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct GroundingDinoConfig {
  std::string modelPath;       ///< GroundingDINO traced to TorchScript (six inputs, see the .md)
  std::string vocabPath;       ///< BERT-base-uncased vocab.txt
  double boxThreshold = 0.35;  ///< a query is kept when its best token probability exceeds this
  double textThreshold = 0.25; ///< a token is in the query's phrase when its probability exceeds this
  int shortSide = 800;         ///< official inference resize: shorter side 800 ...
  int maxSide = 1333;          ///< ... unless the longer side would pass 1333
  int threads = 0;             ///< torch intra-op threads; 0 leaves the process setting alone
};

/// GroundingDINO: the text prepared as the official inference does (groundingCaption,
/// groundingTextInputs), the image resized by groundingDinoResize (bilinear) and normalised
/// with ImageNet mean/std on 0-1 values; of the 900 queries, those whose best token
/// probability (sigmoid of the logits over the caption's tokens) exceeds the box threshold,
/// as boxes in the frame's pixels, best first, with the phrase of their tokens above the
/// text threshold. Errors as SamSegmenter's, with stage "ground".
class GroundingDinoGrounder : public Grounder {
public:
  explicit GroundingDinoGrounder(GroundingDinoConfig config);
  ~GroundingDinoGrounder() override;
  std::string name() const override;
  std::vector<Box> ground(const Frame& frame, const std::string& text) override;
  TorchStageTimes lastTimes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace adarpg
