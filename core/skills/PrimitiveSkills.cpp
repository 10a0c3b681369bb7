#include "skills/PrimitiveSkills.h"
#include "common/Error.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace adarpg {
namespace {

constexpr double kUnwindTurn = M_PI / 3; // the hand turned this far since it last took hold

std::string mm(double m) { return std::to_string(int(std::lround(m * 1000))) + " mm"; }
std::string deg(double r) { return std::to_string(int(std::lround(r * 180 / M_PI))) + " deg"; }

// A rotation's screw axis is measured once the hand has turned this far (rad) ...
constexpr double kMinScrewAngle = 2.0 * M_PI / 180;
// ... and followed when it lies this far (m) from the tool point, or tilts this far (rad)
// from the gripper axis; an axis farther than the last is no part's joint.
constexpr double kMinPivotOffset = 0.01, kMinAxisTilt = 0.1, kMaxPivotOffset = 0.4;
// A touch whose fingers stop this far (m) from the target did not reach the surface.
constexpr double kTouchGap = 0.01;
// A return to the clear posture shorter than this (m) cannot have uncovered anything.
constexpr double kClearMove = 0.05;
// A grasp's last approach that stops this far (m) from the grasp pose is blocked by something
// other than the part; another face is tried.
constexpr double kShortApproach = 0.03;
// A fingertip's half-width (m): the fingers close from just outside the selected region, so the
// body within this of it lies between them.
constexpr double kFingertipHalfWidth = 0.01;

Pose offset(const Pose& p, const Eigen::Vector3d& worldDelta) {
  Pose q = p;
  q.position += worldDelta;
  return q;
}

} // namespace

namespace {

// The points the paper's rule selects: those scoring above the threshold, or the best-scoring
// tenth when none does.
std::vector<std::size_t> selectPoints(const std::vector<float>& scores, double threshold) {
  std::vector<std::size_t> sel;
  for (std::size_t i = 0; i < scores.size(); ++i)
    if (scores[i] >= threshold) sel.push_back(i);
  if (sel.empty()) {
    std::vector<std::size_t> idx(scores.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return scores[a] > scores[b]; });
    sel.assign(idx.begin(), idx.begin() + std::max<std::ptrdiff_t>(1, std::ptrdiff_t(idx.size() / 10)));
  }
  return sel;
}

// Dominant normals: the normal that most of the part's points agree with (within 20 degrees),
// averaged over its supporters, then the same among the normals more than 45 degrees from
// every mode found so far (another face of the part), while a mode keeps a tenth of the
// points. A mean over all normals would tilt toward the sides.
std::vector<Eigen::Vector3d> normalModes(const PartCloud& cloud, std::size_t maxModes) {
  const std::size_t n = cloud.size(), stride = std::max<std::size_t>(1, n / 400);
  const float cosTol = float(std::cos(20.0 * M_PI / 180)), cosApart = float(std::cos(45.0 * M_PI / 180));
  std::vector<Eigen::Vector3d> modes;
  std::size_t firstSupport = 0;
  while (modes.size() < maxModes) {
    const auto free = [&](const Eigen::Vector3f& v) {
      for (const auto& m : modes)
        if (v.dot(m.cast<float>()) > cosApart) return false;
      return true;
    };
    std::size_t bestSupport = 0;
    Eigen::Vector3d bestNormal = Eigen::Vector3d::UnitZ();
    for (std::size_t a = 0; a < n; a += stride) {
      const Eigen::Vector3f& na = cloud.normals[a];
      if (!free(na)) continue;
      std::size_t support = 0;
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (std::size_t b = 0; b < n; b += stride) {
        const Eigen::Vector3f& nb = cloud.normals[b];
        if (free(nb) && na.dot(nb) > cosTol) { ++support; sum += nb; }
      }
      if (support > bestSupport) { bestSupport = support; bestNormal = sum.normalized().cast<double>(); }
    }
    if (modes.empty()) firstSupport = bestSupport;
    else if (bestSupport == 0 || bestSupport * 10 < (n + stride - 1) / stride) break;
    modes.push_back(bestNormal);
    if (firstSupport == 0) break; // no normals at all: the default approach from above
  }
  return modes;
}

