#include "objects/Bottle.h"
#include "physics/World.h"

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <urdf_model/model.h>

#include <cmath>
#include <random>
#include <sstream>

namespace adarpg::sim {

BottleParams BottleParams::fromSeed(std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + 1);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  BottleParams p;
  p.x = U(0.46, 0.56);
  p.y = U(-0.10, 0.10);
  p.yaw = U(-M_PI, M_PI);
  p.bodyRadius = U(0.028, 0.042);
  p.bodyHeight = U(0.12, 0.19);
  p.neckHeight = U(0.008, 0.018);
  p.capRadius = U(0.016, std::min(0.026, p.bodyRadius - 0.004));
  p.capHeight = U(0.022, 0.032);
  p.direction = U(0, 1) < 0.5 ? +1 : -1;
  p.range = U(0.5, 1.0) * kLimit;
  p.bodyRgb = Eigen::Vector3f(float(U(0.1, 0.9)), float(U(0.1, 0.9)), float(U(0.1, 0.9)));
  p.capRgb = Eigen::Vector3f(float(U(0.1, 0.9)), float(U(0.1, 0.9)), float(U(0.1, 0.9)));
  return p;
}

std::string bottleUrdf(const BottleParams& p) {
  std::ostringstream u;
  auto rgba = [](const Eigen::Vector3f& c) {
    std::ostringstream s;
    s << c.x() << ' ' << c.y() << ' ' << c.z() << " 1";
    return s.str();
  };
  const double neckR = p.capRadius * 0.85;
  const double top = p.bodyHeight + p.neckHeight;
  const double lower = p.direction > 0 ? 0.0 : -p.range, upper = p.direction > 0 ? p.range : 0.0;
  u << "<robot name=\"bottle\">\n"
    << " <material name=\"body\"><color rgba=\"" << rgba(p.bodyRgb) << "\"/></material>\n"
    << " <material name=\"cap\"><color rgba=\"" << rgba(p.capRgb) << "\"/></material>\n"
    << " <link name=\"body\"><inertial><origin xyz=\"0 0 " << p.bodyHeight / 2 << "\"/><mass value=\"0.5\"/>"
    << "<inertia ixx=\"0.002\" iyy=\"0.002\" izz=\"0.001\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
    << "  <visual><origin xyz=\"0 0 " << p.bodyHeight / 2 << "\"/><geometry><cylinder radius=\"" << p.bodyRadius
    << "\" length=\"" << p.bodyHeight << "\"/></geometry><material name=\"body\"/></visual>\n"
    << "  <visual><origin xyz=\"0 0 " << p.bodyHeight + p.neckHeight / 2 << "\"/><geometry><cylinder radius=\"" << neckR
    << "\" length=\"" << p.neckHeight << "\"/></geometry><material name=\"body\"/></visual>\n"
    << "  <collision><origin xyz=\"0 0 " << p.bodyHeight / 2 << "\"/><geometry><cylinder radius=\"" << p.bodyRadius
    << "\" length=\"" << p.bodyHeight << "\"/></geometry></collision>\n"
    << "  <collision><origin xyz=\"0 0 " << p.bodyHeight + p.neckHeight / 2 << "\"/><geometry><cylinder radius=\"" << neckR
    << "\" length=\"" << p.neckHeight << "\"/></geometry></collision>\n"
    << " </link>\n"
    << " <joint name=\"lift\" type=\"prismatic\"><origin xyz=\"0 0 " << top << "\"/><parent link=\"body\"/>"
    << "<child link=\"carrier\"/><axis xyz=\"0 0 1\"/><limit lower=\"0\" upper=\"0.1\" effort=\"50\" velocity=\"1\"/></joint>\n"
    << " <link name=\"carrier\"><inertial><mass value=\"0.05\"/>"
    << "<inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
    << " <joint name=\"cap_joint\" type=\"revolute\"><origin xyz=\"0 0 0\"/><parent link=\"carrier\"/>"
    << "<child link=\"cap\"/><axis xyz=\"0 0 1\"/><limit lower=\"" << lower << "\" upper=\"" << upper
    << "\" effort=\"5\" velocity=\"5\"/></joint>\n"
    << " <link name=\"cap\"><inertial><origin xyz=\"0 0 " << p.capHeight / 2 << "\"/><mass value=\"0.05\"/>"
    << "<inertia ixx=\"2e-3\" iyy=\"2e-3\" izz=\"2e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>\n"
    << "  <visual><origin xyz=\"0 0 " << p.capHeight / 2 << "\"/><geometry><cylinder radius=\"" << p.capRadius
    << "\" length=\"" << p.capHeight << "\"/></geometry><material name=\"cap\"/></visual>\n"
    << "  <collision><origin xyz=\"0 0 " << p.capHeight / 2 << "\"/><geometry><cylinder radius=\"" << p.capRadius
    << "\" length=\"" << p.capHeight << "\"/></geometry></collision>\n"
    << " </link>\n</robot>\n";
  return u.str();
}

