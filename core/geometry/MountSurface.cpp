#include "core/geometry/MountSurface.h"
#include "core/common/Error.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace adarpg {
namespace {

// The pixels within `r` of the mask (a square window), not in it.
Mask ringAround(const Mask& mask, int r) {
  const cv::Mat in(mask.height, mask.width, CV_8U, const_cast<std::uint8_t*>(mask.data.data()));
  cv::Mat grown;
  cv::dilate(in, grown, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * r + 1, 2 * r + 1)));
  Mask ring;
  ring.width = mask.width;
  ring.height = mask.height;
  ring.data.assign(mask.data.size(), 0);
  for (std::size_t i = 0; i < ring.data.size(); ++i) ring.data[i] = grown.data[i] && !mask.data[i];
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
  std::vector<std::size_t> near; // the ring's points within reach of the part
  for (std::size_t i = 0; i < ring.size(); ++i)
    if (box.contains(ring.points[i])) near.push_back(i);
  if (near.size() < params.minPoints) return std::nullopt;
  // The normal most of the ring agrees with, averaged over those that agree.
  const float cosTol = float(std::cos(params.agreeDegrees * M_PI / 180));
  const std::size_t stride = std::max<std::size_t>(1, near.size() / 300);
  std::size_t best = 0;
  Eigen::Vector3f bestSum = Eigen::Vector3f::Zero();
  for (std::size_t a = 0; a < near.size(); a += stride) {
    std::size_t support = 0;
    Eigen::Vector3f sum = Eigen::Vector3f::Zero();
    for (const std::size_t i : near)
      if (ring.normals[i].dot(ring.normals[near[a]]) > cosTol) {
        ++support;
        sum += ring.normals[i];
      }
    if (support > best) {
      best = support;
      bestSum = sum;
    }
  }
  if (double(best) < params.minShare * double(near.size()) || bestSum.norm() == 0) return std::nullopt;
  const Eigen::Vector3f normal = bestSum.normalized();
  // The part must stand in front of the surface: a handle 1.4-6 cm before its door, a button
  // 1 mm before its panel. A lid sits within its pot's rim and a cap goes on from its pen's
  // barrel (their median points 0.2 and 0.4 mm behind the ring's plane): the ring's normal is
  // then two degrees off the lid's own top, or along the barrel's side, and sent the hand to
  // close on the pot or to pull the cap sideways.
  Eigen::Vector3f onSurface = Eigen::Vector3f::Zero();
  std::size_t count = 0;
  for (const std::size_t i : near)
    if (ring.normals[i].dot(normal) > cosTol) {
      onSurface += ring.points[i];
      ++count;
    }
  if (count == 0) return std::nullopt;
  onSurface /= float(count);
  std::vector<float> heights;
  heights.reserve(part.size());
  for (const auto& q : part.points) heights.push_back((q - onSurface).dot(normal));
  const auto mid = heights.begin() + std::ptrdiff_t(heights.size() / 2);
  std::nth_element(heights.begin(), mid, heights.end());
  if (!(double(*mid) > params.minProud)) return std::nullopt;
  return normal.cast<double>();
}

} // namespace adarpg
