#include "core/geometry/BoxSuppression.h"

#include <algorithm>
#include <numeric>

namespace adarpg {

double boxIou(const Box& a, const Box& b) {
  const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
  const double inter = (w > 0 && h > 0) ? w * h : 0.0;
  const double uni = a.area() + b.area() - inter;
  return uni > 0 ? inter / uni : 0.0;
}

std::vector<std::size_t> suppressOverlappingBoxes(const std::vector<Box>& boxes, double iouThreshold) {
  std::vector<std::size_t> order(boxes.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  // The chosen box stays first whatever its score; the others compete by score.
  if (order.size() > 1)
    std::stable_sort(order.begin() + 1, order.end(),
                     [&](std::size_t i, std::size_t j) { return boxes[i].score > boxes[j].score; });
  std::vector<std::size_t> kept;
  for (std::size_t i : order) {
    bool overlaps = false;
    for (std::size_t k : kept) overlaps = overlaps || boxIou(boxes[i], boxes[k]) > iouThreshold;
    if (!overlaps) kept.push_back(i);
  }
  return kept;
}

} // namespace adarpg
