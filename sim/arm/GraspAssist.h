#pragma once
/// The grasp assist: a fixed constraint between the hand and the object link both fingers
/// touch, standing for the finger contacts (which Bullet holds poorly), that slips as a real
/// grip does under a sustained load or a turn in the fingers. Internal to sim/arm.
#include <LinearMath/btQuaternion.h>

#include <array>
#include <memory>

class btCollisionObject;
class btMultiBodyFixedConstraint;

namespace adarpg::sim {

class World;
struct Body;

class GraspAssist {
public:
  /// The assist of `arm`'s hand link and its two finger links in `world`; it gives way above
  /// `breakForce` newtons.
  GraspAssist(World& world, Body& arm, int handLink, std::array<int, 2> fingerLinks, double breakForce);
  ~GraspAssist();
  GraspAssist(const GraspAssist&) = delete;
  GraspAssist& operator=(const GraspAssist&) = delete;

  bool holding() const { return assist_ != nullptr; }
  /// Filtered force the assist carries, newtons (0 when not holding).
  double force() const { return force_; }

  /// Attaches to the object link both fingers touch, if any (of several, the one they press
  /// most squarely along the line between them); the fingers then stop colliding with it.
  /// Returns whether it attached.
  bool tryAttach();
  /// After a physics step: lets go when the grip slips.
  void check();
  /// Lets go; the fingers keep passing through the part until restoreFingerCollisions().
  void release();
  /// The fingers collide with the last held link again.
  void restoreFingerCollisions();

private:
  btQuaternion heldRotation() const;

  World& world_;
  Body& arm_;
  int handLink_;
  std::array<int, 2> fingerLinks_;
  double breakForce_;
  std::unique_ptr<btMultiBodyFixedConstraint> assist_;
  double force_ = 0;
  btCollisionObject* heldCollider_ = nullptr;
  btQuaternion heldTurn_; ///< the held link's orientation in the hand's frame when grasped
};

} // namespace adarpg::sim
