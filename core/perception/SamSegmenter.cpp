// SAM behind the Segmenter interface: the image encoder and prompt decoder as TorchScript.
#include "core/common/Error.h"
#include "core/perception/TorchModelFile.h"
#include "core/perception/TorchScriptPerception.h"

#include <filesystem>
#include <mutex>

namespace adarpg {

using namespace torchscript;

namespace {

constexpr int kSamSide = 1024;      // the encoder's square input
constexpr int kSamEmbedSide = 64;   // its 256-channel embedding grid
constexpr int kSamLowResMask = 256; // the decoder's mask_input side

} // namespace

struct SamSegmenter::Impl {
  SamConfig config;
  torch::jit::Module encoder, decoder;
  std::mutex mutex;
  std::size_t embeddedKey = 0;
  bool hasEmbedding = false;
  at::Tensor embedding;
  TorchStageTimes times;

  std::string encoderName() const { return "SAM image encoder (" + config.encoderPath + ")"; }
  std::string decoderName() const { return "SAM prompt decoder (" + config.decoderPath + ")"; }

  // The encoder's input: resize the longest side to 1024, normalise the 0-255 values with
  // SAM's pixel mean/std, and pad with zeros at the bottom and right.
  at::Tensor encoderInput(const Frame& frame, const ResizedSize& r) const {
    at::Tensor in = torch::zeros({1, 3, kSamSide, kSamSide});
    writeNormalisedChw(frame, r, {123.675f, 116.28f, 103.53f}, {58.395f, 57.12f, 57.375f}, in.data_ptr<float>(),
                       kSamSide, kSamSide, "segment");
    return in;
  }
};

SamSegmenter::SamSegmenter(SamConfig config) : impl_(std::make_unique<Impl>()) {
  impl_->config = std::move(config);
  impl_->encoder = loadModule(impl_->config.encoderPath, "SAM image encoder", "--sam-encoder");
  impl_->decoder = loadModule(impl_->config.decoderPath, "SAM prompt decoder", "--sam-decoder");
}

SamSegmenter::~SamSegmenter() = default;

std::string SamSegmenter::name() const {
  return "torchscript-sam:" + std::filesystem::path(impl_->config.encoderPath).filename().string();
}

TorchStageTimes SamSegmenter::lastTimes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->times;
}

Mask SamSegmenter::segment(const Frame& frame, const Box& box) {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mutex);
  torch::NoGradGuard noGrad;
  useThreads(d.config.threads);
  TorchStageTimes t;
  auto t0 = std::chrono::steady_clock::now();
  if (!(box.x1 > box.x0 && box.y1 > box.y0)) throw Error("segment", "the prompt box is empty");
  if (frame.width <= 0 || frame.height <= 0) throw Error("segment", "the frame is empty");
  const ResizedSize r = samResize(frame.width, frame.height, kSamSide);
  const std::size_t key = frameKey(frame);
  at::Tensor input;
  t.cached = d.hasEmbedding && key == d.embeddedKey;
  if (!t.cached) input = d.encoderInput(frame, r);
  t.preprocessMs = msSince(t0);

  t0 = std::chrono::steady_clock::now();
  if (!t.cached) {
    d.hasEmbedding = false; // a failure below leaves no stale embedding behind
    std::vector<at::Tensor> out;
    try {
      out = outputTensors(d.encoder.forward({input}), {"image_embeddings"}, d.encoderName(), "segment");
    } catch (const c10::Error& e) {
      throw Error("segment",
                  "the " + d.encoderName() + " failed on a 1x3x1024x1024 input: " + e.what_without_backtrace());
    }
    if (out.empty()) throw Error("segment", "the " + d.encoderName() + " returned nothing");
    expectShape(out[0], {1, 256, kSamEmbedSide, kSamEmbedSide}, d.encoderName(), "segment");
    d.embedding = out[0].to(torch::kFloat32).contiguous();
    d.embeddedKey = key;
    d.hasEmbedding = true;
  }
  const double encoderMs = msSince(t0);

  // The box as SAM's two corner points (labels 2 and 3) in the resized frame; no mask prompt.
  t0 = std::chrono::steady_clock::now();
  const Box rb = toResizedFrame(box, r);
  const at::Tensor coords = torch::tensor({float(rb.x0), float(rb.y0), float(rb.x1), float(rb.y1)}).view({1, 2, 2});
  const at::Tensor labels = torch::tensor({2.0f, 3.0f}).view({1, 2});
  const at::Tensor maskInput = torch::zeros({1, 1, kSamLowResMask, kSamLowResMask});
  const at::Tensor hasMask = torch::zeros({1});
  const at::Tensor origSize = torch::tensor({float(frame.height), float(frame.width)});
  t.preprocessMs += msSince(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<at::Tensor> out;
  try {
    out = outputTensors(d.decoder.forward({d.embedding, coords, labels, maskInput, hasMask, origSize}),
                        {"masks", "iou_predictions"}, d.decoderName(), "segment");
  } catch (const c10::Error& e) {
    throw Error("segment", "the " + d.decoderName() +
                               " failed on (image_embeddings, point_coords, point_labels, "
                               "mask_input, has_mask_input, orig_im_size): " +
                               e.what_without_backtrace());
  }
  t.modelMs = encoderMs + msSince(t0);

  t0 = std::chrono::steady_clock::now();
  if (out.size() < 2)
    throw Error("segment", "the " + d.decoderName() + " returned " + std::to_string(out.size()) +
                               " tensor(s); expected masks and iou_predictions");
  expectShape(out[0], {1, -1, frame.height, frame.width}, d.decoderName() + " masks", "segment");
  const std::int64_t k = out[0].size(1);
  expectShape(out[1], {1, k}, d.decoderName() + " iou_predictions", "segment");
  if (k < 1) throw Error("segment", "the " + d.decoderName() + " returned no mask");
  const at::Tensor iou = out[1][0].to(torch::kFloat32).contiguous();
  const std::int64_t best = iou.argmax().item<std::int64_t>();
  const at::Tensor logits = out[0][0][best].to(torch::kFloat32).contiguous();
  const float* l = logits.data_ptr<float>();
  Mask m;
  m.width = frame.width, m.height = frame.height;
  m.data.resize(std::size_t(logits.numel()));
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = l[i] > 0.0f ? 1 : 0;
  m.score = iou[best].item<double>();
  t.postprocessMs = msSince(t0);
  d.times = t;
  return m;
}

} // namespace adarpg