struct Bottle::Impl {
  World& world;
  BottleParams p;
  Body* body = nullptr;
  int liftLink = -1, capLink = -1;
  std::unique_ptr<btMultiBodyJointLimitConstraint> capLimit, liftLimit;
  std::unique_ptr<btMultiBodyJointMotor> capFriction, liftFriction;
  bool unlocked = false;
  Impl(World& w, const BottleParams& pp) : world(w), p(pp) {}
};

Bottle::Bottle(World& world, const BottleParams& params) : d(std::make_unique<Impl>(world, params)) {
  auto model = World::parseUrdf(bottleUrdf(params), "bottle (seeded)");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(params.x, params.y, 0);
  pose.linear() = Eigen::AngleAxisd(params.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  d->body = &world.addUrdf("bottle", *model, pose, true, kGroupObject);
  d->liftLink = d->body->joint("lift");
  d->capLink = d->body->joint("cap_joint");
  btMultiBody* mb = d->body->mb;
  const double lo = params.direction > 0 ? 0.0 : -params.range, hi = params.direction > 0 ? params.range : 0.0;
  // The thread's end stops and the lock are joint-limit constraints; limits in Bullet are
  // soft, so they are given a large impulse budget.
  d->capLimit = std::make_unique<btMultiBodyJointLimitConstraint>(mb, d->capLink, btScalar(lo), btScalar(hi));
  d->liftLimit = std::make_unique<btMultiBodyJointLimitConstraint>(mb, d->liftLink, 0, 0);
  // Thread and seal friction: velocity motors with a bounded impulse act as Coulomb friction.
  d->capFriction = std::make_unique<btMultiBodyJointMotor>(mb, d->capLink, 0, btScalar(0.4 * World::kTimeStep));
  d->liftFriction = std::make_unique<btMultiBodyJointMotor>(mb, d->liftLink, 0, btScalar(1.0 * World::kTimeStep));
  for (btMultiBodyConstraint* c : {static_cast<btMultiBodyConstraint*>(d->capLimit.get()),
                                   static_cast<btMultiBodyConstraint*>(d->liftLimit.get())})
    c->setMaxAppliedImpulse(btScalar(500 * World::kTimeStep));
  world.addConstraint(d->capLimit.get());
  world.addConstraint(d->liftLimit.get());
  world.addConstraint(d->capFriction.get());
  world.addConstraint(d->liftFriction.get());
  world.addPostStepHook([this] {
    if (!d->unlocked && std::abs(capAngle()) >= BottleParams::kUnlockFraction * d->p.range) {
      d->unlocked = true; // a cap off its thread stays off
      d->liftLimit->setUpperBound(btScalar(0.1));
    }
  });
}

Bottle::~Bottle() = default;

std::vector<FunctionalPart> Bottle::parts() const { return {{"cap", "cap"}}; }

Eigen::Vector3d Bottle::lookAt() const {
  return Eigen::Vector3d(d->p.x, d->p.y, 0.75 * d->p.bodyHeight);
}

double Bottle::capAngle() const { return d->body->mb->getJointPos(d->capLink); }
double Bottle::lift() const { return d->body->mb->getJointPos(d->liftLink); }
bool Bottle::unlocked() const { return d->unlocked; }
const BottleParams& Bottle::params() const { return d->p; }

Verdict Bottle::judge() const {
  Verdict v;
  v.quantity = "cap lift (m)";
  v.progress = lift();
  v.threshold = BottleParams::kSuccessLift;
  v.success = v.progress > v.threshold;
  std::ostringstream m;
  m << mechanismSummary() << "; cap turned " << capAngle() << " rad, lift " << (unlocked() ? "unlocked" : "locked");
  v.mechanism = m.str();
  return v;
}

std::string Bottle::mechanismSummary() const {
  std::ostringstream s;
  s << "cap opens " << (d->p.direction > 0 ? "counter-clockwise" : "clockwise") << " (seen from above), range "
    << d->p.range << " rad, unlocks at " << BottleParams::kUnlockFraction * d->p.range << " rad";
  return s.str();
}

} // namespace adarpg::sim
