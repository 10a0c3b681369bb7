#include "core/skills/PrimitiveSkills.h"
#include "core/common/Error.h"
#include "core/skills/SkillApi.h"

#include <Eigen/SVD>

#include <algorithm>
#include <chrono>
#include <cmath>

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
// A touch stopped this far (m) short is tried once more with the hand turned a quarter turn,
// which is kept where it comes at least kTouchCloser (m) nearer: what stopped the fingers may
// be a neighbour under the palm, not the part (a door handle beside a button).
constexpr double kTouchRetry = 0.002, kTouchCloser = 0.001;
// A blocked press that moved the hand this far (m) before it stopped moved the part: it may
// have turned under the fingertips (pressRaisedEnd()).
constexpr double kGaveWay = 0.001;
// A regrip turns the hand back at least this far (rad), with the fingers eased this much (m)
// wider than the handle they held.
constexpr double kMinRegrip = 0.1, kRegripEase = 0.02;
// A return to the clear posture shorter than this (m) cannot have uncovered anything.
constexpr double kClearMove = 0.05;
// A grasp's last approach that stops this far (m) from the grasp pose is blocked by something
// other than the part; another face is tried.
constexpr double kShortApproach = 0.03;
// Fingers that closed on nothing approach once more opened only to the part's width between
// them (within this radius, m, of the grasp point) and this much room (m) on either side, when
// that is narrower than the hand's full opening: fully open fingers may strike what stands
// around a part (the frame above a drawer's handle, the front behind it).
constexpr double kShapeRadius = 0.03, kShapeRoom = 0.008, kHandOpening = 0.08;
// A grasp point this close (m) to one whose hold moved nothing is on the same face.
constexpr double kSameFace = 0.03;

} // namespace

PrimitiveSkills::PrimitiveSkills(Arm& arm, Locator locate, SkillParams params)
    : arm_(arm), locate_(std::move(locate)), p_(params) {}

bool PrimitiveSkills::inWorkspace(const Eigen::Vector3d& q) const {
  return (q.array() >= p_.workspaceMin.array()).all() && (q.array() <= p_.workspaceMax.array()).all();
}

void PrimitiveSkills::noteDeadFace() {
  if (arm_.holding() && pulledInVain_ && !movedWhileHeld_ && lastGrasp_)
    deadFaces_.emplace_back(lastGrasp_->point, lastGrasp_->normal);
  pulledInVain_ = movedWhileHeld_ = false;
}

