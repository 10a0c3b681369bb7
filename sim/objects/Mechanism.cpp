#include "sim/objects/Mechanism.h"
#include "core/common/Error.h"
#include "sim/physics/World.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include <algorithm>

namespace adarpg::sim {

Mechanism::Mechanism(World& world, Body& body, const std::vector<LinkSpec>& links, std::vector<Rule> rules,
                     ExpressionContext& ctx)
    : world_(world), body_(body), ctx_(ctx) {
  for (auto& r : rules) rules_.push_back({std::move(r)});
  btMultiBody* mb = body_.mb;
  for (const auto& l : links) {
    if (!l.movable()) continue;
    const int link = body_.joint(l.joint);
    jointLink_[l.joint] = link;
    range_[l.joint] = {l.lower, l.upper};
    start_[l.joint] = l.start;
    mb->setJointPos(link, btScalar(l.start));
    mb->setJointVel(link, 0);
    if (l.damping > 0) damping_.push_back({link, l.damping});
    // Limits in Bullet are soft constraints: give them a large impulse budget.
    auto c = std::make_unique<btMultiBodyJointLimitConstraint>(mb, link, btScalar(l.lower), btScalar(l.upper));
    c->setMaxAppliedImpulse(btScalar(500 * World::kTimeStep));
    world_.addConstraint(c.get());
    limits_[l.joint] = std::move(c);
    isLocked_[l.joint] = false;
  }
  for (const auto& s : rules_)
    if (s.rule.kind == Rule::Kind::Friction) { // a velocity motor with a bounded impulse acts as Coulomb friction
      auto m = std::make_unique<btMultiBodyJointMotor>(mb, jointLink_.at(s.rule.joint), 0,
                                                       btScalar(s.rule.value * World::kTimeStep));
      world_.addConstraint(m.get());
      frictions_.push_back(std::move(m));
    }
  // A joint's own friction (a URDF model's <dynamics> or its default), where no rule sets one.
  for (const auto& l : links) {
    if (!l.movable() || !(l.friction > 0)) continue;
    if (std::any_of(rules_.begin(), rules_.end(),
                    [&](const RuleState& s) { return s.rule.kind == Rule::Kind::Friction && s.rule.joint == l.joint; }))
      continue;
    auto m = std::make_unique<btMultiBodyJointMotor>(mb, jointLink_.at(l.joint), 0,
                                                     btScalar(l.friction * World::kTimeStep));
    world_.addConstraint(m.get());
    frictions_.push_back(std::move(m));
  }
  updateColliders(*mb); // the colliders follow the start positions now
  updateJointVariables();
  applyRules();
  world_.addPreStepHook([this] { applySprings(); });
  world_.addPostStepHook([this] {
    projectOntoLimits();
    updateJointVariables();
    applyRules();
  });
}

Mechanism::~Mechanism() {
  for (auto& [n, c] : limits_) world_.removeConstraint(c.get());
  for (auto& m : frictions_) world_.removeConstraint(m.get());
}

void Mechanism::updateJointVariables() {
  for (const auto& [name, link] : jointLink_) ctx_.set(name, body_.mb->getJointPos(link));
}

double Mechanism::position(const std::string& joint) const { return body_.mb->getJointPos(jointLink_.at(joint)); }

bool Mechanism::locked(const std::string& joint) const {
  auto it = isLocked_.find(joint);
  return it != isLocked_.end() && it->second;
}

void Mechanism::applySprings() {
  for (const auto& [link, c] : damping_) body_.mb->addJointTorque(link, btScalar(-c * body_.mb->getJointVel(link)));
  for (const auto& s : rules_)
    if (const Rule& r = s.rule; r.kind == Rule::Kind::Spring) {
      const int link = jointLink_.at(r.joint);
      body_.mb->addJointTorque(link, btScalar(-r.value * (body_.mb->getJointPos(link) - r.rest)));
    }
}

/// Bullet's joint-limit rows stop motion into a limit but never correct a violation, so a
/// sustained push (an arm leaning on an end stop or a lock) lets a joint creep through it.
/// A joint found past its bound is put back on it, at rest.
void Mechanism::projectOntoLimits() {
  constexpr double kSlack = 0.002;
  for (const auto& [name, c] : limits_) {
    const int link = jointLink_.at(name);
    const double q = body_.mb->getJointPos(link);
    const double lo = c->getLowerBound(), hi = c->getUpperBound();
    if (q < lo - kSlack || q > hi + kSlack) {
      body_.mb->setJointPos(link, btScalar(std::clamp(q, lo, hi)));
      body_.mb->setJointVel(link, 0);
    }
  }
}

void Mechanism::applyRules() {
  try {
    for (auto& s : rules_) {
      const Rule& r = s.rule;
      switch (r.kind) {
      case Rule::Kind::Set:
        if (ctx_.eval(r.when) != 0) ctx_.set(r.name, r.value);
        break;
      case Rule::Kind::Lock: {
        const bool hold = !s.released && ctx_.eval(r.when) != 0;
        if (!hold && r.latch) s.released = true;
        auto& c = *limits_.at(r.joint);
        const auto [lo, hi] = range_.at(r.joint);
        // A lock closes the joint at its start position; released, the declared limits return.
        const double at = start_.at(r.joint);
        c.setLowerBound(btScalar(hold ? at : lo));
        c.setUpperBound(btScalar(hold ? at : hi));
        isLocked_[r.joint] = hold;
        break;
      }
      case Rule::Kind::Friction:
      case Rule::Kind::Spring: break; // constraints and torques, not conditions
      }
    }
  } catch (const Error& e) {
    if (ruleError_.empty()) ruleError_ = e.what(); // reported in the verdict; the world keeps running
  }
}

} // namespace adarpg::sim
