#pragma once
/// A triangle mesh in its own frame (metres): what a URDF mesh file holds once read, shared
/// between the physics (convex hulls), the camera and the console's scene view.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace adarpg {

struct TriangleMesh {
  std::string source; ///< file it was read from
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;

  /// Bounding box of the vertices scaled per axis by `scale`.
  Eigen::AlignedBox3d bounds(const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) const {
    Eigen::AlignedBox3d b;
    for (const auto& v : vertices) b.extend(Eigen::Vector3d(v.cast<double>().cwiseProduct(scale)));
    return b;
  }
};

} // namespace adarpg
