#pragma once
/// What the camera draws: links made of primitive shapes and meshes, posed by the simulator
/// at capture.
#include "core/geometry/TriangleMesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace adarpg::sim {

struct VisualShape {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  /// Box: full extents (x, y, z). Cylinder: (radius, length, unused), axis along local z
  /// (URDF convention). Sphere: (radius, unused, unused). Mesh: scale per axis.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::shared_ptr<const TriangleMesh> mesh;                 ///< Mesh only
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); ///< shape pose in the link frame
  Eigen::Vector3f rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f);  ///< 0..1
  /// Mesh only: draw the mesh file's own materials (TriangleMesh::materials), with `rgb` for
  /// triangles that have none; false draws `rgb` everywhere (the URDF gave the visual a colour).
  bool meshMaterials = true;
};

/// Bounding box of a shape in the frame of its link.
inline Eigen::AlignedBox3d boundsInLink(const VisualShape& s) {
  Eigen::AlignedBox3d box;
  if (s.kind == VisualShape::Kind::Mesh) {
    if (s.mesh)
      for (const auto& v : s.mesh->vertices) box.extend(s.origin * v.cast<double>().cwiseProduct(s.size));
    return box;
  }
  const Eigen::Vector3d half = s.kind == VisualShape::Kind::Box ? Eigen::Vector3d(s.size / 2)
                               : s.kind == VisualShape::Kind::Cylinder
                                   ? Eigen::Vector3d(s.size.x(), s.size.x(), s.size.y() / 2)
                                   : Eigen::Vector3d::Constant(s.size.x());
  const Eigen::Vector3d ext = s.origin.linear().cwiseAbs() * half;
  box.extend(Eigen::Vector3d(s.origin.translation() - ext));
  box.extend(Eigen::Vector3d(s.origin.translation() + ext));
  return box;
}

struct VisualLink {
  std::int32_t id = -1; ///< unique, >= 0; written into Frame::linkIds
  std::string name;     ///< "object/link", e.g. "bottle/cap", "arm/link3", "table/top"
  std::vector<VisualShape> shapes;
};

/// The warnings of the links' meshes (TriangleMesh::warnings), each once, in order.
inline std::vector<std::string> meshWarnings(const std::vector<VisualLink>& links) {
  std::vector<std::string> out;
  for (const auto& link : links)
    for (const auto& s : link.shapes)
      if (s.mesh)
        for (const auto& w : s.mesh->warnings)
          if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  return out;
}

} // namespace adarpg::sim
