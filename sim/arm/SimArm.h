#pragma once
/// The simulated 7-DoF arm: joint-space impedance control with gravity compensation,
/// straight-line Cartesian motions through IK, and a parallel gripper with a grasp assist.
#include "robot/Arm.h"

#include <memory>
#include <string>

namespace adarpg::sim {

class World;

struct ArmGains {
  double stiffnessScale = 1.0;   ///< multiplies the per-joint stiffness (damping by its root)
  double graspBreakForce = 140;  ///< N: two fingers at 70 N with friction 1 slip above this
  double maxHeldForce = 60;      ///< N: a motion stops when the held part resists harder (wrist force sensing)
  double maxLinearSpeed = 0.2;   ///< m/s along a Cartesian path
  double maxAngularSpeed = 1.0;  ///< rad/s along a Cartesian path
};

class SimArm : public Arm {
public:
  /// Loads the arm URDF (the embedded 7-DoF arm) into `world` at the world origin.
  explicit SimArm(World& world, const ArmGains& gains = {});
  ~SimArm() override;

  std::string name() const override { return "sim-arm7"; }
  Pose endEffector() const override;
  MotionResult moveTo(const Pose& target, double maxSeconds) override;
  void setGripper(bool closed) override;
  bool holding() const override;
  void holdHere() override;


private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg::sim
