// GroundingDINO behind the Grounder interface: one TorchScript module and a BERT vocabulary.
#include "core/common/Error.h"
#include "core/perception/GroundingText.h"
#include "core/perception/TorchModelFile.h"
#include "core/perception/TorchScriptPerception.h"

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <optional>

namespace adarpg {

using namespace torchscript;

namespace {

constexpr std::int64_t kQueries = 900; // GroundingDINO's object queries

} // namespace

struct GroundingDinoGrounder::Impl {
  GroundingDinoConfig config;
  torch::jit::Module model;
  std::optional<WordPieceTokenizer> tokenizer;
  std::mutex mutex;
  TorchStageTimes times;

  std::string modelName() const { return "GroundingDINO model (" + config.modelPath + ")"; }
};

GroundingDinoGrounder::GroundingDinoGrounder(GroundingDinoConfig config) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.config = std::move(config);
  if (!(d.config.boxThreshold >= 0 && d.config.boxThreshold < 1) ||
      !(d.config.textThreshold >= 0 && d.config.textThreshold < 1))
    throw Error("config", "the GroundingDINO box and text thresholds must lie in [0, 1)");
  if (d.config.shortSide <= 0 || d.config.maxSide < 0)
    throw Error("config", "the GroundingDINO resize sides must be positive");
  if (d.config.vocabPath.empty())
    throw Error("config", "the BERT vocabulary of GroundingDINO is not set (--bert-vocab FILE)");
  d.tokenizer = WordPieceTokenizer::fromFile(d.config.vocabPath);
  d.model = loadModule(d.config.modelPath, "GroundingDINO", "--grounding-dino");
}

GroundingDinoGrounder::~GroundingDinoGrounder() = default;

std::string GroundingDinoGrounder::name() const {
  return "torchscript-groundingdino:" + std::filesystem::path(impl_->config.modelPath).filename().string();
}

TorchStageTimes GroundingDinoGrounder::lastTimes() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->times;
}

std::vector<Box> GroundingDinoGrounder::ground(const Frame& frame, const std::string& text) {
  Impl& d = *impl_;
  std::lock_guard<std::mutex> lock(d.mutex);
  torch::NoGradGuard noGrad;
  useThreads(d.config.threads);
  TorchStageTimes t;
  auto t0 = std::chrono::steady_clock::now();
  if (frame.width <= 0 || frame.height <= 0) throw Error("ground", "the frame is empty");

  // Image: official inference resize, 0-1 values, ImageNet mean/std; a batch of one needs no padding.
  const ResizedSize r = groundingDinoResize(frame.width, frame.height, d.config.shortSide, d.config.maxSide);
  const at::Tensor image = torch::empty({1, 3, r.height, r.width});
  writeNormalisedChw(frame, r, {0.485f * 255, 0.456f * 255, 0.406f * 255}, {0.229f * 255, 0.224f * 255, 0.225f * 255},
                     image.data_ptr<float>(), r.width, r.height, "ground");

  // Text: the caption's tokens with the phrase-wise masks of the official export.
  const GroundingTextInputs txt = groundingTextInputs(*d.tokenizer, groundingCaption(text));
  const auto n = std::int64_t(txt.size());
  auto longs = [](const std::vector<std::int64_t>& v, c10::IntArrayRef shape) {
    return torch::from_blob(const_cast<std::int64_t*>(v.data()), shape, torch::kInt64).clone();
  };
  auto bools = [](const std::vector<std::uint8_t>& v, c10::IntArrayRef shape) {
    return torch::from_blob(const_cast<std::uint8_t*>(v.data()), shape, torch::kUInt8).to(torch::kBool);
  };
  const at::Tensor inputIds = longs(txt.inputIds, {1, n});
  const at::Tensor tokenMask = bools(txt.tokenMask, {1, n});
  const at::Tensor positionIds = longs(txt.positionIds, {1, n});
  const at::Tensor tokenTypes = torch::zeros({1, n}, torch::kInt64);
  const at::Tensor selfAttention = bools(txt.selfAttention, {1, n, n});
  t.preprocessMs = msSince(t0);

  t0 = std::chrono::steady_clock::now();
  std::vector<at::Tensor> out;
  try {
    out = outputTensors(d.model.forward({image, inputIds, tokenMask, positionIds, tokenTypes, selfAttention}),
                        {"pred_logits", "pred_boxes"}, d.modelName(), "ground");
  } catch (const c10::Error& e) {
    throw Error("ground", "the " + d.modelName() + " failed on (image 1x3x" + std::to_string(r.height) + "x" +
                              std::to_string(r.width) +
                              ", input_ids, attention_mask, position_ids, token_type_ids, "
                              "text_token_mask): " +
                              e.what_without_backtrace());
  }
  t.modelMs = msSince(t0);

  t0 = std::chrono::steady_clock::now();
  if (out.size() < 2)
    throw Error("ground", "the " + d.modelName() + " returned " + std::to_string(out.size()) +
                              " tensor(s); expected pred_logits and pred_boxes");
  expectShape(out[0], {1, kQueries, kGroundingMaxTokens}, d.modelName() + " pred_logits", "ground");
  expectShape(out[1], {1, kQueries, 4}, d.modelName() + " pred_boxes", "ground");
  // Only the caption's own token columns count; the rest are padding.
  const at::Tensor prob = out[0][0].slice(1, 0, n).to(torch::kFloat32).sigmoid().contiguous();
  const at::Tensor boxes = out[1][0].to(torch::kFloat32).contiguous();
  const auto pa = prob.accessor<float, 2>();
  const auto ba = boxes.accessor<float, 2>();
  std::vector<Box> found;
  std::vector<float> scores(std::size_t(n), 0.0f);
  for (std::int64_t q = 0; q < kQueries; ++q) {
    float best = 0;
    for (std::int64_t j = 0; j < n; ++j) best = std::max(best, scores[std::size_t(j)] = pa[q][j]);
    if (!(best > d.config.boxThreshold)) continue;
    Box b = boxFromNormalisedCxcywh(ba[q][0], ba[q][1], ba[q][2], ba[q][3], frame.width, frame.height);
    if (b.area() <= 0) continue; // wholly outside the image
    b.score = best;
    b.phrase = groundingPhrase(*d.tokenizer, txt, scores, d.config.textThreshold);
    found.push_back(std::move(b));
  }
  std::stable_sort(found.begin(), found.end(), [](const Box& a, const Box& b) { return a.score > b.score; });
  t.postprocessMs = msSince(t0);
  d.times = t;
  return found;
}

} // namespace adarpg
