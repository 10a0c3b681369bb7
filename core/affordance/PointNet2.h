#pragma once
/// PointNet++ (single-scale grouping) part segmentation in libtorch, predicting the
/// per-point actionability V(O_i, p_i) in [0, 1]. Torch stays behind a pimpl: this header
/// includes none of it.
///
/// Architecture: where2act's single-scale-grouping layout (four set-abstraction levels at
/// 1024/256/64/16 centres, 32 neighbours, four feature-propagation levels) with narrower
/// layers, so that one CPU core trains it in minutes (see docs/affordance.md):
///   input: the cloud turned into its view frame (ViewFrame.h), centred on its
///          bounding-box centre and scaled into the unit sphere; the input features are
///          xyz, the unit normal and the unit direction toward the camera in that frame,
///          and the part's size (the log of the unit sphere's radius in metres), the same
///          for every point (where2act: xyz alone; see docs/affordance.md for why),
///          so 3 + 10 channels into the first level
///   SA1 1024 centres, r 0.1, 32 neighbours, MLP  13 -> 16, 16, 32
///   SA2  256 centres, r 0.2, 32 neighbours, MLP  35 -> 32, 32, 64
///   SA3   64 centres, r 0.4, 32 neighbours, MLP  67 -> 64, 64, 128
///   SA4   16 centres, r 0.8, 32 neighbours, MLP 131 -> 128, 128, 128
///   FP4 256 -> 128, 128;  FP3 192 -> 128, 128;  FP2 160 -> 128, 64;  FP1 74 -> 64, 64
///   head 64 -> 32 -> 1, sigmoid; trained with binary cross-entropy.
/// PointNet2Config::width multiplies every width but the input's.
/// The layers' matrix products run in Eigen (see PointNet2.cpp for why); each set-abstraction
/// level is one fused operation (SetAbstraction.h).
#include "core/geometry/PartCloud.h"

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

struct PointNet2Config {
  std::vector<int> centres{1024, 256, 64, 16};
  std::vector<float> radii{0.1f, 0.2f, 0.4f, 0.8f}; ///< in the unit-sphere-normalised cloud
  int neighbours = 32;
  /// Multiplies every layer width above (1: the narrow widths listed; 2: where2act's 128-d
  /// per-point features, about four times the products). Stored with the weights.
  int width = 1;
  static constexpr int kMaxWidth = 8;
};

/// Sets libtorch's intra-op threads (the network splits its work over them), one inter-op
/// thread, single-threaded Eigen products inside those splits, and OpenBLAS's threads (when
/// OpenBLAS is the BLAS loaded); returns a line saying what was set, for progress and
/// benchmark output.
std::string setComputeThreads(int threads);

/// Indices that bring a cloud of n points to exactly `target` points in a shuffled order:
/// a random subset when n >= target, every point plus random repeats when n < target.
/// Deterministic in `seed`.
std::vector<std::int64_t> resampleIndices(std::size_t n, std::size_t target, std::uint64_t seed);

/// The points of `cloud` at `indices` (repeats allowed), with their normals (when the cloud
/// has one per point) and the cloud's viewpoint.
PartCloud pickPoints(const PartCloud& cloud, const std::vector<std::int64_t>& indices);

class PointNet2 {
public:
  explicit PointNet2(const PointNet2Config& config = {}, std::uint64_t initSeed = 1);
  ~PointNet2();
  PointNet2(PointNet2&&) noexcept;
  PointNet2& operator=(PointNet2&&) noexcept;

  const PointNet2Config& config() const;
  std::int64_t parameterCount() const;
  /// The first parameter or buffer holding a NaN or infinite value; empty when all are finite.
  std::string firstNonFiniteLayer() const;

  /// Scores of every point of each cloud (all clouds the same size, at least
  /// config().centres[0] points, finite coordinates, one finite normal per point; the
  /// viewpoint, when set, picks the view frame). Throws adarpg::Error("affordance", ...)
  /// otherwise. Inference mode (no gradients).
  std::vector<std::vector<float>> predict(const std::vector<PartCloud>& clouds);

  /// Wall time of the last predict(), split into the index work (furthest point sampling,
  /// ball query, three-nearest-neighbour search) and the network's layers, for benchmarks.
  struct PredictTimings {
    double geometryMs = 0;
    double networkMs = 0;
  };
  PredictTimings lastPredictTimings() const;

  /// One optimiser step on a batch with its 0/1 labels; returns the mean BCE loss, in which
  /// the positive points' terms count `positiveWeight` times (1: plain BCE).
  float trainStep(const std::vector<PartCloud>& clouds, const std::vector<std::vector<std::uint8_t>>& labels,
                  float learningRate, float positiveWeight = 1.0f);
  /// Mean BCE loss on a batch without updating.
  float evalLoss(const std::vector<PartCloud>& clouds, const std::vector<std::vector<std::uint8_t>>& labels);

  /// Writes the weights and the configuration atomically (temp file, then rename).
  void save(const std::string& path, const std::string& note = "") const;
  /// Reads weights written by save(); throws adarpg::Error("affordance", ...) naming the
  /// file when it is missing, corrupt or of another architecture.
  /// `path` may be a Qt resource (":/weights/...").
  static PointNet2 load(const std::string& path);
  /// The same from the bytes of such a file; `name` is the file named in errors.
  static PointNet2 loadBytes(const std::string& bytes, const std::string& name);
  /// The note stored with the weights (training command, data, epochs).
  const std::string& note() const;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg
