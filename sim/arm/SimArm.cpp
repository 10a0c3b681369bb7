#include "sim/arm/SimArm.h"
#include "sim/arm/ArmPaths.h"
#include "sim/arm/GraspAssist.h"
#include "sim/arm/KinematicChain.h"
#include "sim/arm/NullSpace.h"
#include "core/common/Error.h"
#include "sim/physics/World.h"

#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <QFile>
#include <urdf_model/model.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

namespace adarpg::sim {
namespace {

constexpr int kDof = 7;
// Joint impedance per joint (Nm/rad, Nms/rad): the stiffness a Panda's joint impedance mode
// defaults to, damping near critical for the link inertias.
const std::array<double, kDof> kStiffness = {600, 600, 600, 600, 250, 150, 50};
const std::array<double, kDof> kDamping = {40, 40, 40, 40, 12, 8, 3};
// The start posture: gripper pointing down above the table in front of the base, the wrist
// in the middle of its range so that a held part can be turned far either way.
const std::array<double, kDof> kHome = {0.0, -0.5, 0.0, -2.3, 0.0, 1.8, 0.0};

Eigen::VectorXd homePosture() { return Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(kHome.data()); }

constexpr double kFingerOpen = 0.04;
// Finger force saturates at the 70 N a Panda gripper holds continuously.
constexpr double kFingerStiffness = 3000, kFingerDamping = 10, kFingerForce = 70;
constexpr double kFingerSpeed = 0.1; // m/s
// An eased grip's fingers pass through the part they held until each has moved this far (m).
constexpr double kEaseClear = 0.001;
constexpr double kTcpFromHand = 0.1034;
// The finger pads (arm7.urdf) start 58.4 mm from the hand and are 54 mm long: their ends lie
// beyond the tool point, and a touch with the gripper closed meets a part with them.
constexpr double kFingerFromHand = 0.0584, kFingerLength = 0.054;
// The hand's collision box (arm7.urdf): half its size along the tool's x, y and z, centred
// 30 mm out of the hand's base.
const Eigen::Vector3d kHandHalfBox{0.025, 0.1, 0.025};
constexpr double kHandBoxFromHand = 0.03;
// Tracking error at which a motion counts as blocked by an unexpected contact.
constexpr double kBlockedDistance = 0.03, kBlockedAngle = 0.3;

std::string loadArmUrdf() {
  QFile f(":/robots/arm7.urdf");
  if (!f.open(QIODevice::ReadOnly)) throw Error("sim", "the embedded arm model :/robots/arm7.urdf is missing");
  return f.readAll().toStdString();
}

} // namespace

struct SimArm::Impl {
  World& world;
  ArmGains gains;
  std::shared_ptr<urdf::ModelInterface> model;
  Body* arm = nullptr;
  std::unique_ptr<KinematicChain> chain;
  std::array<int, kDof> jointLink{};
  std::array<int, 2> fingerLink{};
  int handLink = -1;
  Eigen::VectorXd qDes = Eigen::VectorXd::Zero(kDof);
  Eigen::VectorXd qDesVel = Eigen::VectorXd::Zero(kDof); ///< feed-forward, so tracking does not lag
  Eigen::VectorXd posture = Eigen::VectorXd::Zero(kDof);
  double fingerTarget = kFingerOpen;
  double fingerSetpoint = kFingerOpen;
  std::unique_ptr<btMultiBodyGearConstraint> fingerGear;
  std::unique_ptr<GraspAssist> grasp;
  std::string stopReason; ///< set by requestStop(): the motion under way ends at the next tick

  Impl(World& w, const ArmGains& g) : world(w), gains(g) {}

  Eigen::VectorXd q() const {
    Eigen::VectorXd v(kDof);
    for (int i = 0; i < kDof; ++i) v[i] = arm->mb->getJointPos(jointLink[std::size_t(i)]);
    return v;
  }
  Eigen::VectorXd qd() const {
    Eigen::VectorXd v(kDof);
    for (int i = 0; i < kDof; ++i) v[i] = arm->mb->getJointVel(jointLink[std::size_t(i)]);
    return v;
  }

  void control() {
    btMultiBody* mb = arm->mb;
    const btVector3 g = world.bullet().getGravity();
    // Gravity compensation: the weight of each link cancelled at its centre of mass, which
    // is exactly the joint torque g(q) of the model.
    for (int i = 0; i < mb->getNumLinks(); ++i) mb->addLinkForce(i, -g * mb->getLinkMass(i));
    const Eigen::VectorXd tau = gains.control == ArmGains::Control::Cartesian ? cartesianTorque() : jointTorque();
    const auto& limit = chain->effort();
    for (int i = 0; i < kDof; ++i)
      mb->addJointTorque(jointLink[std::size_t(i)], btScalar(std::clamp(tau[i], -limit[i], limit[i])));
    // The set point moves at the gripper's finger speed, so the fingers meet a part gently
    // and then squeeze with the force limit instead of slamming through it.
    const double ramp = kFingerSpeed * World::kTimeStep;
    fingerSetpoint += std::clamp(fingerTarget - fingerSetpoint, -ramp, ramp);
    for (int f : fingerLink) {
      double force = kFingerStiffness * (fingerSetpoint - mb->getJointPos(f)) - kFingerDamping * mb->getJointVel(f);
      mb->addJointTorque(f, btScalar(std::clamp(force, -kFingerForce, kFingerForce)));
    }
  }

  Eigen::VectorXd jointTorque() const {
    const Eigen::VectorXd e = qDes - q();
    const Eigen::VectorXd v = qd();
    Eigen::VectorXd tau(kDof);
    for (int i = 0; i < kDof; ++i)
      tau[i] = gains.stiffnessScale * kStiffness[std::size_t(i)] * e[i] -
               std::sqrt(gains.stiffnessScale) * kDamping[std::size_t(i)] * (v[i] - qDesVel[i]);
    return tau;
  }

  /// Impedance at the tool point toward the pose the IK path's joint target puts it in.
  Eigen::VectorXd cartesianTorque() const {
    const Eigen::VectorXd qn = q(), v = qd();
    const Eigen::Isometry3d x = tcp(qn), xd = tcp(qDes);
    const Eigen::MatrixXd J = chain->jacobian(qn);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = xd.translation() - x.translation();
    const Eigen::AngleAxisd rot(xd.linear() * x.linear().transpose());
    e.tail<3>() = rot.angle() * rot.axis();
    const Eigen::Matrix<double, 6, 1> velErr = J * (qDesVel - v);
    const double kt = gains.stiffnessScale * gains.translationalStiffness;
    const double kr = gains.stiffnessScale * gains.rotationalStiffness;
    // Critical damping for an effective mass of 2 kg and inertia of 0.05 kg m^2 at the tool.
    const double dt = 2 * gains.dampingRatio * std::sqrt(kt * 2.0), dr = 2 * gains.dampingRatio * std::sqrt(kr * 0.05);
    Eigen::Matrix<double, 6, 1> wrench;
    wrench.head<3>() = kt * e.head<3>() + dt * velErr.head<3>();
    wrench.tail<3>() = kr * e.tail<3>() + dr * velErr.tail<3>();
    Eigen::VectorXd tau = J.transpose() * wrench;
    // The redundant joint follows the IK posture without disturbing the tool: the pull is
    // projected through the dynamically consistent N = I - J^T (J M^-1 J^T)^-1 J M^-1, so it
    // accelerates the tool by nothing and a held part feels none of it. (The static projector
    // I - J^T (J^+)^T ignores the mass matrix: its torques still accelerate the tool, which a
    // held part then resists.)
    const double kn = gains.stiffnessScale * gains.nullSpaceStiffness;
    tau += nullSpaceProjector(J) * (kn * (qDes - qn) - 2 * std::sqrt(kn * 0.1) * v);
    return tau;
  }

