#include "core/affordance/PointOps.h"
#include "core/common/Error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace adarpg::pointops {
namespace {

inline float dist2(const float* a, const float* b) {
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

/// Points bucketed by cell; cells sorted so a lookup is a binary search (no hashing cost
/// per query and deterministic iteration order).
class UniformGrid {
public:
  UniformGrid(const float* xyz, std::int64_t n, float cell) : xyz_(xyz), cell_(cell) {
    lo_[0] = lo_[1] = lo_[2] = std::numeric_limits<float>::max();
    for (std::int64_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) lo_[a] = std::min(lo_[a], xyz[3 * i + a]);
    std::vector<std::pair<std::int64_t, std::int64_t>> keyed(n);
    for (std::int64_t i = 0; i < n; ++i) keyed[i] = {key(cellOf(xyz + 3 * i)), i};
    std::sort(keyed.begin(), keyed.end());
    order_.resize(n);
    for (std::int64_t i = 0; i < n; ++i) {
      order_[i] = keyed[i].second;
      if (i == 0 || keyed[i].first != keyed[i - 1].first) {
        keys_.push_back(keyed[i].first);
        starts_.push_back(i);
      }
    }
    starts_.push_back(n);
    for (int a = 0; a < 3; ++a) {
      hi_[a] = 0;
      for (std::int64_t i = 0; i < n; ++i) hi_[a] = std::max<int>(hi_[a], cellOf(xyz + 3 * i)[a]);
    }
  }
  std::array<int, 3> cellOf(const float* p) const {
    return {int(std::floor((p[0] - lo_[0]) / cell_)), int(std::floor((p[1] - lo_[1]) / cell_)),
            int(std::floor((p[2] - lo_[2]) / cell_))};
  }
  /// Calls f(index) for every point in cell c (if the cell exists).
  template <class F>
  void visit(const std::array<int, 3>& c, F&& f) const {
    for (int a = 0; a < 3; ++a)
      if (c[a] < 0 || c[a] > hi_[a]) return;
    const std::int64_t k = key(c);
    auto it = std::lower_bound(keys_.begin(), keys_.end(), k);
    if (it == keys_.end() || *it != k) return;
    const std::size_t slot = std::size_t(it - keys_.begin());
    for (std::int64_t j = starts_[slot]; j < starts_[slot + 1]; ++j) f(order_[j]);
  }
  int maxExtent() const { return std::max({hi_[0], hi_[1], hi_[2]}) + 1; }
  float cell() const { return cell_; }
  const float* lo() const { return lo_; }

private:
  static std::int64_t key(const std::array<int, 3>& c) {
    // Cells are non-negative within the grid; queries outside are rejected in visit().
    return (std::int64_t(c[0]) << 42) | (std::int64_t(c[1]) << 21) | std::int64_t(c[2]);
  }
  const float* xyz_;
  float cell_;
  float lo_[3];
  int hi_[3];
  std::vector<std::int64_t> order_, keys_, starts_;
};

float cellForCount(const float* xyz, std::int64_t n, double pointsPerCell) {
  float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
  for (std::int64_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], xyz[3 * i + a]);
      hi[a] = std::max(hi[a], xyz[3 * i + a]);
    }
  // Clouds are surfaces: cells grow with the square root of the area per point.
  const double ext = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-6f});
  const double cell = ext * std::sqrt(pointsPerCell / double(std::max<std::int64_t>(1, n)));
  return float(std::max(cell, ext / 2000.0));
}

} // namespace

std::vector<std::int64_t> furthestPointSample(const float* xyz, std::int64_t n, std::int64_t count) {
  if (count <= 0 || count > n)
    throw Error("affordance", "furthest point sampling of " + std::to_string(count) +
                                  " centres needs at least that many points, the cloud has " + std::to_string(n));
  std::vector<std::int64_t> out(count);
  std::vector<float> minD(n, std::numeric_limits<float>::max());
  std::int64_t cur = 0;
  for (std::int64_t s = 0; s < count; ++s) {
    out[s] = cur;
    const float* c = xyz + 3 * cur;
    float best = -1;
    std::int64_t bestI = 0;
    for (std::int64_t i = 0; i < n; ++i) {
      const float d = std::min(minD[i], dist2(xyz + 3 * i, c));
      minD[i] = d;
      if (d > best) {
        best = d;
        bestI = i;
      }
    }
    cur = bestI;
  }
  return out;
}