// Depth along the approach: the high points lie on the affordance surface itself (a cap's
// top, a lever's front face), so their mean is the surface, and fingertips sent 5 mm past it
// pinch a rim or a fin. The depth comes instead from the part's body under the selected
// region: every point of the cloud whose footprint across the approach lies within the
// selected points' footprint (at least a finger's half-width), averaged along the approach.
// Never shallower than the selected points; with every point selected (uniform scores) it is
// their mean, as before.
Eigen::Vector3d bodyDepthPoint(const PartCloud& cloud, const std::vector<std::size_t>& sel, const Eigen::Vector3d& mean,
                               const Eigen::Vector3d& normal) {
  const Eigen::Vector3d zApproach = -normal;
  auto across = [&](const Eigen::Vector3d& d) { return (d - d.dot(zApproach) * zApproach).norm(); };
  double footprint = 0;
  double selDepth = 0;
  for (auto i : sel) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    footprint = std::max(footprint, across(d));
    selDepth += d.dot(zApproach);
  }
  footprint += kFingertipHalfWidth;
  selDepth /= double(sel.size()); // zero up to rounding: `mean` is their mean
  double bodyDepth = 0;
  std::size_t under = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d d = cloud.points[i].cast<double>() - mean;
    if (across(d) <= footprint) { bodyDepth += d.dot(zApproach); ++under; }
  }
  return under > 0 ? Eigen::Vector3d(mean + std::max(0.0, bodyDepth / double(under) - selDepth) * zApproach) : mean;
}

// Approach against the normal. A parallel gripper closes across the part's narrowest extent
// seen along the approach (a bar's width, not its length; symmetry half a turn), the whole
// part's, as its faces give the approach: a handful of selected points in a bar's middle is
// round and would leave the fingers along the bar; for a round
// part any closing direction does (symmetry 0), so the finger axis stays as close to the
// current one as it can and the wrist twists no more than it must, unless a long turn since the
// last hold asks for the wrist to be unwound (approach()).
// `spread` is the part's scatter matrix about its centroid (partSpread()), the same for every
// face tried.
GraspChoice orientGrasp(const Eigen::Matrix3d& spread, std::size_t selected, const Eigen::Vector3d& point,
                        const Eigen::Vector3d& normal, const SkillParams& params, const Pose& current) {
  GraspChoice g;
  g.selected = selected;
  g.point = point;
  g.normal = normal;
  const Eigen::Vector3d z = -g.normal;
  Eigen::Vector3d y = current.axis(1) - current.axis(1).dot(z) * z;
  if (y.norm() < 1e-3) y = current.axis(0) - current.axis(0).dot(z) * z;
  y.normalize();
  const Eigen::Vector3d u = y, v = z.cross(y);
  Eigen::Matrix<double, 3, 2> across;
  across << u, v;
  const Eigen::Matrix2d cov = across.transpose() * spread * across; // the spread seen along the approach
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> pca(cov);
  if (pca.eigenvalues()(0) < 0.25 * pca.eigenvalues()(1)) { // twice as long as wide: close across it
    const Eigen::Vector2d minor = pca.eigenvectors().col(0);
    Eigen::Vector3d narrow = minor.x() * u + minor.y() * v;
    if (narrow.dot(y) < 0) narrow = -narrow;
    y = narrow.normalized();
    g.symmetry = M_PI;
  }
  const Eigen::Vector3d x = y.cross(z);
  Eigen::Matrix3d R;
  R.col(0) = x; R.col(1) = y; R.col(2) = z;
  g.pose.orientation = Eigen::Quaterniond(R);
  g.pose.position = g.point + params.graspDepth * z;
  return g;
}

// Sum of (p - centroid)(p - centroid)^T over the part's points.
Eigen::Matrix3d partSpread(const PartCloud& cloud) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : cloud.points) centroid += q.cast<double>();
  centroid /= double(cloud.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const auto& q : cloud.points) {
    const Eigen::Vector3d d = q.cast<double>() - centroid;
    spread += d * d.transpose();
  }
  return spread;
}

} // namespace