  /// The dynamically consistent projector at the current posture. Before the first step
  /// Bullet has no factorisation yet, and the static projector (M = I) stands in.
  Eigen::MatrixXd nullSpaceProjector(const Eigen::MatrixXd& J) const {
    Eigen::MatrixXd Minv;
    if (world.time() > 0) Minv = inverseMassMatrix(*arm->mb, armJointLinks());
    if (Minv.size() == 0) Minv = Eigen::MatrixXd::Identity(kDof, kDof);
    return dynamicallyConsistentNullSpace(J, Minv);
  }

  std::vector<int> armJointLinks() const { return {jointLink.begin(), jointLink.end()}; }

  /// Creates the grasp assist when both fingers touch the same object link; the fingers
  /// then stop where they touched.
  void tryAttach() {
    if (grasp->tryAttach()) fingerTarget = fingerSetpoint = arm->mb->getJointPos(fingerLink[0]);
  }

  void settle(double maxSeconds) {
    const int steps = int(maxSeconds / World::kTimeStep);
    for (int s = 0; s < steps; ++s) {
      world.step();
      if (s > 12 && qd().cwiseAbs().maxCoeff() < 0.01) break;
    }
  }

  Eigen::Isometry3d tcp(const Eigen::VectorXd& qq) const { return chain->forward(qq); }

