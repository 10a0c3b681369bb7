#pragma once
/// The sampling and grouping steps of PointNet++ on the CPU, written so that a 10,000-point
/// cloud never needs an N x N distance matrix: furthest point sampling keeps a running
/// minimum-distance vector, ball query and three-nearest-neighbour search go through a
/// uniform voxel grid. Points are packed xyz floats (3 per point).
#include <cstdint>
#include <vector>

namespace adarpg::pointops {

/// `count` indices chosen by furthest point sampling, starting from index 0 (as the
/// reference implementation does). O(N * count) time, O(N) memory. Requires
/// 0 < count <= n; throws adarpg::Error("affordance", ...) otherwise.
std::vector<std::int64_t> furthestPointSample(const float* xyz, std::int64_t n, std::int64_t count);

/// For every centre, the first `k` point indices (in increasing index order) within
/// `radius`; when fewer are found the list is padded with the first one found (a centre
/// that is itself one of the points always finds at least itself). A centre with no
/// neighbour at all gets its nearest point. Result: centres x k, row-major.
std::vector<std::int64_t> ballQuery(const float* xyz, std::int64_t n, const float* centres, std::int64_t m,
                                    float radius, int k);

/// The three nearest `known` points of every query point (indices and squared distances,
/// nearest first). Requires at least 3 known points.
struct ThreeNN {
  std::vector<std::int64_t> index; ///< queries x 3
  std::vector<float> dist2;        ///< queries x 3
};
ThreeNN threeNearest(const float* queries, std::int64_t q, const float* known, std::int64_t n);

} // namespace adarpg::pointops
