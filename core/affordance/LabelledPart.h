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

/// What a person decided beyond the box and the surface, kept in the part's JSON so that a
/// part can be annotated again when the algorithm's parameters change: which box face is the
/// surface (-1: a plane placed freely) and the points the brush forced on or off.
struct ManualLabels {
  int face = -1;
  std::vector<std::uint32_t> added;   ///< labelled 1 whatever the algorithm says
  std::vector<std::uint32_t> removed; ///< labelled 0 whatever the algorithm says
  bool empty() const { return face < 0 && added.empty() && removed.empty(); }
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
  ManualLabels manual; ///< empty for generated parts
};

} // namespace adarpg
