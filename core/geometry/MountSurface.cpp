#include "core/geometry/MountSurface.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace adarpg {
namespace {

// The pixels within `r` of the mask (a square window), not in it: a summed-area table of the
// mask answers each window in constant time.
Mask ringAround(const Mask& mask, int r) {
  const int w = mask.width, h = mask.height;
  std::vector<int> sum(std::size_t(w + 1) * std::size_t(h + 1), 0);
  const auto at = [&](int x, int y) -> int& { return sum[std::size_t(y) * std::size_t(w + 1) + std::size_t(x)]; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      at(x + 1, y + 1) = mask.data[std::size_t(y) * std::size_t(w) + std::size_t(x)] + at(x, y + 1) + at(x + 1, y) -
                         at(x, y);
  Mask ring;
  ring.width = w;
  ring.height = h;
  ring.data.assign(mask.data.size(), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * std::size_t(w) + std::size_t(x);
      if (mask.data[i]) continue;
      const int x0 = std::max(0, x - r), x1 = std::min(w, x + r + 1), y0 = std::max(0, y - r),
                y1 = std::min(h, y + r + 1);
      ring.data[i] = at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0) > 0;
    }
  return ring;
}

} // namespace

std::optional<Eigen::Vector3d> mountNormal(const Frame& frame, const Mask& mask, const PartCloud& part,
                                           const MountParams& params) {
  if (part.size() == 0 || mask.width != frame.width || mask.height != frame.height ||
      mask.data.size() != frame.depth.size())
    return std::nullopt;
  Eigen::AlignedBox3f box;
  for (const auto& p : part.points) box.extend(p);
  box.min().array() -= float(params.reach);
  box.max().array() += float(params.reach);
  PartCloud ring;
  try {
    ring = backProject(frame, ringAround(mask, params.ringPixels));
  } catch (const Error&) {
    return std::nullopt; // nothing with depth around the part
  }
  std::vector<Eigen::Vector3f> normals;
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (box.contains(ring.points[i])) normals.push_back(ring.normals[i]);
  if (normals.size() < params.minPoints) return std::nullopt;
  // The normal most of the ring agrees with, averaged over those that agree.
  const float cosTol = float(std::cos(params.agreeDegrees * M_PI / 180));
  const std::size_t stride = std::max<std::size_t>(1, normals.size() / 300);
  std::size_t best = 0;
  Eigen::Vector3f bestSum = Eigen::Vector3f::Zero();
  for (std::size_t a = 0; a < normals.size(); a += stride) {
    std::size_t support = 0;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const auto& n : normals)
      if (n.dot(normals[a]) > cosTol) {
        ++support;
        sum += n;
      }
    if (support > best) {
      best = support;
      bestSum = sum;
    }
  }
  if (double(best) < params.minShare * double(normals.size()) || bestSum.norm() == 0) return std::nullopt;
  return bestSum.normalized().cast<double>();
}

} // namespace adarpg