std::vector<GraspChoice> graspCandidates(const PartCloud& cloud, const std::vector<float>& scores,
                                         const SkillParams& params, const Pose& current, std::size_t maxCount) {
  if (cloud.size() == 0) throw Error("afford", "the part cloud is empty: no grasp can be chosen");
  if (scores.size() != cloud.size())
    throw Error("afford", "affordance gave " + std::to_string(scores.size()) + " scores for " +
                              std::to_string(cloud.size()) + " points");
  const std::vector<std::size_t> sel = selectPoints(scores, params.scoreThreshold);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (auto i : sel) mean += cloud.points[i].cast<double>();
  mean /= double(sel.size());
  // The approach is against the faces of the whole part, most supported first: the selected
  // points say where on the part the hand goes, not which way it comes. A part model's high
  // scores spill over edges (a knob's rim, a handle's upper side, a lever's end), and their own
  // normals, or those of the points around them, then tilt the approach 25-35 degrees off the
  // face the hand meets, which stops the fingers short of it. With every point selected
  // (uniform scores) this is the same rule.
  const Eigen::Matrix3d spread = partSpread(cloud);
  std::vector<GraspChoice> out;
  for (const auto& n : normalModes(cloud, std::max<std::size_t>(1, maxCount)))
    out.push_back(orientGrasp(spread, sel.size(), bodyDepthPoint(cloud, sel, mean, n), n, params, current));
  return out;
}

GraspChoice chooseGrasp(const PartCloud& cloud, const std::vector<float>& scores,
                        const SkillParams& params, const Pose& current) {
  return graspCandidates(cloud, scores, params, current, 1).front();
}

PrimitiveSkills::PrimitiveSkills(Arm& arm, Locator locate, SkillParams params)
    : arm_(arm), locate_(std::move(locate)), p_(params) {}

bool PrimitiveSkills::inWorkspace(const Eigen::Vector3d& q) const {
  return (q.array() >= p_.workspaceMin.array()).all() && (q.array() <= p_.workspaceMax.array()).all();
}