bool PrimitiveSkills::approach(const std::string& part, bool grasp, std::string& note,
                               std::optional<GraspChoice>& chosen) {
  noteDeadFace();
  touched_.reset();               // remembered again below where this touch succeeds
  if (!grasp) deadFaces_.clear(); // a press may have released what held the part
  if (arm_.holding()) arm_.setGripper(false);
  LocatedPart located;
  try {
    located = locate_(part);
  } catch (const PartRefused& e) {
    note = e.what();
    logLines_.push_back("line " + std::to_string(line_) + ": " + note);
    return false;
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
  // Fingers that closed on nothing at the points chosen (the middle of a door's flat glass) go
  // next for what stands out of the part's face there (its handle), as a hand would.
  std::string proud;
  if (grasp && closedOnNothing_)
    if (auto s = proudPoints(located.cloud, *closedOnNothing_)) {
      located.scores = std::move(*s);
      proud = " (at what stands proud of the part: the fingers had closed on nothing)";
    }
  std::vector<GraspChoice> candidates;
  try {
    candidates = graspCandidates(located.cloud, located.scores, p_, arm_.endEffector(), 3, located.mount);
  } catch (const Error& e) {
    note = e.what();
    return false;
  }
  // A face whose hold moved nothing, though pulled, is tried after the part's other faces: the
  // part's free direction lies elsewhere (a pen's cap held by its side pulls only sideways).
  const auto dead = [&](const GraspChoice& c) {
    return std::any_of(deadFaces_.begin(), deadFaces_.end(), [&](const auto& f) {
      return (c.point - f.first).norm() < kSameFace && c.normal.dot(f.second) > std::cos(M_PI / 9);
    });
  };
  if (grasp) std::stable_partition(candidates.begin(), candidates.end(), [&](const auto& c) { return !dead(c); });
  // A hand turned well away from how it last closed on a part (a dial turned twice, let go and
  // grasped again) first tries each face of a round part with its wrist brought back toward the
  // middle of its roll, which leaves it room to turn on; where that pre-grasp is not reached,
  // the face as the hand holds it now.
  // A bar whose face the arm cannot come at straight (a handle low on a door, where a level hand
  // folds the wrist onto its limits) is approached next tilted along its length, from above
  // first: the fingers still close across it.
  struct Attempt {
    GraspChoice grasp;
    std::size_t face;
    bool unwound = false;
    double tilt = 0;
  };
  const bool unwind = grasp && heldAt_ &&
                      Eigen::AngleAxisd(arm_.endEffector().orientation * heldAt_->orientation.conjugate()).angle() >
                          kUnwindTurn;
  std::vector<Attempt> attempts;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (unwind && candidates[c].symmetry == 0) {
      GraspChoice rolled = candidates[c];
      rolled.pose = arm_.roomiestRoll(rolled.pose, rolled.symmetry);
      if (Eigen::AngleAxisd(rolled.pose.orientation * candidates[c].pose.orientation.conjugate()).angle() >
          kUnwindTurn / 2)
        attempts.push_back({rolled, c, true});
    }
    attempts.push_back({candidates[c], c});
    if (grasp && candidates[c].symmetry > 0) {
      // About y the approach z turns toward x: the downward tilt turns it against x's height.
      const double down = candidates[c].pose.axis(0).z() > 0 ? -p_.barTilt : p_.barTilt;
      for (const double t : {down, -down}) attempts.push_back({tiltedAlongBar(candidates[c], t, p_), c, false, t});
    }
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
    // A touch meets the part with the closed fingers' ends, beyond the tool point, at the
    // outermost surface under them: the ends aim a grasp's depth past that surface, so a touch
    // that meets the part (a button standing a millimetre proud of a panel, a slider's face)
    // stops within reach of its target instead of short of a point inside the part's body.
    if (!grasp) g.pose.position = g.surface + (p_.graspDepth - arm_.fingertipReach()) * g.pose.axis(2);
    lastGrasp_ = g;
    chosen = g;
    pre = backedOff(g.pose, p_.approachDistance);
    if (!inWorkspace(pre.position) || !inWorkspace(g.pose.position)) {
      m.reached = false;
      m.note = "grasp pose outside the workspace";
    } else {
      arm_.setGripper(!grasp); // open to grasp, closed to touch
      m = arm_.moveFree(pre, p_.motionSeconds);
    }
    std::string how; // how this attempt differs from the face's plain approach
    if (attempts[a].unwound)
      how = "with the wrist unwound";
    else if (attempts[a].tilt != 0)
      how = "tilted " + deg(p_.barTilt) + (g.pose.axis(2).z() < candidates[c].pose.axis(2).z() ? " down" : " up") +
            " along the part";
    else if (a > 0 && attempts[a - 1].face == c)
      how = "as held";
    std::string label = c == 0 ? how : "normal " + std::to_string(c + 1) + (how.empty() ? "" : " " + how);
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
      misses += which + "stopped " + mm(gap) + " before the grasp" + (m.note.empty() ? "" : " (" + m.note + ")");
      continue;
    }
    approached = true;
    if (c > 0)
      face = " (approached along normal " + std::to_string(c + 1) + " of " + std::to_string(candidates.size()) +
             (how.empty() || how == "as held" ? "" : ", " + how) + " after: " + misses + ")";
    else if (attempts[a].unwound || attempts[a].tilt != 0)
      face = " (" + how + (misses.empty() ? "" : " after: " + misses) + ")";
    else if (a > 0)
      face = " (after: " + misses + ")";
    if (g.onMount) face += " (against the surface the part stands on)";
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
    if (gap >= kTouchRetry) {
      // Stopped short: the palm, four times as wide across the fingers as along them, may rest
      // on a neighbouring part (a door handle beside a button). Back off, turn the hand a
      // quarter turn about the approach axis and touch again, once.
      const double first = gap;
      Pose turnedPose = g.pose;
      turnedPose.orientation = g.pose.orientation * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
      const Pose turnedPre = backedOff(turnedPose, p_.approachDistance);
      arm_.moveTo(pre, p_.motionSeconds);
      if (arm_.moveFree(turnedPre, p_.motionSeconds).reached) {
        m = arm_.moveTo(turnedPose, p_.motionSeconds);
        gap = (arm_.endEffector().position - turnedPose.position).norm();
        arm_.holdHere();
        turned = " after the hand turned a quarter turn (" + mm(first) + " short before)";
        if (gap > first - kTouchCloser) {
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
    const bool touched = m.reached || gap < kTouchGap;
    // Remembered by its text (the description's for the episode's own part), which a look
    // again perceives afresh.
    if (touched) touched_ = Touched{part.empty() ? located.text : part, std::move(located.cloud), g};
    return touched;
  }
  arm_.setGripper(true);
  if (arm_.holding()) {
    heldAt_ = arm_.endEffector();
    closedOnNothing_.reset();
    note = "holding the part" + face + proud;
    return true;
  }
  note = "the fingers closed on nothing" + (m.reached ? std::string() : " (" + m.note + ")") + face;
  arm_.setGripper(false);
  arm_.moveTo(pre, p_.motionSeconds);
  const double width = widthBetweenFingers(located.cloud, g, kShapeRadius) + 2 * kShapeRoom;
  if (width < kHandOpening - 0.01) {
    arm_.openGripperTo(width);
    const MotionResult again = arm_.moveTo(g.pose, p_.motionSeconds);
    arm_.setGripper(true);
    if (arm_.holding()) {
      heldAt_ = arm_.endEffector();
      closedOnNothing_.reset();
      note = "holding the part, the fingers opened only " + mm(width) + " (before: " + note + ")" + proud;
      return true;
    }
    note += "; again with the fingers opened " + mm(width) + ": closed on nothing" +
            (again.reached ? std::string() : " (" + again.note + ")");
    arm_.setGripper(false);
    arm_.moveTo(pre, p_.motionSeconds);
  }
  deadFaces_.emplace_back(g.point, g.normal); // the next grasp tries another face first
  closedOnNothing_ = g.normal;
  note += proud;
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
  bool regripped = false;
  std::string regripNote;
  for (int k = 1; k <= n; ++k) {
    const Pose here = arm_.endEffector();
    const double along = (here.position - start.position).dot(dir);
    Pose target = here; // the orientation too follows the part (a door turns the hand it pulls)
    target.position += (k * p_.translationStep / n - along) * dir;
    if (!inWorkspace(target.position)) { // the hand may have drifted sideways since the start
      m.reached = false;
      m.note = "target outside the workspace";
      break;
    }
    m = arm_.moveTo(target, p_.motionSeconds / n);
    // Where the arm cannot follow a held part's turn any further (no IK solution: a door's arc
    // has carried the wrist to its limits), the hand grips the handle afresh, turned back about
    // it, and goes on from there, once per motion.
    const bool unplanned = !m.reached && !m.collided && m.seconds == 0;
    if (unplanned && !regripped && arm_.holding() && heldAt_) {
      regripped = true;
      if (regrip(regripNote)) {
        --k;
        continue;
      }
    }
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
  note = "moved " + mm(moved) + " of " + mm(p_.translationStep) + (m.reached ? "" : "; " + m.note) +
         (regripNote.empty() ? "" : "; " + regripNote);
  return moved >= p_.successFraction * p_.translationStep;
}

Pose PrimitiveSkills::unrolled(const Pose& here) const {
  const Eigen::Vector3d line = here.axis(0), z = here.axis(2);
  const Eigen::Vector3d was = heldAt_->axis(2) -
                              heldAt_->axis(2).dot(line) * line; // the grasp's approach, seen along the line
  Pose p = here;
  if (was.norm() < 1e-6) return p;
  p.orientation = Eigen::AngleAxisd(std::atan2(z.cross(was).dot(line), z.dot(was)), line) * here.orientation;
  p.orientation.normalize();
  return p;
}

// A person whose wrist runs out of turn while pulling a door's handle eases the grip, turns
// the hand back about the bar and closes it again. So does the hand: fingers opened a little
// wider than the handle, a turn about the pads' line through the tool point back to the
// approach it grasped with (unrolled()), fingers closed. The handle stays between the fingers
// throughout; false (and why) where nothing was to be turned back or the hand lost it.
bool PrimitiveSkills::regrip(std::string& why) {
  const Pose here = arm_.endEffector();
  const Pose turned = unrolled(here);
  const double angle = Eigen::AngleAxisd(turned.orientation * here.orientation.conjugate()).angle();
  if (angle < kMinRegrip) return false;
  const double width = arm_.jointState().gripperWidth;
  if (width < 0) return false; // a hand that cannot tell its opening does not ease its grip
  arm_.openGripperTo(width + kRegripEase);
  const MotionResult m = arm_.moveTo(turned, p_.motionSeconds);
  arm_.setGripper(true);
  why = "gripped the handle afresh, turned " + deg(angle) + " back about it" +
        (m.reached ? std::string() : " (" + m.note + ")");
  if (!arm_.holding()) {
    why += ", and lost it";
    return false;
  }
  return true;
}

// A rocker switch pressed on one half turns until the flat fingertips meet the other half and
// stops; one resting tilted, pressed near its pivot, meets its raised half and does not turn.
// Pressed once more where it gives (the raised end, else the end that sank) it turns on. A
// part that gave a millimetre before the press stopped is seen again with the hand backed off
// to the pre-grasp, and the touch, moved to where it gives, is approached and pressed; where
// nothing gives the hand goes back to where the press stopped.
bool PrimitiveSkills::pressRaisedEnd(double gave, std::string& note) {
  const Touched& t = *touched_;
  std::optional<GraspChoice> end = raisedEnd(t.cloud, t.touch);
  std::string where = "its raised end";
  // Only a part that gave a little before it stopped (kGaveWay) may have turned under the press;
  // one that did not move is left as the press left it.
  if (!end && gave < kGaveWay) return false;
  if (!end) {
    const Pose pressed = arm_.endEffector();
    arm_.moveTo(backedOff(pressed, p_.approachDistance), p_.motionSeconds);
    std::string seen;
    try {
      const LocatedPart now = locate_(t.part);
      if ((end = sunkenEnd(t.cloud, now.cloud, t.touch)))
        where = "the end that sank";
      else if (!(end = raisedEnd(now.cloud, t.touch)))
        seen = "seen again, no end of the part sank or stands raised to press once more";
    } catch (const Error& e) {
      seen = "not seen again to press once more: " + e.stage() + ": " + e.what();
    }
    if (!end) {
      // Back where the press stopped, as the skills after it expect the hand to be.
      arm_.moveTo(pressed, p_.motionSeconds);
      arm_.holdHere();
      note += "; " + seen;
      return false;
    }
  }
  where = " on " + where + ", " + mm((end->point - t.touch.point).norm()) + " from the first";
  Pose target = end->pose;
  target.position = end->surface + (p_.graspDepth - arm_.fingertipReach()) * target.axis(2);
  const Pose pre = backedOff(target, p_.approachDistance);
  if (!inWorkspace(pre.position) || !inWorkspace(target.position)) {
    note += "; pressing again" + where + ": outside the workspace";
    return false;
  }
  arm_.moveTo(backedOff(arm_.endEffector(), p_.approachDistance), p_.motionSeconds);
  if (!arm_.moveFree(pre, p_.motionSeconds).reached) {
    arm_.holdHere();
    note += "; pressing again" + where + ": its pre-grasp not reached";
    return false;
  }
  arm_.moveTo(target, p_.motionSeconds);
  arm_.holdHere();
  std::string again;
  const bool moved = translate(Eigen::Vector3d::UnitZ(), again);
  note += "; pressed again" + where + ": " + again;
  return moved;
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
    if (!inWorkspace(target.position)) { // an arc about a remote axis may leave the box
      m.reached = false;
      m.note = "target outside the workspace";
      break;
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
  line_ = call.line;
  SkillEvent ev;
  ev.call = call;
  std::string& note = ev.note;
  const SkillSpec* skill = findSkill(call.name);
  const bool needsHold = skill && skill->needsHeldPart;
  if (!skill) {
    note = "unknown skill '" + call.name + "'";
    ev.result = false;
  } else if (needsHold && !arm_.holding()) {
    note = "no part in the gripper";
    ev.result = false;
  } else {
    ev.result = execute(skill->id, call, note, ev.grasp);
  }
  // A touch is remembered for the skill right after it only (a push that presses on).
  if (!skill || skill->id != Skill::Touch) touched_.reset();
  if (needsHold && ev.result && !arm_.holding()) { // moving freely after the part slipped is no success
    ev.result = false;
    note += "; the part slipped out of the gripper";
  }
  ev.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  events_.push_back(ev);
  if (observer_) observer_(events_.back());
  return ev.result;
}

bool PrimitiveSkills::execute(Skill skill, const SkillCall& call, std::string& note,
                              std::optional<GraspChoice>& chosen) {
  switch (skill) {
  case Skill::Grasp: return approach(call.part, true, note, chosen);
  case Skill::Touch: return approach(call.part, false, note, chosen);
  case Skill::Release: {
    noteDeadFace();
    arm_.setGripper(false);
    const Pose back = backedOff(arm_.endEffector(), p_.approachDistance);
    if (!inWorkspace(back.position)) {
      note = "released; back-off target outside the workspace";
      return false;
    }
    const auto m = arm_.moveTo(back, p_.motionSeconds);
    note = m.reached ? "released and backed off" : "released; back-off blocked: " + m.note;
    return m.reached;
  }
  case Skill::Push:
  case Skill::Pull:
  case Skill::Move:
  case Skill::Rotate: {
    bool moved = false;
    if (skill == Skill::Push) {
      const Pose from = arm_.endEffector();
      moved = translate(Eigen::Vector3d::UnitZ(), note);
      const double gave = (arm_.endEffector().position - from.position).dot(from.axis(2));
      if (!moved && touched_ && !arm_.holding()) moved = pressRaisedEnd(gave, note);
    }
    if (skill == Skill::Pull) moved = translate(-Eigen::Vector3d::UnitZ(), note);
    if (skill == Skill::Move) moved = translate(Eigen::Vector3d(0, call.flag ? 1.0 : -1.0, 0), note);
    // Clockwise as seen looking along the approach axis (from the hand toward the part),
    // which is a positive turn about the gripper's z axis.
    if (skill == Skill::Rotate) moved = rotate(call.flag ? p_.rotationStep : -p_.rotationStep, note);
    if (moved) {
      movedWhileHeld_ = true;
      deadFaces_.clear();
    } else if (skill == Skill::Pull) {
      pulledInVain_ = true;
    }
    return moved;
  }
  }
  note = "unknown skill '" + call.name + "'";
  return false;
}

void PrimitiveSkills::log(const std::string& message, int line) {
  logLines_.push_back("line " + std::to_string(line) + ": " + message);
}

} // namespace adarpg
