#pragma once
/// What the camera draws: links made of primitive shapes, posed by the simulator at capture.
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace adarpg::sim {

struct VisualShape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  /// Box: full extents (x, y, z). Cylinder: (radius, length, unused), axis along local z
  /// (URDF convention). Sphere: (radius, unused, unused).
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); ///< shape pose in the link frame
  Eigen::Vector3f rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f);   ///< 0..1
};

struct VisualLink {
  std::int32_t id = -1;  ///< unique, >= 0; written into Frame::linkIds
  std::string name;      ///< "object/link", e.g. "bottle/cap", "arm/link3", "table/top"
  std::vector<VisualShape> shapes;
};

} // namespace adarpg::sim
