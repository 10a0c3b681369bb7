#pragma once
/// The part point cloud: a mask back-projected through depth into the world frame.
#include "core/geometry/Camera.h"
#include "core/geometry/Mask.h"
#include <Eigen/Core>
#include <optional>
#include <vector>

namespace adarpg {

struct PartCloud {
  std::vector<Eigen::Vector3f> points;  ///< world frame, metres
  std::vector<Eigen::Vector3f> normals; ///< unit, oriented toward the camera
  /// World position of the camera that saw the points, when known: the affordance model
  /// turns the cloud about the vertical so that this camera lies in one direction.
  std::optional<Eigen::Vector3f> viewpoint;
  std::size_t size() const { return points.size(); }
};

/// World point of pixel (u, v) at the given depth.
Eigen::Vector3d backProjectPixel(const Frame& frame, double u, double v, double depth);

/// How the back-projected points are cleaned before normals are estimated.
struct PartCloudParams {
  int outlierNeighbours = 16; ///< statistical outlier removal: k nearest neighbours...
  double outlierStddev = 2.0; ///< ...and the mean-distance threshold in standard deviations
  /// Voxel-grid down-sampling, metres; 0 keeps every point. Off by default: the grasp's
  /// dominant normal weighs points by pixel density, and 2 mm voxels tilted it sideways on
  /// pen and bottle caps (pen oracle 0.95 -> 0.20 over 20 seeds).
  double voxelSize = 0;
  int normalNeighbours = 16; ///< k nearest neighbours for the normal of each point
};

/// Back-projects every masked pixel with finite depth that is not the robot's own (the frame's
/// selfMask counts as no depth), removes statistical outliers (points
/// that bled across a depth edge), down-samples on a voxel grid and estimates normals (PCL,
/// k nearest neighbours) oriented toward the camera. Throws adarpg::Error("lift", ...) when
/// the mask is empty, the wrong size, or lies only on missing depth or the robot.
PartCloud backProject(const Frame& frame, const Mask& mask, const PartCloudParams& params = {});

} // namespace adarpg