bool PrimitiveSkills::approach(const std::string& part, bool grasp, std::string& note,
                               std::optional<GraspChoice>& chosen) {
  if (arm_.holding()) arm_.setGripper(false);
  LocatedPart located;
  try {
    located = locate_(part);
  } catch (const Error& e) {
    // The arm left where a failed approach stopped may hide the part: clear the camera's view
    // and look once more, unless the arm was out of the view already.
    note = e.stage() + ": " + e.what();
    const Eigen::Vector3d before = arm_.endEffector().position;
    const MotionResult cleared = arm_.moveClear(p_.motionSeconds);
    if (!cleared.reached || (arm_.endEffector().position - before).norm() < kClearMove) return false;
    try {
      located = locate_(part);
    } catch (const Error& again) {
      note += "; again with the arm out of the view: " + again.stage() + ": " + again.what();
      return false;
    }
  }
  std::vector<GraspChoice> candidates;
  try {
    candidates = graspCandidates(located.cloud, located.scores, p_, arm_.endEffector());
  } catch (const Error& e) {
    note = e.what();
    return false;
  }
  // A hand turned well away from how it last closed on a part (a dial turned twice, let go and
  // grasped again) first tries each face of a round part with its wrist brought back toward the
  // middle of its roll, which leaves it room to turn on; where that pre-grasp is not reached,
  // the face as the hand holds it now.
  struct Attempt {
    GraspChoice grasp;
    std::size_t face;
    bool unwound;
  };
  const bool unwind = grasp && heldAt_ &&
                      Eigen::AngleAxisd(arm_.endEffector().orientation * heldAt_->orientation.conjugate()).angle() > kUnwindTurn;
  std::vector<Attempt> attempts;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (unwind && candidates[c].symmetry == 0) {
      GraspChoice rolled = candidates[c];
      rolled.pose = arm_.roomiestRoll(rolled.pose, rolled.symmetry);
      if (Eigen::AngleAxisd(rolled.pose.orientation * candidates[c].pose.orientation.conjugate()).angle() > kUnwindTurn / 2)
        attempts.push_back({rolled, c, true});
    }
    attempts.push_back({candidates[c], c, false});
  }
  // The most supported normal first; another face of the part only when the arm cannot reach
  // the pre-grasp in front of this one (out of reach, or blocked on the way), or when a grasp's
  // last approach stops well short of the part (a rim or a neighbour in the way).
  GraspChoice g;
  Pose pre;
  MotionResult m;
  std::string misses, face;
  bool approached = false; // a pre-grasp reached and the last approach made from it
  for (std::size_t a = 0; a < attempts.size() && !approached; ++a) {
    const std::size_t c = attempts[a].face;
    g = attempts[a].grasp;
    lastGrasp_ = g;
    chosen = g;
    pre = offset(g.pose, -p_.approachDistance * g.pose.axis(2));
    if (!inWorkspace(pre.position) || !inWorkspace(g.pose.position)) {
      m.reached = false;
      m.note = "grasp pose outside the workspace";
    } else {
      arm_.setGripper(!grasp); // open to grasp, closed to touch
      m = arm_.moveFree(pre, p_.motionSeconds);
    }
    std::string label = c == 0 ? std::string() : "normal " + std::to_string(c + 1);
    if (attempts[a].unwound) label += label.empty() ? "with the wrist unwound" : " with the wrist unwound";
    else if (a > 0 && attempts[a - 1].face == c) label += label.empty() ? "as held" : " as held";
    const std::string which = std::string(a == 0 ? "" : "; ") + (label.empty() ? "" : label + ": ");
    if (!m.reached) {
      arm_.holdHere();
      misses += which + m.note;
      continue;
    }
    m = arm_.moveTo(g.pose, p_.motionSeconds);
    const double gap = (arm_.endEffector().position - g.pose.position).norm();
    if (grasp && !m.reached && gap >= kShortApproach && a + 1 < attempts.size()) {
      arm_.holdHere();
      arm_.moveTo(pre, p_.motionSeconds);
      misses += which + "stopped " + mm(gap) + " before the grasp";
      continue;
    }
    approached = true;
    if (c > 0) face = " (approached along normal " + std::to_string(c + 1) + " of " + std::to_string(candidates.size()) +
                      " after: " + misses + ")";
    else if (attempts[a].unwound) face = " (with the wrist unwound)";
    else if (a > 0) face = " (after: " + misses + ")";
  }
  if (!approached) {
    note = "pre-grasp not reached: " + misses;
    return false;
  }
  if (!grasp) {
    // A touch succeeds when the fingers got to the surface (reached, or stopped by contact there).
    double gap = (arm_.endEffector().position - g.pose.position).norm();
    arm_.holdHere();
    std::string turned;
    if (!m.reached && gap >= kTouchGap) {
      // Stopped short: the palm, four times as wide across the fingers as along them, may rest
      // on a neighbouring part (a door handle beside a button). Back off, turn the hand a
      // quarter turn about the approach axis and touch again, once.
      const double first = gap;
      Pose turnedPose = g.pose;
      turnedPose.orientation = g.pose.orientation * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
      const Pose turnedPre = offset(turnedPose, -p_.approachDistance * turnedPose.axis(2));
      arm_.moveTo(pre, p_.motionSeconds);
      if (arm_.moveFree(turnedPre, p_.motionSeconds).reached) {
        m = arm_.moveTo(turnedPose, p_.motionSeconds);
        gap = (arm_.endEffector().position - turnedPose.position).norm();
        arm_.holdHere();
        turned = " after the hand turned a quarter turn (" + mm(first) + " short before)";
        if (!m.reached && gap >= kTouchGap) {
          // No better turned: the hand goes back to the first approach, so the skills after
          // this one (a grasp that keeps the finger axis of a round part) start as before.
          arm_.moveTo(turnedPre, p_.motionSeconds);
          arm_.moveFree(pre, p_.motionSeconds);
          m = arm_.moveTo(g.pose, p_.motionSeconds);
          gap = (arm_.endEffector().position - g.pose.position).norm();
          arm_.holdHere();
          turned = " (" + mm(first) + " short, and no closer with the hand turned a quarter turn)";
        }
      } else {
        arm_.moveFree(pre, p_.motionSeconds);
        m = arm_.moveTo(g.pose, p_.motionSeconds);
        gap = (arm_.endEffector().position - g.pose.position).norm();
        arm_.holdHere();
        turned = " (" + mm(first) + " short; the hand could not turn a quarter turn to try again)";
      }
    }
    note = "touched, " + mm(gap) + " from the target" + turned + face;
    return m.reached || gap < kTouchGap;
  }
  arm_.setGripper(true);
  if (arm_.holding()) {
    heldAt_ = arm_.endEffector();
    note = "holding the part" + face;
    return true;
  }
  note = "the fingers closed on nothing" + (m.reached ? std::string() : " (" + m.note + ")") + face;
  arm_.setGripper(false);
  arm_.moveTo(pre, p_.motionSeconds);
  return false;
}

