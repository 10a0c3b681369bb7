#pragma once
/// The part box as a person handles it: its corners (what a box widget drags), the box back
/// from dragged corners, the face under a ray (a click in a view), and centre / size / angles
/// (what they type).
#include "core/affordance/LabelledPart.h"

#include <array>

namespace adarpg {

/// The eight corners of `box` in the world; corner k lies at the max side of the box's x axis
/// when bit 0 of k is set, of y for bit 1, of z for bit 2 (corner 0 at min, corner 7 at max).
std::array<Eigen::Vector3f, 8> boxCorners(const PartBox& box);

/// The box whose corners (as boxCorners() orders them) are `corners`, as a widget leaves them
/// after a drag: axes along the corners' edges, made orthonormal and right-handed (x first),
/// sides from the corners' spread along them. When the axes are those of `previous` (within
/// 1e-5), its pose is kept and only the sides change, so that a move or a resize does not
/// re-express the box; otherwise the pose is centred. A collapsed edge keeps the previous axis.
PartBox boxFromCorners(const std::array<Eigen::Vector3d, 8>& corners, const PartBox& previous);

/// Whether `a` and `b` have every corner within `tolerance` metres of each other.
bool sameBox(const PartBox& a, const PartBox& b, float tolerance = 1e-6f);

/// The face (0-5 as boxFacePlane() numbers them) through which the ray from `origin` along
/// `direction` enters `box`, with the ray's parameter there in `at` when given; for an origin
/// inside the box, the face it leaves through. -1 when the ray misses the box or
/// points away from it, or `direction` is zero.
int pickBoxFace(const PartBox& box, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                float* at = nullptr);

/// The box in the terms a person types: its centre (world), its sides and its orientation as
/// yaw about z, then pitch about the turned y, then roll about the turned x, in degrees
/// (R = Rz(yaw) Ry(pitch) Rx(roll)).
struct BoxPlacement {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  Eigen::Vector3f size = Eigen::Vector3f::Zero();
  Eigen::Vector3f yawPitchRollDeg = Eigen::Vector3f::Zero();
};

BoxPlacement placementOf(const PartBox& box);
/// The box a placement describes, its pose at the centre.
PartBox boxOfPlacement(const BoxPlacement& placement);

} // namespace adarpg
