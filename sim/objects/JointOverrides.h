#pragma once
/// The joint settings an object file may give over its model's: start positions, limits, and
/// (for a URDF model) friction and damping. Internal to sim/objects.
#include "sim/objects/ObjectDescription.h"

#include <functional>
#include <string>
#include <vector>

namespace adarpg::sim {

/// Default friction and damping of a URDF model's joint that declares no `<dynamics>`: enough
/// to hold a part against gravity as a real hinge or slide does (the weight's torque about the
/// joint, times kHoldMargin), and never less than the floors.
struct JointDefaults {
  static constexpr double kHoldMargin = 1.5;
  static constexpr double kRevoluteFloor = 0.05;   ///< N m
  static constexpr double kPrismaticFloor = 1.0;   ///< N
  static constexpr double kRevoluteDamping = 0.05; ///< N m s/rad
  static constexpr double kPrismaticDamping = 2.0; ///< N s/m
};

/// Applies the file's `limits` ({"joint": [lower, upper]}) and `start` ({"joint": position})
/// to `links`, and gives every movable joint without a start 0 clamped into its limits.
/// Fails through `rd` naming the field: an unknown or fixed joint, unordered limits, a start
/// outside them.
void applyJointOverrides(const ObjectReader& rd, const Json& file, std::vector<LinkSpec>& links);

/// Reads `joint_friction` and `joint_damping` ({"joint": value}) for a URDF model, over the
/// `<dynamics>` of its joints and the defaults above (`holdTorque(joint)` is the torque or
/// force the part's weight puts on the joint).
void applyJointDynamics(const ObjectReader& rd, const Json& file, const urdf::ModelInterface& model,
                        std::vector<LinkSpec>& links, const std::function<double(const std::string&)>& holdTorque);

} // namespace adarpg::sim
