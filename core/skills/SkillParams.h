#pragma once
/// The tunable constants of the primitive skills: step sizes, the grasp's stand-off and
/// depth, the affordance threshold, motion time limits and the workspace.
#include <Eigen/Core>

#include <cmath>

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
  double barTilt = 20 * M_PI / 180;  ///< rad, a bar's face not reached straight is approached tilted this far along it
  /// Workspace box (world frame): no target outside it is ever commanded.
  Eigen::Vector3d workspaceMin{0.10, -0.6, 0.005}, workspaceMax{0.95, 0.6, 0.95};
};

} // namespace adarpg
