#pragma once
/// What a scene looks like at one instant, as primitive shapes with their world poses: enough
/// for a viewer to draw the robot and the object live without knowing the simulator.
#include "core/geometry/TriangleMesh.h"

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

struct ScenePrimitive {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  /// Box: full extents (x, y, z). Cylinder: (radius, length, unused), axis along local z.
  /// Sphere: (radius, unused, unused). Metres. Mesh: scale per axis.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;                ///< Mesh only, shared, never changed
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape pose in the world frame
  Eigen::Vector3f rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f); ///< 0..1
  std::string name;                                        ///< owning link, "object/link"
};

struct SceneSnapshot {
  double time = 0; ///< simulated seconds since the scene was built
  std::vector<ScenePrimitive> shapes;
  bool empty() const { return shapes.empty(); }
};

} // namespace adarpg
