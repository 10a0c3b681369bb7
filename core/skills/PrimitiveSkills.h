#pragma once
/// The primitive skills of the policy API, written against the Arm interface: grasp or touch
/// at the affordance-selected pose, release, and six atomic end-effector-frame actions, each
/// returning a success flag measured on the robot.
#include "affordance/AffordanceModel.h"
#include "geometry/PartCloud.h"
#include "policy/PolicyRunner.h"
#include "robot/Arm.h"

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace adarpg {

struct SkillParams {
  double translationStep = 0.03;     ///< m, push/pull/move
  double rotationStep = M_PI / 6;    ///< rad, rotate
  double successFraction = 0.5;      ///< of a step that must be achieved to report success
  double approachDistance = 0.10;    ///< m, pre-grasp stand-off along the normal
  double graspDepth = 0.005;         ///< m, fingertip centre beyond the grasp point
  double scoreThreshold = 0.5;       ///< affordance score for a point to count
  double motionSeconds = 6;          ///< time limit of one skill's motion
  double increment = 0.006;          ///< m, deviation-corrected sub-step of a translation
  double angleIncrement = M_PI / 36; ///< rad, deviation-corrected sub-step of a rotation
  /// Workspace box (world frame): no target outside it is ever commanded.
  Eigen::Vector3d workspaceMin{0.10, -0.6, 0.005}, workspaceMax{0.95, 0.6, 0.95};
};

/// A part located for grasping: its cloud, the affordance scores and the chosen pose.
struct LocatedPart {
  std::string text;
  PartCloud cloud;
  std::vector<float> scores;
};

/// The grasp pose the paper prescribes: the mean of the points scoring above the threshold,
/// approached against a dominant surface normal of the part (its faces, most supported first:
/// the scores place the hand, the part's faces turn it). The depth along the
/// approach is taken from the part's body under the selected region (the mean depth of every
/// point within the selected points' footprint), not from the scored surface alone, so the
/// fingers close around the part instead of skimming its face; with uniform scores the point
/// is the mean of the whole cloud.
struct GraspChoice {
  Pose pose;                   ///< fingertip-centre pose at the grasp
  Eigen::Vector3d point;       ///< mean of the selected points, moved in to the body's mean depth
  Eigen::Vector3d normal;      ///< outward surface normal the approach follows
  std::size_t selected = 0;    ///< points above the threshold
  double symmetry = 0;         ///< the turn about the approach that maps the grasp onto itself: pi across a bar, 0 (any) on a round part
};
/// Throws adarpg::Error("afford", ...) for an empty cloud or a score count that does not match.
/// The first of graspCandidates().
GraspChoice chooseGrasp(const PartCloud& cloud, const std::vector<float>& scores,
                        const SkillParams& params, const Pose& current);
/// The paper's grasp at the mean of the selected points, approached against each of up to
/// `maxCount` dominant normals of the part (faces more than 45 degrees apart, each held by at
/// least a tenth of its points), most supported first: a part seen from above shows its top face most, yet a
/// handle on a door may be reachable only from the front. Throws as chooseGrasp().
std::vector<GraspChoice> graspCandidates(const PartCloud& cloud, const std::vector<float>& scores,
                                         const SkillParams& params, const Pose& current, std::size_t maxCount = 3);

/// One executed skill, for the episode record.
struct SkillEvent {
  SkillCall call;
  bool result = false;
  std::string note;       ///< what was measured or why it failed
  double ms = 0;          ///< wall-clock time the skill took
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
  bool approach(const std::string& part, bool grasp, std::string& note, std::optional<GraspChoice>& chosen);
  bool translate(const Eigen::Vector3d& localDir, std::string& note);
  bool rotate(double angle, std::string& note);
  bool inWorkspace(const Eigen::Vector3d& p) const;

  Arm& arm_;
  Locator locate_;
  SkillParams p_;
  std::vector<SkillEvent> events_;
  std::vector<std::string> logLines_;
  std::optional<GraspChoice> lastGrasp_;
  std::optional<Pose> heldAt_; ///< the hand when it last closed on a part
  std::function<bool()> cancel_;
  std::function<void(const SkillEvent&)> observer_;
};

} // namespace adarpg
