#pragma once
/// The primitive skills of the policy API, written against the Arm interface: grasp or touch
/// at the affordance-selected pose, release, and six atomic end-effector-frame actions, each
/// returning a success flag measured on the robot.
#include "core/affordance/AffordanceModel.h"
#include "core/geometry/PartCloud.h"
#include "core/policy/PolicyRunner.h"
#include "core/robot/Arm.h"
#include "core/skills/GraspGeometry.h"
#include "core/skills/SkillApi.h"
#include "core/skills/SkillParams.h"
#include "core/common/Error.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace adarpg {

/// A part located for grasping: its cloud, the affordance scores and the chosen pose.
struct LocatedPart {
  std::string text;
  PartCloud cloud;
  std::vector<float> scores;
  std::optional<Eigen::Vector3d> mount; ///< normal of the surface the part stands on, where one is seen (mountNormal())
};

/// Thrown by a Locator that will not ground a part at all (a bound of the episode): the skill
/// answers False with this message, without looking again.
class PartRefused : public Error {
public:
  using Error::Error;
};

/// One executed skill, for the episode record.
struct SkillEvent {
  SkillCall call;
  bool result = false;
  std::string note;                 ///< what was measured or why it failed
  double ms = 0;                    ///< wall-clock time the skill took
  std::optional<GraspChoice> grasp; ///< the pose chosen by this grasp_part / touch_part call
};

class PrimitiveSkills : public SkillHandler {
public:
  /// `locate` grounds and scores a part from its text (empty text: the current description).
  using Locator = std::function<LocatedPart(const std::string& text)>;
  PrimitiveSkills(Arm& arm, Locator locate, SkillParams params = {});

  bool invoke(const SkillCall& call) override;
  void log(const std::string& message, int line) override;
  bool cancelled() const override { return cancel_ && cancel_(); }
  void setCancel(std::function<bool()> c) { cancel_ = std::move(c); }
  /// Called after every skill (the console uses it to show progress).
  void setObserver(std::function<void(const SkillEvent&)> o) { observer_ = std::move(o); }

  const std::vector<SkillEvent>& events() const { return events_; }
  const std::vector<std::string>& logLines() const { return logLines_; }
  const std::optional<GraspChoice>& lastGrasp() const { return lastGrasp_; }

private:
  /// Runs one skill of the table; `note` says what was measured.
  bool execute(Skill skill, const SkillCall& call, std::string& note, std::optional<GraspChoice>& chosen);
  bool approach(const std::string& part, bool grasp, std::string& note, std::optional<GraspChoice>& chosen);
  bool translate(const Eigen::Vector3d& localDir, std::string& note);
  bool rotate(double angle, std::string& note);
  /// After a push blocked right after a touch, which moved the hand `gave` metres: the same
  /// press once more where the part gives, on its raised end (raisedEnd()) or, where it gave a
  /// little, on the end that sank under the first press (sunkenEnd(), seen again); false where
  /// neither is found.
  bool pressRaisedEnd(double gave, std::string& note);
  bool inWorkspace(const Eigen::Vector3d& p) const;
  /// `here` turned about the pads' line (the hand's x, square to the fingers' closing and to
  /// the approach) back to the approach the hand had when it closed on the part: the one turn
  /// a held handle allows, rolling in the fingers.
  Pose unrolled(const Pose& here) const;
  /// Eases the grip on a held handle, turns the hand back about it (unrolled()), closes again.
  bool regrip(std::string& why);
  /// Before the gripper opens: remembers the face of a hold that moved nothing though pulled.
  void noteDeadFace();

  Arm& arm_;
  Locator locate_;
  SkillParams p_;
  std::vector<SkillEvent> events_;
  std::vector<std::string> logLines_;
  std::optional<GraspChoice> lastGrasp_;
  std::optional<Pose> heldAt_; ///< the hand when it last closed on a part
  /// The last touch_part, until the skill after it: the part's text, its cloud, the touch.
  struct Touched {
    std::string part;
    PartCloud cloud;
    GraspChoice touch;
  };
  std::optional<Touched> touched_;
  /// Faces a hold came from that moved nothing, though pulled (grasp point, outward normal):
  /// the next grasps near them try the part's other faces first. Forgotten once a motion moves
  /// or a touch presses something (a lock released).
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> deadFaces_;
  /// The outward normal of the face where the fingers last closed on nothing, until a grasp
  /// holds: the next grasp goes for what stands proud of the part along it (proudPoints()).
  std::optional<Eigen::Vector3d> closedOnNothing_;
  bool pulledInVain_ = false, movedWhileHeld_ = false; ///< during the present hold
  int line_ = 0;                                       ///< policy line of the call being executed
  std::function<bool()> cancel_;
  std::function<void(const SkillEvent&)> observer_;
};

} // namespace adarpg
