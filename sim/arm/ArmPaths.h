#pragma once
/// The arm's paths, planned with inverse kinematics over its chain: waypoints along a
/// straight Cartesian line, and the posture a joint-space motion should end in. Nothing here
/// touches the simulation; the controller (SimArm) tracks what it plans.
#include "sim/arm/KinematicChain.h"

#include <optional>
#include <string>
#include <vector>

namespace adarpg::sim {

/// Joint waypoints along the straight Cartesian line from the tool pose `start` to `goal`,
/// the first being `from`, IK seeded by the previous waypoint and pulled toward `posture`.
/// The exact solve may replace a stalled one where its joints jump by less than `maxJump`.
/// Empty (with `why` set) where IK cannot follow the line.
std::vector<Eigen::VectorXd> linePath(const KinematicChain& chain, const Eigen::Isometry3d& start,
                                      const Eigen::VectorXd& from, const Eigen::VectorXd& posture,
                                      const Eigen::Isometry3d& goal, double maxJump, std::string& why);

/// How poor a posture is to end a free motion in when the arm stands at `now`: the joint
/// distance, plus room to every end stop, and a folded wrist.
double postureCost(const KinematicChain& chain, const Eigen::VectorXd& now, const Eigen::VectorXd& qq);

/// The IK solution for `goal` a joint-space path should end in: solved from each of `seeds`
/// and from fixed pseudo-random seeds; of those that converge, the one of least postureCost
/// from `now`.
std::optional<Eigen::VectorXd> freeGoal(const KinematicChain& chain, const Eigen::Isometry3d& goal,
                                        std::vector<Eigen::VectorXd> seeds, const Eigen::VectorXd& now);

} // namespace adarpg::sim