std::vector<std::int64_t> ballQuery(const float* xyz, std::int64_t n, const float* centres, std::int64_t m,
                                    float radius, int k) {
  if (n <= 0) throw Error("affordance", "ball query on an empty cloud");
  std::vector<std::int64_t> out(std::size_t(m) * k);
  const UniformGrid grid(xyz, n, std::max(radius, 1e-6f));
  const float r2 = radius * radius;
  // Centres are independent: split over the OpenMP threads (the network's intra-op threads),
  // each row written by one thread, so the result does not depend on their number.
#pragma omp parallel if (m >= 128)
  {
    std::vector<std::int64_t> found;
#pragma omp for schedule(static)
    for (std::int64_t c = 0; c < m; ++c) {
      const float* p = centres + 3 * c;
      const auto cc = grid.cellOf(p);
      found.clear();
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            grid.visit({cc[0] + dx, cc[1] + dy, cc[2] + dz}, [&](std::int64_t i) {
              if (dist2(xyz + 3 * i, p) < r2) found.push_back(i);
            });
      if (found.empty()) { // far from everything: fall back to the nearest point
        float best = std::numeric_limits<float>::max();
        std::int64_t bi = 0;
        for (std::int64_t i = 0; i < n; ++i)
          if (const float d = dist2(xyz + 3 * i, p); d < best) {
            best = d;
            bi = i;
          }
        found.push_back(bi);
      }
      if (std::int64_t(found.size()) > k) {
        std::nth_element(found.begin(), found.begin() + k, found.end());
        found.resize(k);
      }
      std::sort(found.begin(), found.end());
      std::int64_t* row = out.data() + c * k;
      for (int j = 0; j < k; ++j) row[j] = j < int(found.size()) ? found[j] : found[0];
    }
  }
  return out;
}

ThreeNN threeNearest(const float* queries, std::int64_t q, const float* known, std::int64_t n) {
  if (n < 3)
    throw Error("affordance",
                "three-nearest-neighbour interpolation needs at least 3 known points, got " + std::to_string(n));
  ThreeNN r;
  r.index.resize(std::size_t(q) * 3);
  r.dist2.resize(std::size_t(q) * 3);
  const UniformGrid grid(known, n, cellForCount(known, n, 4.0));
  const float cell = grid.cell();
#pragma omp parallel for schedule(static) if (q >= 256)
  for (std::int64_t i = 0; i < q; ++i) {
    const float* p = queries + 3 * i;
    float bd[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    std::int64_t bi[3] = {0, 0, 0};
    auto offer = [&](std::int64_t j) {
      const float d = dist2(known + 3 * j, p);
      // Ties broken by index so the answer equals a brute-force scan in index order.
      auto better = [&](int s) { return d < bd[s] || (d == bd[s] && j < bi[s]); };
      if (!better(2)) return;
      int s = 2;
      while (s > 0 && better(s - 1)) {
        bd[s] = bd[s - 1];
        bi[s] = bi[s - 1];
        --s;
      }
      bd[s] = d;
      bi[s] = j;
    };
    // Expanding shells of cells around the query's cell (clamped into the grid); stop once
    // the third-nearest distance is inside the shell already searched.
    auto cc = grid.cellOf(p);
    const int maxR = grid.maxExtent() + 1;
    for (int ring = 0; ring <= maxR + std::max({std::abs(cc[0]), std::abs(cc[1]), std::abs(cc[2])}); ++ring) {
      for (int dx = -ring; dx <= ring; ++dx)
        for (int dy = -ring; dy <= ring; ++dy)
          for (int dz = -ring; dz <= ring; ++dz) {
            if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != ring) continue;
            grid.visit({cc[0] + dx, cc[1] + dy, cc[2] + dz}, offer);
          }
      // Everything within distance ring * cell of p has been seen.
      const float reach = float(ring) * cell;
      if (bd[2] < std::numeric_limits<float>::max() && bd[2] <= reach * reach) break;
    }
    for (int s = 0; s < 3; ++s) {
      r.index[3 * i + s] = bi[s];
      r.dist2[3 * i + s] = bd[s];
    }
  }
  return r;
}

} // namespace adarpg::pointops
