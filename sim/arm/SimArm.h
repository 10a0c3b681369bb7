#pragma once
/// The simulated 7-DoF arm: Cartesian (or joint-space) impedance control with gravity
/// compensation, straight-line Cartesian motions through IK, and a parallel gripper with a
/// grasp assist.
#include "core/robot/Arm.h"

#include <memory>
#include <string>

namespace adarpg::sim {

class World;

struct ArmGains {
  /// Cartesian: tau = J^T (K e - D (J dq - v_d)) at the tool point, plus a null-space pull to
  /// the IK posture; the hand yields to what it holds (a door swinging it round). Joint: each
  /// joint tracks the IK solution stiffly (Panda joint impedance defaults).
  enum class Control { Cartesian, Joint } control = Control::Cartesian;
  double translationalStiffness = 2000; ///< N/m (Cartesian)
  double rotationalStiffness = 60;      ///< N m/rad (Cartesian)
  double dampingRatio = 1.0;            ///< of critical damping, per Cartesian axis, for a unit-ish effective mass
  double nullSpaceStiffness = 20;       ///< N m/rad per joint toward the IK posture (Cartesian)
  double stiffnessScale = 1.0;          ///< multiplies every stiffness (damping by its root)
  double graspBreakForce = 140;         ///< N: two fingers at 70 N with friction 1 slip above this
  double maxHeldForce = 60;             ///< N: a motion stops when the held part resists harder (wrist force sensing)
  double maxHeldTorque = 6;             ///< N m: ...or when the arm twists against more than this (Cartesian)
  double maxLinearSpeed = 0.2;          ///< m/s along a Cartesian path
  double maxAngularSpeed = 1.0;         ///< rad/s along a Cartesian path
  double maxJointSpeed = 0.8;           ///< rad/s of the fastest joint on a joint-space path
};

class SimArm : public Arm {
public:
  /// Loads the arm URDF (the embedded 7-DoF arm) into `world` at the world origin.
  explicit SimArm(World& world, const ArmGains& gains = {});
  ~SimArm() override;

  std::string name() const override { return "sim-arm7"; }
  Pose endEffector() const override;
  MotionResult moveTo(const Pose& target, double maxSeconds) override;
  /// The straight line when IK follows it; else a joint-space path to the IK solution (from
  /// several seeds) nearest the current posture that leaves the wrist the most range.
  MotionResult moveFree(const Pose& target, double maxSeconds) override;
  MotionResult moveClear(double maxSeconds) override;
  /// The wrist's roll (the last joint, whose axis is the approach axis) nearest the middle of
  /// its range, at the posture a free motion to `target` would end in.
  Pose roomiestRoll(const Pose& target, double symmetry) const override;
  /// Whether a free motion could put the tool at `point` approaching against `normal` (the
  /// tool's z along -normal), with the hand turned any of four quarter turns about it, and
  /// 10 cm back along the normal (the pre-grasp). Plans only; nothing moves.
  bool reachesAgainst(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const;
  void setGripper(bool closed) override;
  void openGripperTo(double width) override;
  /// The finger pads' ends lie 9 mm beyond the tool point (arm7.urdf).
  double fingertipReach() const override;
  /// The world box around the hand's body (arm7.urdf: 5 x 20 x 5 cm, 20 cm along the fingers'
  /// closing axis, the tool's y) with the tool at `tool`: what meets a table below a grasp.
  static Eigen::AlignedBox3d handBoxAt(const Eigen::Isometry3d& tool);
  bool holding() const override;
  void holdHere() override;
  /// joint1..joint7 of the arm model, and the opening between the fingers.
  JointState jointState() const override;
  void requestStop(const std::string& why) override;

private:
  /// Each finger to `each` metres from the middle (0 closes and may take hold of the part).
  /// Opening lets go of a held part, and the fingers pass through it until they have stopped
  /// (so that a release clears it) unless `passThrough` is false.
  void moveFingers(double each, bool passThrough = true);
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg::sim
