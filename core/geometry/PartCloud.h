#pragma once
/// The part point cloud: a mask back-projected through depth into the world frame.
#include "geometry/Camera.h"
#include "perception/Grounding.h"
#include <Eigen/Core>
#include <vector>

namespace adarpg {

struct PartCloud {
  std::vector<Eigen::Vector3f> points;  ///< world frame, metres
  std::vector<Eigen::Vector3f> normals; ///< unit, oriented toward the camera
  std::size_t size() const { return points.size(); }
};

/// World point of pixel (u, v) at the given depth.
Eigen::Vector3d backProjectPixel(const Frame& frame, double u, double v, double depth);

/// Back-projects every masked pixel with finite depth and estimates normals (PCL, k nearest
/// neighbours) oriented toward the camera. Throws adarpg::Error("lift", ...) when the mask is
/// empty, the wrong size, or lies only on missing depth.
PartCloud backProject(const Frame& frame, const Mask& mask);

} // namespace adarpg
