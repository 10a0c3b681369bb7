#pragma once
/// The robot's self-mask drawn with VTK (core/robot/SelfMask.h): an arm model from URDF — by
/// default the simulator's own arm, which has a Franka Panda's kinematics — posed at the
/// measured joints and rendered from the frame's calibrated camera.
#include "core/robot/SelfMask.h"

#include <memory>
#include <string>

namespace adarpg::sim {

class ArmSelfMask : public SelfMask {
public:
  /// `urdf`: the model's URDF text (empty: the embedded arm, :/robots/arm7.urdf), read from
  /// `source` (for messages), meshes resolved against `meshDir`. Throws adarpg::Error when it
  /// does not parse or a mesh is missing.
  explicit ArmSelfMask(const std::string& urdf = {}, const std::string& source = {}, const std::string& meshDir = {});
  ~ArmSelfMask() override;

  /// A drawn pixel of the arm counts as seen unless the measured depth there lies this far or
  /// more in front of it (the arm is behind the object there).
  static constexpr float kOcclusionMargin = 0.02f;

  std::string name() const override;
  /// Each reported joint poses the model's joint of its name, or the one its name ends with
  /// (panda_joint1: joint1); without names, the model's movable joints in order from the base.
  /// The gripper width opens each finger joint not named to half of it.
  std::vector<std::uint8_t> draw(const Frame& frame, const JointState& joints) override;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg::sim
