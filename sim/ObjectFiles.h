#pragma once
/// Object files from outside the simulator's own code: checking one, and exporting a task's
/// object as a PartNet-Mobility-style folder (sim/objects/ObjectExport.h).
#include "sim/objects/JointSweep.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace adarpg::sim {

struct ObjectSummary {
  struct Part {
    std::string link, kind, surface;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< bounding box in the link frame, metres
    Eigen::Vector3d surfaceCentre = Eigen::Vector3d::Zero(); ///< its affordance surface's centre, world frame
    Eigen::Vector3d surfaceNormal = Eigen::Vector3d::Zero(); ///< that surface's outward normal, world frame
    int pixels = 0;                                          ///< how many of the scene camera's pixels show it
    /// The arm reaches that centre, approaching against the normal or, as a grasp tries next,
    /// tilted by the skills' bar tilt from it (reachedTilted).
    bool reachable = false;
    bool reachedTilted = false;
    /// Where not: the smallest move of the object (world frame, metres; along x and up, in
    /// 5 cm steps up to 15 cm and 20 cm) after which the arm would reach that centre straight, as far as
    /// its kinematics say (not what the moved object would be in the way of); none found: zero.
    Eigen::Vector3d reachableIfMoved = Eigen::Vector3d::Zero();
    /// How far the hand's body stays above the table with the tool at that centre, approaching
    /// straight against the normal, its fingers closing across the part where the part's box is
    /// twice as long as wide seen along the approach (as a grasp closes across a bar), else along
    /// whichever way keeps the hand highest; metres, negative where it would meet the table.
    double handClearance = 0;
    std::string joint; ///< the joint that moves it (sweepJoint()); empty where none does
    double lower = 0, upper = 0, start = 0;
    /// Where that joint's range runs into the table, each way that does.
    std::vector<SweepContact> sweep;
  };
  std::string task, instruction, mechanism;
  std::vector<Part> parts;
  Eigen::AlignedBox3d worldBounds; ///< the object's visual bounds as it stands
  double standsUp = 0;             ///< how far it stands off the table so that the links that move clear it
  std::vector<std::pair<std::string, double>> masses; ///< kg per link, base first
  bool successAtRest = false;                         ///< the success check already holds: a broken file
  /// What the camera cannot draw as the files say (a missing material library or texture,
  /// one outside the object's folder, an unreadable image), once each; drawn grey instead.
  std::vector<std::string> warnings;
};

/// Builds the object file at `path` for `seed` in the scene it runs in (arm, table, camera)
/// and describes it: its parts, where they stand, whether the camera sees them and the arm
/// reaches them, its masses. Throws adarpg::Error("object", "<file>: <field>: <problem>") when
/// the file is refused.
ObjectSummary inspectObjectFile(const std::string& path, std::uint64_t seed);

/// Writes `task`'s embedded object for `seed` to the folder `dir` (mobility.urdf,
/// textured_objs/*.obj, adarpg.json). Returns the sidecar's path.
std::string exportTaskObject(const std::string& task, std::uint64_t seed, const std::string& dir);

} // namespace adarpg::sim
