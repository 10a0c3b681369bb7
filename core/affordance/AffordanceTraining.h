#pragma once
/// Training of the PointNet++ part affordance model on a labelled part set: seeded,
/// deterministic with one compute thread, with an atomic checkpoint after every epoch and
/// the loss curve as CSV.
#include "core/affordance/LabelledPart.h"
#include "core/affordance/PointNet2.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace adarpg {

struct TrainingOptions {
  int epochs = 8;
  int batch = 8;
  int points = 2048;          ///< every cloud is resampled to this many points per step
  float learningRate = 5e-3f; ///< Adam's starting rate; see scheduledLearningRate()
  std::uint64_t seed = 1;     ///< initial weights, shuffling and resampling
  /// Weight of the positive points' BCE terms; 0 (the default): balancedPositiveWeight() of
  /// the training set, so that the part model and the whole-object baseline (0.6% positives)
  /// handle their class imbalance by the same rule; 1: plain BCE.
  float positiveWeight = 0.0f;
  std::string checkpoint;                           ///< weights written (atomically) after every epoch; required
  std::string lossCsv;                              ///< "epoch,step,loss" per step plus one "epoch,mean" line per epoch
  std::string note;                                 ///< stored with the weights
  std::function<void(const std::string&)> progress; ///< one line per report, may be empty
};

struct TrainingResult {
  float positiveWeight = 1.0f;  ///< the weight the positive terms had
  std::vector<float> stepLoss;  ///< every optimiser step, in order
  std::vector<float> epochLoss; ///< mean per epoch
  double seconds = 0;
};

/// sqrt(negatives / positives) over every label of `parts` (1 when either class is absent):
/// halfway, on a log scale, between plain BCE and full class balancing. Full balancing moves
/// the 0.5 threshold to the base rate and over-segments; F1 is best at a threshold below 0.5.
float balancedPositiveWeight(const std::vector<LabelledPart>& parts);

/// The rate of optimiser step `step` (0-based) of `total`: a half cosine from `base` at the
/// first step down to base / 20 at the last, so that the last epochs settle what the first
/// ones found instead of jumping around it at the full rate.
float scheduledLearningRate(float base, int step, int total);

/// Trains `net` on `parts` (each with labels; clouds of any size, resampled). Throws
/// adarpg::Error("train", ...) for an empty set, a part without labels or an unwritable file.
TrainingResult trainAffordance(PointNet2& net, const std::vector<LabelledPart>& parts, const TrainingOptions& options);

/// Point-wise F1 of `scores` >= threshold against `labels` (only where `mask` is 1 when
/// a mask is given). True positives, false positives and false negatives are summed by the
/// caller across parts through F1Counts.
struct F1Counts {
  std::size_t tp = 0, fp = 0, fn = 0;
  void add(const std::vector<float>& scores, const std::vector<std::uint8_t>& labels, float threshold = 0.5f,
           const std::vector<std::uint8_t>* mask = nullptr);
  /// 2TP / (2TP + FP + FN); 1 when there is nothing to find and nothing was found.
  double f1() const;
};

} // namespace adarpg
