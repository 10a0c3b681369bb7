#pragma once
/// Where a URDF model stands: its orientation from the sidecar's `pose` (`up`, `rpy`, `yaw`),
/// its links' poses at their start positions, its bounds, and the weight each joint carries.
/// Internal to sim/objects.
#include "sim/objects/ObjectDescription.h"

#include <Eigen/Geometry>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace adarpg::sim {

/// The rotation `pose` asks for: Rz(yaw) * R(rpy) * R(up), where `up` ("+x", "-y", ...) names
/// the model axis that becomes world +z (default "+z"). Fails through `rd` naming the field.
Eigen::Matrix3d readOrientation(const ObjectReader& rd, const Json& pose);

/// Poses of the model's links in its root frame with every joint at `links`' start position.
std::map<std::string, Eigen::Isometry3d> linkPosesAtStart(const urdf::ModelInterface& model,
                                                          const std::vector<LinkSpec>& links);

/// Bounds of the model's visual geometry (collision where a link has no visual) in the frame
/// `frame` * root, with links at `poses`; of the links named in `only` alone when it is given.
Eigen::AlignedBox3d modelBounds(const urdf::ModelInterface& model, const std::string& meshDir,
                                const std::map<std::string, Eigen::Isometry3d>& poses, const Eigen::Isometry3d& frame,
                                const std::set<std::string>* only = nullptr);

/// How far above the table a model placed on it stands its lowest point: a link that moves (a
/// movable joint at or above it) clears the table by kPartClearance, as an appliance's feet or a
/// cabinet's plinth keep its door off the floor, so `movingLow` (its lowest point) may lift the
/// model off `low` (the lowest of all). A door resting on the table dragged on it and did not open.
constexpr double kPartClearance = 0.005;
double standingHeight(double low, double movingLow);

/// The links of `links` that move: a movable joint at or above them.
std::set<std::string> movingLinks(const std::vector<LinkSpec>& links);

/// The torque (revolute) or force (prismatic) that gravity puts on `joint` through the links
/// below it, with the model standing at `frame` and its links at `poses`.
double gravityLoad(const urdf::ModelInterface& model, const std::string& joint,
                   const std::map<std::string, Eigen::Isometry3d>& poses, const Eigen::Isometry3d& frame);

} // namespace adarpg::sim