// Both atomic actions run in small increments with deviation correction: each increment
// starts from the measured pose and commands only the action's own degree of freedom, so a
// held part that moves on a joint of its own (a cap's axis a little off the gripper's, a
// door's arc, which also turns the hand) steers the hand instead of being fought by it.
bool PrimitiveSkills::translate(const Eigen::Vector3d& localDir, std::string& note) {
  const Pose start = arm_.endEffector();
  const Eigen::Vector3d dir = start.orientation * localDir;
  if (!inWorkspace(start.position + p_.translationStep * dir)) {
    note = "target outside the workspace";
    return false;
  }
  const int n = std::max(1, int(std::ceil(p_.translationStep / p_.increment)));
  MotionResult m;
  for (int k = 1; k <= n; ++k) {
    const Pose here = arm_.endEffector();
    const double along = (here.position - start.position).dot(dir);
    Pose target = here; // the orientation too follows the part (a door turns the hand it pulls)
    target.position += (k * p_.translationStep / n - along) * dir;
    m = arm_.moveTo(target, p_.motionSeconds / n);
    // The hand may lag the increments by one and a half (a heavy lid follows the compliant
    // hand a few millimetres behind), not more: a soft stop that gives way a little per
    // increment is still a stop.
    if (m.reached && (arm_.endEffector().position - start.position).dot(dir) < (k - 1.5) * p_.translationStep / n) {
      m.reached = false;
      m.note = "blocked: the motion stopped following the command";
    }
    if (!m.reached) break;
  }
  const double moved = (arm_.endEffector().position - start.position).dot(dir);
  if (!m.reached) arm_.holdHere(); // relieve the strain of a blocked motion
  note = "moved " + mm(moved) + " of " + mm(p_.translationStep) + (m.reached ? "" : "; " + m.note);
  return moved >= p_.successFraction * p_.translationStep;
}