  std::vector<Eigen::VectorXd> linePath(const Eigen::Isometry3d& goal, std::string& why) const;
  double lineDuration(const Eigen::Isometry3d& goal) const;
  std::optional<Eigen::VectorXd> freeGoal(const Eigen::Isometry3d& goal) const;
  double postureCost(const Eigen::VectorXd& qq) const;
  MotionResult jointMotion(const Eigen::VectorXd& q1, double maxSeconds, const Eigen::Isometry3d& goal);
  MotionResult execute(const std::vector<Eigen::VectorXd>& path, double duration, double maxSeconds,
                       const Eigen::Isometry3d& goal);
};

SimArm::SimArm(World& world, const ArmGains& gains) : d(std::make_unique<Impl>(world, gains)) {
  d->model = World::parseUrdf(loadArmUrdf(), ":/robots/arm7.urdf");
  d->arm = &world.addUrdf("arm", *d->model, Eigen::Isometry3d::Identity(), true, kGroupArm);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.translation().z() = kTcpFromHand;
  d->chain = std::make_unique<KinematicChain>(*d->model, "hand", tool);
  for (int i = 0; i < kDof; ++i) d->jointLink[std::size_t(i)] = d->arm->joint(d->chain->jointNames()[std::size_t(i)]);
  d->fingerLink = {d->arm->joint("finger_joint1"), d->arm->joint("finger_joint2")};
  d->handLink = d->arm->link("hand");
  d->grasp = std::make_unique<GraspAssist>(world, *d->arm, d->handLink, d->fingerLink, gains.graspBreakForce);
  d->posture = homePosture();
  for (int i = 0; i < kDof; ++i) d->arm->mb->setJointPos(d->jointLink[std::size_t(i)], btScalar(kHome[std::size_t(i)]));
  for (int f : d->fingerLink) d->arm->mb->setJointPos(f, btScalar(kFingerOpen));
  // The fingers move together, as a parallel gripper's rack does: a finger that touches first
  // does not shove the hand aside while the other is still closing.
  d->fingerGear = std::make_unique<btMultiBodyGearConstraint>(d->arm->mb, d->fingerLink[0], d->arm->mb,
                                                              d->fingerLink[1], btVector3(0, 0, 0), btVector3(0, 0, 0),
                                                              btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
  d->fingerGear->setGearRatio(-1);
  d->fingerGear->setErp(0.2);
  d->fingerGear->setMaxAppliedImpulse(btScalar(200 * World::kTimeStep));
  world.addConstraint(d->fingerGear.get());
  d->qDes = d->posture;
  updateColliders(*d->arm->mb);
  world.addPreStepHook([this] { d->control(); });
  world.addPostStepHook([this] { d->grasp->check(); });
}

SimArm::~SimArm() {
  d->grasp->release();
  d->world.removeConstraint(d->fingerGear.get());
}

Pose SimArm::endEffector() const {
  const Eigen::Isometry3d t = d->tcp(d->q());
  Pose p;
  p.position = t.translation();
  p.orientation = Eigen::Quaterniond(t.rotation());
  return p;
}

namespace {

Eigen::Isometry3d toIsometry(const Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = p.orientation.normalized().toRotationMatrix();
  t.translation() = p.position;
  return t;
}

} // namespace

std::vector<Eigen::VectorXd> SimArm::Impl::linePath(const Eigen::Isometry3d& goal, std::string& why) const {
  // How far the exact solve may jump the joints (see linePath): far under Cartesian impedance.
  const double maxJump = gains.control == ArmGains::Control::Cartesian ? 1.0 : 0.2;
  return sim::linePath(*chain, tcp(q()), qDes, posture, goal, maxJump, why);
}

double SimArm::Impl::postureCost(const Eigen::VectorXd& qq) const { return sim::postureCost(*chain, q(), qq); }

std::optional<Eigen::VectorXd> SimArm::Impl::freeGoal(const Eigen::Isometry3d& goal) const {
  return sim::freeGoal(*chain, goal, {qDes, posture, homePosture()}, q());
}

MotionResult SimArm::Impl::execute(const std::vector<Eigen::VectorXd>& path, double duration, double maxSeconds,
                                   const Eigen::Isometry3d& goal) {
  MotionResult r;
  stopReason.clear(); // a stop asked for between motions is the caller's to refuse the next one
  const double t0 = world.time();
  const int n = int(path.size()) - 1;
  // Execute: the impedance controller tracks the interpolated joint targets.
  const int steps = std::max(1, int(duration / World::kTimeStep));
  int blockedSteps = 0;
  // Under Cartesian impedance the tracking error is the wrench the arm applies: a motion is
  // blocked once that exceeds the force or torque limit, as a wrist sensor would tell.
  double blockedDistance = kBlockedDistance, blockedAngle = kBlockedAngle;
  if (gains.control == ArmGains::Control::Cartesian) {
    const double s = gains.stiffnessScale;
    blockedDistance = std::min(kBlockedDistance, gains.maxHeldForce / (s * gains.translationalStiffness));
    blockedAngle = std::min(kBlockedAngle, gains.maxHeldTorque / (s * gains.rotationalStiffness));
  }
  const double tare = grasp->force(); // the held-force limit counts what this motion adds
  for (int s = 1; s <= steps; ++s) {
    const double u = double(s) / steps * n;
    const int k = std::min(n - 1, int(u));
    const double f = u - k;
    const Eigen::VectorXd next = (1 - f) * path[std::size_t(k)] + f * path[std::size_t(k + 1)];
    qDesVel = (next - qDes) / World::kTimeStep;
    qDes = next;
    world.step();
    if (!stopReason.empty()) { // an emergency stop seen at this tick: hold where the arm is
      r.note = "stopped: " + stopReason;
      stopReason.clear();
      qDes = q();
      break;
    }
    if (world.time() - t0 > maxSeconds) {
      r.note = "time limit reached";
      break;
    }
    // A motion that something resists is stopped where it is, as a compliant arm with a
    // force limit would: the tracking error stands for the force the impedance builds up.
    const Eigen::Isometry3d want = tcp(qDes), have = tcp(q());
    const bool strained = (want.translation() - have.translation()).norm() > blockedDistance ||
                          Eigen::AngleAxisd(want.linear() * have.linear().transpose()).angle() > blockedAngle;
    blockedSteps = strained ? blockedSteps + 1 : 0;
    if (blockedSteps * World::kTimeStep > 0.1 || grasp->force() - tare > gains.maxHeldForce) {
      qDes = q();
      break;
    }
  }
  qDesVel.setZero();
  settle(std::min(0.6, std::max(0.0, maxSeconds - (world.time() - t0))));
  const Eigen::Isometry3d end = tcp(q());
  const double posErr = (end.translation() - goal.translation()).norm();
  const double angErr = Eigen::AngleAxisd(goal.linear() * end.linear().transpose()).angle();
  r.reached = posErr < 0.01 && angErr < 0.06;
  if (!r.reached && r.note.empty()) {
    r.collided = true;
    r.note = "blocked " + std::to_string(int(posErr * 1000)) + " mm / " + std::to_string(int(angErr * 180 / M_PI)) +
             " deg short of the target";
  }
  r.seconds = world.time() - t0;
  return r;
}

double SimArm::Impl::lineDuration(const Eigen::Isometry3d& goal) const {
  const Eigen::Isometry3d start = tcp(q());
  const double dist = (goal.translation() - start.translation()).norm();
  const double ang = Eigen::AngleAxisd(goal.linear() * start.linear().transpose()).angle();
  return std::max({0.2, dist / gains.maxLinearSpeed, ang / gains.maxAngularSpeed});
}

MotionResult SimArm::moveTo(const Pose& target, double maxSeconds) {
  const Eigen::Isometry3d goal = toIsometry(target);
  MotionResult r;
  const auto path = d->linePath(goal, r.note);
  if (path.empty()) return r;
  return d->execute(path, d->lineDuration(goal), maxSeconds, goal);
}

MotionResult SimArm::moveFree(const Pose& target, double maxSeconds) {
  const Eigen::Isometry3d goal = toIsometry(target);
  std::string why;
  const auto line = d->linePath(goal, why);
  // The straight line, unless it ends in a posture much poorer than a joint-space path's. No
  // cost is below 0, so a line ending at a cost of 0.5 or less needs no other solutions.
  const double lineCost = line.empty() ? 0.0 : d->postureCost(line.back());
  if (!line.empty() && lineCost <= 0.5) return d->execute(line, d->lineDuration(goal), maxSeconds, goal);
  const auto q1 = d->freeGoal(goal);
  if (!line.empty() && (!q1 || lineCost <= d->postureCost(*q1) + 0.5))
    return d->execute(line, d->lineDuration(goal), maxSeconds, goal);
  if (!q1) {
    MotionResult r;
    r.note = "the target is out of reach (" + why + ", and no joint-space solution)";
    return r;
  }
  return d->jointMotion(*q1, maxSeconds, goal);
}

bool SimArm::reachesAgainst(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) const {
  const Eigen::Vector3d z = -normal.normalized();
  const Eigen::Vector3d helper = std::abs(z.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  Eigen::Matrix3d R;
  R.col(0) = helper.cross(z).normalized();
  R.col(1) = z.cross(R.col(0));
  R.col(2) = z;
  for (int quarter = 0; quarter < 4; ++quarter) {
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.linear() = R * Eigen::AngleAxisd(quarter * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    at.translation() = point;
    Eigen::Isometry3d before = at;
    before.translation() = point + 0.10 * normal.normalized();
    if (d->freeGoal(at) && d->freeGoal(before)) return true;
  }
  return false;
}

Pose SimArm::roomiestRoll(const Pose& target, double symmetry) const {
  const auto q1 = d->freeGoal(toIsometry(target));
  if (!q1) return target;
  // The last joint turns the hand about the approach axis itself, so a target turned by an
  // angle is reached by the same posture with that joint turned by the same angle.
  const int wrist = kDof - 1;
  double turn = 0.5 * (d->chain->lower()[wrist] + d->chain->upper()[wrist]) - (*q1)[wrist];
  if (symmetry > 0) turn = symmetry * std::round(turn / symmetry);
  Pose p = target;
  p.orientation = target.orientation * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ());
  return p;
}

MotionResult SimArm::moveClear(double maxSeconds) {
  const Eigen::VectorXd home = homePosture();
  return d->jointMotion(home, maxSeconds, d->tcp(home));
}

/// A straight line in joint space to `q1`, paced by the tool's path as a Cartesian line is.
MotionResult SimArm::Impl::jointMotion(const Eigen::VectorXd& q1, double maxSeconds, const Eigen::Isometry3d& goal) {
  // The new posture is the one later straight lines keep to in the null space.
  posture = q1;
  const double span = (q1 - qDes).cwiseAbs().maxCoeff();
  const int n = std::max(1, int(std::ceil(span / 0.02)));
  std::vector<Eigen::VectorXd> path;
  double length = 0, turn = 0; // of the tool's path, which sets the pace as on a straight line
  for (int k = 0; k <= n; ++k) {
    path.push_back(qDes + (q1 - qDes) * (double(k) / n));
    if (k == 0) continue;
    const Eigen::Isometry3d a = tcp(path[std::size_t(k - 1)]), b = tcp(path[std::size_t(k)]);
    length += (b.translation() - a.translation()).norm();
    turn += Eigen::AngleAxisd(b.linear() * a.linear().transpose()).angle();
  }
  const double duration = std::max(
      {0.3, span / gains.maxJointSpeed, length / gains.maxLinearSpeed, turn / gains.maxAngularSpeed});
  return execute(path, duration, maxSeconds, goal);
}

void SimArm::setGripper(bool closed) { moveFingers(closed ? 0.0 : kFingerOpen); }

void SimArm::openGripperTo(double width) {
  // A grip eased to a width keeps the part it held between fingers that touch it again at once:
  // a door let go of falls onto them, not through them.
  moveFingers(std::isfinite(width) ? std::clamp(width / 2, 0.0, kFingerOpen) : kFingerOpen, false);
}

void SimArm::moveFingers(double each, bool passThrough) {
  const bool closed = each <= 0.0;
  if (!closed) d->grasp->release();
  d->fingerTarget = each;
  const double from = d->arm->mb->getJointPos(d->fingerLink[0]);
  const int steps = int(1.0 / World::kTimeStep);
  for (int s = 0; s < steps; ++s) {
    d->world.step();
    // Eased, the fingers touch the part again as soon as they have cleared the squeeze.
    if (!passThrough && std::abs(d->arm->mb->getJointPos(d->fingerLink[0]) - from) > kEaseClear)
      d->grasp->restoreFingerCollisions();
    const double v = std::abs(d->arm->mb->getJointVel(d->fingerLink[0])) +
                     std::abs(d->arm->mb->getJointVel(d->fingerLink[1]));
    if (d->fingerSetpoint == d->fingerTarget && v < 1e-3) break;
  }
  if (!closed) d->grasp->restoreFingerCollisions();
  if (closed && !d->grasp->holding()) d->tryAttach();
}

void SimArm::requestStop(const std::string& why) { d->stopReason = why.empty() ? "stop requested" : why; }

double SimArm::fingertipReach() const { return kFingerFromHand + kFingerLength - kTcpFromHand; }

Eigen::AlignedBox3d SimArm::handBoxAt(const Eigen::Isometry3d& tool) {
  const Eigen::Vector3d centre = tool * Eigen::Vector3d(0, 0, kHandBoxFromHand - kTcpFromHand);
  const Eigen::Vector3d half = tool.linear().cwiseAbs() * kHandHalfBox;
  return Eigen::AlignedBox3d(centre - half, centre + half);
}

bool SimArm::holding() const { return d->grasp->holding(); }

JointState SimArm::jointState() const {
  JointState s;
  s.names = d->chain->jointNames();
  const Eigen::VectorXd q = d->q();
  s.positions.assign(q.data(), q.data() + q.size());
  s.gripperWidth = 0;
  for (int f : d->fingerLink) s.gripperWidth += d->arm->mb->getJointPos(f);
  return s;
}

void SimArm::holdHere() {
  // Follow the arm for a moment, so whatever resisted the last motion pushes it back to where
  // no strain is left, then hold there.
  for (int s = 0; s < int(0.15 / World::kTimeStep); ++s) {
    d->qDes = d->q();
    d->world.step();
  }
  d->qDes = d->q();
  d->settle(0.3);
}

} // namespace adarpg::sim
