#pragma once
/// Which of a grounder's boxes a person needs to see: the chosen one (the first, the box the
/// segment stage uses) and the others that do not mostly cover a box already kept (greedy
/// non-maximum suppression by intersection over union).
#include "core/geometry/Box.h"

#include <cstddef>
#include <vector>

namespace adarpg {

/// Intersection over union of two boxes; 0 when either is empty.
double boxIou(const Box& a, const Box& b);

/// Indices of `boxes` to keep: 0 first (when there is a box), then the rest in falling score
/// (ties by index), each kept only if its IoU with every box kept before it is at most
/// `iouThreshold`.
std::vector<std::size_t> suppressOverlappingBoxes(const std::vector<Box>& boxes, double iouThreshold);

} // namespace adarpg
