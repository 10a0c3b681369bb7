#include "sim/arm/GraspAssist.h"
#include "sim/physics/World.h"

#include <BulletDynamics/Featherstone/btMultiBodyFixedConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <algorithm>
#include <cmath>

namespace adarpg::sim {
namespace {

// A held part turned this far in the fingers (radians) has slipped.
constexpr double kSlipAngle = 0.1;

} // namespace

GraspAssist::GraspAssist(World& world, Body& arm, int handLink, std::array<int, 2> fingerLinks, double breakForce)
    : world_(world), arm_(arm), handLink_(handLink), fingerLinks_(fingerLinks), breakForce_(breakForce) {}

GraspAssist::~GraspAssist() { release(); }

void GraspAssist::check() {
  if (!assist_) return;
  double f2 = 0;
  for (int r = 0; r < 3; ++r) f2 += std::pow(assist_->getAppliedImpulse(r) / World::kTimeStep, 2);
  // Grip slips under a sustained load, not under one solver step's impulse spike: the force
  // is low-pass filtered over about 50 ms before it is compared with the limit.
  constexpr double kTau = 0.05;
  force_ += (std::sqrt(f2) - force_) * World::kTimeStep / kTau;
  // A part that turns in the fingers has slipped, however small the force: the assist gives
  // way in rotation when something (an end stop) holds the part against the wrist.
  if (force_ > breakForce_ || heldRotation().angleShortestPath(heldTurn_) > kSlipAngle) release();
}

/// The held link's orientation in the hand's frame now.
btQuaternion GraspAssist::heldRotation() const {
  return (arm_.mb->getLink(handLink_).m_collider->getWorldTransform().inverse() * heldCollider_->getWorldTransform())
      .getRotation();
}

void GraspAssist::release() {
  if (!assist_) return;
  world_.removeConstraint(assist_.get());
  assist_.reset();
  force_ = 0;
  // The fingers keep passing through the part until the gripper has opened clear of it.
}

void GraspAssist::restoreFingerCollisions() {
  if (!heldCollider_) return;
  for (int f : fingerLinks_) {
    world_.collider(arm_, f)->setIgnoreCollisionCheck(heldCollider_, false);
    heldCollider_->setIgnoreCollisionCheck(world_.collider(arm_, f), false);
  }
  heldCollider_ = nullptr;
}

bool GraspAssist::tryAttach() {
  // Of the links both fingers touch, the one they squeeze: its contacts press along the line
  // between the fingers. A fingertip resting on another link below (the pot around a lid's
  // knob) touches it with a normal across that line, and holds nothing there.
  const btVector3 f0 = world_.collider(arm_, fingerLinks_[0])->getWorldTransform().getOrigin();
  const btVector3 f1 = world_.collider(arm_, fingerLinks_[1])->getWorldTransform().getOrigin();
  const btVector3 across = (f1 - f0).length() > btScalar(1e-6) ? (f1 - f0).normalized() : btVector3(0, 1, 0);
  const Eigen::Vector3d axis(across.x(), across.y(), across.z());
  Body* held = nullptr;
  int heldLink = -1;
  double squeeze = -1;
  for (const auto& b : world_.bodies()) {
    if (b.get() == &arm_) continue;
    for (int link = -1; link < b->mb->getNumLinks(); ++link) {
      const double s = std::min(world_.pressAlong(arm_, fingerLinks_[0], *b, link, axis),
                                world_.pressAlong(arm_, fingerLinks_[1], *b, link, axis));
      if (s > squeeze + 1e-3) {
        squeeze = s;
        held = b.get();
        heldLink = link;
      }
    }
  }
  if (squeeze < 0) return false;
  const btTransform handCom = arm_.mb->getLink(handLink_).m_collider->getWorldTransform();
  const btTransform objCom = heldLink < 0 ? held->mb->getBaseWorldTransform()
                                          : held->mb->getLink(heldLink).m_collider->getWorldTransform();
  const btTransform rel = handCom.inverse() * objCom;
  assist_ = std::make_unique<btMultiBodyFixedConstraint>(arm_.mb, handLink_, held->mb, heldLink, rel.getOrigin(),
                                                         btVector3(0, 0, 0), rel.getBasis(),
                                                         btMatrix3x3::getIdentity());
  assist_->setMaxAppliedImpulse(btScalar(4 * breakForce_ * World::kTimeStep));
  world_.addConstraint(assist_.get());
  force_ = 0;
  // The assist now stands for the finger contacts: the fingers stop colliding with the
  // held link, so squeeze and constraint do not fight.
  restoreFingerCollisions();
  heldCollider_ = world_.collider(*held, heldLink);
  heldTurn_ = heldRotation(); // measured as the slip check measures it
  for (int f : fingerLinks_) {
    world_.collider(arm_, f)->setIgnoreCollisionCheck(heldCollider_, true);
    heldCollider_->setIgnoreCollisionCheck(world_.collider(arm_, f), true);
  }
  return true;
}

} // namespace adarpg::sim