// A rotation starts about the gripper's own axis through the tool point. A held part on a
// joint of its own (a portafilter or a lever turning about a hinge beside the grasp, a handle
// grasped at a slant to its axis) lets the hand turn only about that joint: once the hand has
// turned a little, the screw axis of its measured motion is that joint's axis, and the
// remaining increments turn the hand about it, so the arm follows the part's arc instead of
// holding the tool point still against it. Progress is the turn about the axis followed.
bool PrimitiveSkills::rotate(double angle, std::string& note) {
  const Pose start = arm_.endEffector();
  const double sense = angle > 0 ? 1 : -1;
  const int n = std::max(1, int(std::ceil(std::abs(angle) / p_.angleIncrement)));
  const double increment = std::abs(angle) / n;
  Eigen::Vector3d axis = start.axis(2), pivot = start.position;
  bool remote = false; // following a screw axis measured from the hand's motion
  const auto turnedAbout = [&](const Pose& now) {
    const Eigen::AngleAxisd rel(now.orientation * start.orientation.conjugate()); // world frame
    return rel.angle() * rel.axis().dot(axis) * sense;
  };
  // Adopts the screw axis of the motion from `start` to `now` when the turn is large enough to
  // measure it, goes the commanded way, and is not simply the gripper's own axis.
  const auto followPart = [&](const Pose& now) {
    const Eigen::Matrix3d R = (now.orientation * start.orientation.conjugate()).toRotationMatrix();
    const Eigen::AngleAxisd rel(R);
    if (rel.angle() < kMinScrewAngle || sense * rel.axis().dot(start.axis(2)) < std::cos(M_PI / 3)) return false;
    // (I - R) u = p - p0 has the pivot offsets u along the axis as its null space: the least-
    // norm solution is the offset of the axis from the start's tool point.
    const Eigen::Matrix3d A = Eigen::Matrix3d::Identity() - R;
    const Eigen::Vector3d u = A.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV)
                                  .setThreshold(0.1)
                                  .solve(now.position - start.position);
    const Eigen::Vector3d a = rel.axis() * sense;
    if (u.norm() > kMaxPivotOffset) return false;
    if (u.norm() < kMinPivotOffset && std::acos(std::clamp(a.dot(start.axis(2)), -1.0, 1.0)) < kMinAxisTilt)
      return false; // turning about its own axis already (a cap, a knob)
    axis = a;
    pivot = start.position + u;
    remote = true;
    return true;
  };
  MotionResult m;
  bool retried = false;
  for (int k = 1; k <= n; ++k) {
    const Pose here = arm_.endEffector(); // position follows where the part lets the hand go
    if (!remote) followPart(here);
    Pose target = here;
    if (remote) {
      const Eigen::AngleAxisd turn(sense * (k * increment - turnedAbout(here)), axis);
      target.orientation = turn * here.orientation;
      target.position = pivot + turn * (here.position - pivot);
    } else {
      target.orientation = start.orientation * Eigen::AngleAxisd(k * angle / n, Eigen::Vector3d::UnitZ());
    }
    m = arm_.moveTo(target, p_.motionSeconds / n);
    // A turn may lag half an increment, less than a part turns in the fingers before it slips.
    if (m.reached && turnedAbout(arm_.endEffector()) < (k - 0.5) * increment) {
      m.reached = false;
      m.note = "blocked: the turn stopped following the command";
    }
    // Held against the arc of a remote axis the first increments may stall: measured, the
    // axis is followed from here on, once.
    if (!m.reached && !remote && !retried && followPart(arm_.endEffector())) {
      retried = true;
      --k;
      continue;
    }
    if (!m.reached) break;
  }
  const double turned = turnedAbout(arm_.endEffector());
  if (!m.reached) arm_.holdHere();
  note = "turned " + deg(turned) + " of " + deg(std::abs(angle)) + (remote ? " about the part's axis" : "") +
         (m.reached ? "" : "; " + m.note);
  return turned >= p_.successFraction * std::abs(angle);
}

bool PrimitiveSkills::invoke(const SkillCall& call) {
  const auto t0 = std::chrono::steady_clock::now();
  SkillEvent ev;
  ev.call = call;
  std::string& note = ev.note;
  const std::string& n = call.name;
  const bool needsHold = n == "pull_part" || n == "rotate_part" || n == "move_part";
  if (needsHold && !arm_.holding()) {
    note = "no part in the gripper";
    ev.result = false;
  } else if (n == "grasp_part") {
    ev.result = approach(call.part, true, note, ev.grasp);
  } else if (n == "touch_part") {
    ev.result = approach(call.part, false, note, ev.grasp);
  } else if (n == "release_part") {
    arm_.setGripper(false);
    const Pose here = arm_.endEffector();
    const auto m = arm_.moveTo(offset(here, -p_.approachDistance * here.axis(2)), p_.motionSeconds);
    ev.result = m.reached;
    note = m.reached ? "released and backed off" : "released; back-off blocked: " + m.note;
  } else if (n == "push_part") {
    ev.result = translate(Eigen::Vector3d::UnitZ(), note);
  } else if (n == "pull_part") {
    ev.result = translate(-Eigen::Vector3d::UnitZ(), note);
  } else if (n == "move_part") {
    ev.result = translate(Eigen::Vector3d(0, call.flag ? 1.0 : -1.0, 0), note);
  } else if (n == "rotate_part") {
    // Clockwise as seen looking along the approach axis (from the hand toward the part),
    // which is a positive turn about the gripper's z axis.
    ev.result = rotate(call.flag ? p_.rotationStep : -p_.rotationStep, note);
  } else {
    note = "unknown skill '" + n + "'";
    ev.result = false;
  }
  if (needsHold && ev.result && !arm_.holding()) { // moving freely after the part slipped is no success
    ev.result = false;
    note += "; the part slipped out of the gripper";
  }
  ev.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  events_.push_back(ev);
  if (observer_) observer_(events_.back());
  return ev.result;
}

void PrimitiveSkills::log(const std::string& message, int line) {
  logLines_.push_back("line " + std::to_string(line) + ": " + message);
}

} // namespace adarpg
