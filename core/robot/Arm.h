#pragma once
/// The robot seen by the primitive skills: an end effector that moves compliantly to Cartesian
/// targets and a parallel gripper. Implemented by the simulated arm and by a real-arm client.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace adarpg {

/// End-effector pose in the world frame. The orientation's z axis is the gripper's approach
/// axis (pointing from the hand toward the fingertips); y is the finger opening direction.
struct Pose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d axis(int i) const { return orientation.toRotationMatrix().col(i); }
};

/// What a motion achieved, measured on the robot, not assumed from the command.
struct MotionResult {
  bool reached = false;  ///< within tolerance of the target at the end
  bool collided = false; ///< stopped early by an unexpected contact or force limit
  double seconds = 0;    ///< simulated (or real) time spent
  std::string note;      ///< why it stopped, when it did not reach
};

/// The arm's measured joints, for drawing its model (the camera's self-mask) and for joint checks.
struct JointState {
  std::vector<std::string> names; ///< the joints of the arm's model, in the order of `positions` (may be empty)
  std::vector<double> positions;  ///< radians (metres for a prismatic joint)
  double gripperWidth = -1;       ///< metres between the fingers; negative where unknown
  bool empty() const { return positions.empty(); }
};

class Arm {
public:
  virtual ~Arm() = default;
  virtual std::string name() const = 0;
  /// Measured end-effector (fingertip centre) pose.
  virtual Pose endEffector() const = 0;
  /// Straight-line Cartesian motion to `target` under the compliant controller, at most
  /// `maxSeconds` long. Returns what was achieved.
  virtual MotionResult moveTo(const Pose& target, double maxSeconds) = 0;
  /// Free-space motion to `target` (a pre-grasp): the straight line where it is feasible,
  /// otherwise any path the arm can take, such as a joint-space path that turns a hand
  /// pointing down into one facing a door. Arms without a planner move in a straight line.
  virtual MotionResult moveFree(const Pose& target, double maxSeconds) { return moveTo(target, maxSeconds); }
  /// Returns to the start posture by any path, which leaves the camera's view of the object
  /// clear (after a failed approach the arm may hide the part it is asked to find). Arms
  /// without a known clear posture stay where they are and say so.
  virtual MotionResult moveClear(double /*maxSeconds*/) {
    MotionResult r;
    r.note = "this arm has no clear posture";
    return r;
  }
  /// `target` turned about its approach axis by a multiple of `symmetry`, the turn that maps
  /// a grasp onto itself (pi for a parallel grasp across a bar; 0 for a round part, which any
  /// turn does), into the one whose posture leaves the wrist the most room to turn either way.
  /// Arms that do not know their joints return `target`.
  virtual Pose roomiestRoll(const Pose& target, double /*symmetry*/) const { return target; }
  /// Opens or closes the gripper; returns once the fingers have stopped.
  virtual void setGripper(bool closed) = 0;
  /// Opens the fingers to `width` metres between them (at most the hand's full opening): the
  /// fingers shaped to a part before an approach, so that they pass beside it where fully open
  /// ones would strike what stands around it, or a grip on a held part eased so that the part
  /// turns between them. Returns once they have stopped. An arm that cannot set its opening
  /// opens fully.
  virtual void openGripperTo(double width) {
    (void)width;
    setGripper(false);
  }
  /// How far (m) the closed fingers' ends reach beyond the tool point (the fingertip centre,
  /// endEffector()): what a touch meets a part with. 0 where the tool point is the fingers' ends
  /// or the arm does not say.
  virtual double fingertipReach() const { return 0; }
  /// True while the closed gripper holds something (both fingers in contact with it).
  virtual bool holding() const = 0;
  /// Lets the controller settle at the measured pose (after a blocked motion).
  virtual void holdHere() = 0;
  /// The measured joint angles; empty where the arm does not report them.
  virtual JointState jointState() const { return {}; }
  /// Ends the motion under way at the next control tick, with the note "stopped: <why>", and
  /// holds the arm where it is. Called from the thread that steps the arm (a step observer);
  /// arms that cannot be interrupted ignore it and their motion runs to its end.
  virtual void requestStop(const std::string& why) { (void)why; }
};

} // namespace adarpg
