#pragma once
/// The surface a part stands on, seen around it: a handle's door front, a knob's panel. Its
/// normal is the face a hand meets the part against; the part's own points, on a rounded bar,
/// lean toward the camera that saw them.
#include "core/geometry/Camera.h"
#include "core/geometry/Mask.h"
#include "core/geometry/PartCloud.h"

#include <optional>

namespace adarpg {

struct MountParams {
  int ringPixels = 8;         ///< how far around the mask the surface is looked for
  double reach = 0.03;        ///< m: only points this close to the part's bounding box count
  double agreeDegrees = 15;   ///< normals within this of the surface's count as on it
  double minShare = 0.6;      ///< the share of the ring's points that must lie on one surface
  std::size_t minPoints = 30; ///< fewer ring points say nothing
  double minProud = 0;        ///< m: how far in front of the surface the part's median point must stand
};

/// The outward normal (toward the camera) of the one flat surface around the part's mask: the
/// pixels within `ringPixels` of the mask, neither the mask nor the robot, back-projected,
/// those within `reach` of the part's bounding box, where at least `minShare` of them agree
/// on one normal, and the part stands in front of that surface (the median of its points more
/// than `minProud` before the plane through the agreeing ring points). None where the part
/// stands against nothing near (a cap against the room behind), against several faces (a
/// drawer handle under a ledge), or within the surface (a lid sunk in its pot's rim, a cap
/// going on from its pen's barrel): the ring there is no face the hand meets the part against.
std::optional<Eigen::Vector3d> mountNormal(const Frame& frame, const Mask& mask, const PartCloud& part,
                                           const MountParams& params = {});

} // namespace adarpg
