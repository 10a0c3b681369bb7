#pragma once
/// The geometry of a grasp, apart from moving the arm: which points of a part the affordance
/// scores select, the faces (dominant normals) it may be approached against, how deep the
/// fingers reach and how the hand is turned, and the stand-off poses in front of it.
#include "core/geometry/PartCloud.h"
#include "core/robot/Arm.h"
#include "core/skills/SkillParams.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace adarpg {

/// The grasp pose the paper prescribes: the mean of the points scoring above the threshold,
/// approached against a dominant surface normal of the part (its faces, most supported first:
/// the scores place the hand, the part's faces turn it). The depth along the
/// approach is taken from the part's body under the selected region (the mean depth of every
/// point within the selected points' footprint), not from the scored surface alone, so the
/// fingers close around the part instead of skimming its face; with uniform scores the point
/// is the mean of the whole cloud.
struct GraspChoice {
  Pose pose;              ///< fingertip-centre pose at the grasp
  Eigen::Vector3d point;  ///< mean of the selected points, moved in to the body's mean depth
  Eigen::Vector3d normal; ///< outward surface normal the approach follows
  /// Where closed fingertips coming along the approach first meet the part: `point` moved out
  /// along `normal` to the outermost of the part's points under a fingertip pad (a touch aims
  /// here, not at the body's depth a grasp closes around).
  Eigen::Vector3d surface = Eigen::Vector3d::Zero();
  std::size_t selected = 0; ///< points above the threshold
  double symmetry = 0; ///< the turn about the approach that maps the grasp onto itself: pi across a bar, 0 (any) on a round part
  bool onMount = false; ///< approached against the surface the part stands on (graspCandidates())
};
/// Throws adarpg::Error("afford", ...) for an empty cloud or a score count that does not match.
/// The first of graspCandidates().
GraspChoice chooseGrasp(const PartCloud& cloud, const std::vector<float>& scores, const SkillParams& params,
                        const Pose& current);
/// The paper's grasp at the mean of the selected points, approached against each of up to
/// `maxCount` dominant normals of the part (faces more than 45 degrees apart, each held by at
/// least a tenth of its points), most supported first: a part seen from above shows its top face most, yet a
/// handle on a door may be reachable only from the front. `mount`, the normal of the surface the
/// part stands on (mountNormal()), comes before the first face where it lies within 45 degrees
/// of it: a rounded bar shows the camera the side that faces it, and its first face leans that
/// way; where no face lies within 45 degrees of it (a small handle seen side-on), it comes after
/// the faces. Throws as chooseGrasp().
std::vector<GraspChoice> graspCandidates(const PartCloud& cloud, const std::vector<float>& scores,
                                         const SkillParams& params, const Pose& current, std::size_t maxCount = 3,
                                         const std::optional<Eigen::Vector3d>& mount = std::nullopt);

/// The way a parallel gripper closes across a part approached along `z`: the narrow direction,
/// seen along `z`, of the part's scatter matrix `spread` where it is twice as long as wide (a
/// bar: across its width), turned toward `y` (a unit vector across `z`); nullopt for a round one,
/// which the fingers may close on any way.
std::optional<Eigen::Vector3d> narrowSide(const Eigen::Matrix3d& spread, const Eigen::Vector3d& z,
                                          const Eigen::Vector3d& y);

/// `grasp` approached tilted by `angle` (rad) about its closing axis (the pose's y): across a bar
/// the fingers still close on its width, the hand comes at it along its length.
GraspChoice tiltedAlongBar(const GraspChoice& grasp, double angle, const SkillParams& params);

/// How wide the part is between the fingers of `grasp`: the spread along its closing axis (the
/// pose's y) of the part's points that lie within `radius` of the grasp point across the
/// approach; 0 when none does.
double widthBetweenFingers(const PartCloud& cloud, const GraspChoice& grasp, double radius);

/// Scores that select what stands proud of a part along `normal` (its outward face): the points
/// above half the height of its proudest one over the part's median height, the rest zero. A
/// door's bar handle, a drawer's knob: where fingers that closed on nothing at a broad flat
/// face find something to close on. Nullopt where nothing stands kProudGrasp (1 cm) proud.
std::optional<std::vector<float>> proudPoints(const PartCloud& cloud, const Eigen::Vector3d& normal);

/// Where a press goes again on a part whose top is not level when pressing at `touch` was
/// blocked (a rocker switch pressed near its pivot meets both halves at once; a lever's end):
/// `touch` moved across its approach to the middle of the part's points that stand above half
/// the height of its proudest one over the part's median height along the approach, and out to
/// the surface there. Nullopt on a part that stands level within kRaisedHeight (3 mm), or whose
/// raised points lie under the fingertip pad's middle already.
std::optional<GraspChoice> raisedEnd(const PartCloud& cloud, const GraspChoice& touch);
/// Where a press goes again on a part that turned under a press blocked at `touch` (a rocker
/// switch pressed on one half, until the fingertips met the other): `touch` moved to the middle
/// of the points seen `after` that sank by more than half the most any did since `before`,
/// along the approach. Nullopt where nothing sank by kRaisedHeight, or it sank under the pad's
/// middle (a button pressed home).
std::optional<GraspChoice> sunkenEnd(const PartCloud& before, const PartCloud& after, const GraspChoice& touch);

/// The pose `distance` back from `pose` along its approach axis (its z axis): the pre-grasp
/// in front of a grasp, the hand backed off after a release.
Pose backedOff(const Pose& pose, double distance);

} // namespace adarpg
