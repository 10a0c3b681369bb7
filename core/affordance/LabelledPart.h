#pragma once
/// A part cloud with what the annotation needs (its bounding box and affordance-surface
/// plane) and, once annotated, its per-point labels: one element of D_pa.
#include "core/geometry/PartCloud.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace adarpg {

/// An oriented bounding box: `local` is axis-aligned in the frame `pose` maps to the world.
struct PartBox {
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  Eigen::AlignedBox3f local;
};

/// The affordance surface a human names: the plane n.dot(x) == offset (world frame), n the
/// outward unit normal.
struct SurfacePlane {
  Eigen::Vector3f normal{0, 0, 1};
  float offset = 0;
  float distance(const Eigen::Vector3f& p) const { return normal.dot(p) - offset; }
};

struct LabelledPart {
  std::string category; ///< object category, e.g. "Bottle"
  std::string kind;     ///< part kind, e.g. "cap", "bar_handle"
  std::string source;   ///< where it came from, e.g. "generated:seed=7:part=12:view"
  PartCloud cloud;
  PartBox box;
  SurfacePlane surface;
  std::vector<std::uint8_t> labels; ///< r_i in {0, 1}, one per point; empty until annotated
  /// Whole-object clouds only: 1 on the part's own points, 0 on the object body around it.
  /// Empty: every point belongs to the part.
  std::vector<std::uint8_t> partMask;
};

} // namespace adarpg
