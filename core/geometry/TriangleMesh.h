#pragma once
/// A triangle mesh in its own frame (metres): what a URDF mesh file holds once read, shared
/// between the physics (convex hulls), the camera and the console's scene view.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

/// A texture image read for a mesh's material: RGB, 8 bits a channel, rows from the bottom
/// up (texture coordinate v = 0 is the first row), any alpha dropped.
struct MeshTexture {
  std::string source; ///< file it was read from
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb; ///< width * height * 3
};

/// How a group of a mesh's triangles looks, from the mesh file's material library (an OBJ's
/// `usemtl` names and its `.mtl` file).
struct MeshMaterial {
  std::string name;
  /// False when the library does not define it or one of its files could not be read: its
  /// triangles are drawn like a mesh without materials.
  bool defined = false;
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones(); ///< diffuse colour (`Kd`), 0..1
  std::shared_ptr<const MeshTexture> texture;    ///< its `map_Kd`, multiplied by rgb; may be null
};

struct TriangleMesh {
  std::string source; ///< file it was read from
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /// The file's materials; empty when it names none. triangleMaterials then is empty too;
  /// otherwise it holds an index into materials per triangle, or -1 for a triangle outside
  /// any material.
  std::vector<MeshMaterial> materials;
  std::vector<std::int32_t> triangleMaterials;
  /// Texture coordinates per vertex where a material has a texture; empty otherwise.
  std::vector<Eigen::Vector2f> uv;
  /// Per triangle where the mesh has materials: true when the mesh holds the same triangle
  /// reversed as well, its back face (models written double-sided, as PartNet-Mobility's are,
  /// often give a face and its back different materials). The camera draws such a triangle only
  /// from its front, so that the pair does not fight over the same pixels. Empty otherwise.
  std::vector<bool> twinned;
  /// What was wrong with the material files (each is drawn grey); the mesh itself is fine.
  std::vector<std::string> warnings;

  /// Bounding box of the vertices scaled per axis by `scale`.
  Eigen::AlignedBox3d bounds(const Eigen::Vector3d& scale = Eigen::Vector3d::Ones()) const {
    Eigen::AlignedBox3d b;
    for (const auto& v : vertices) b.extend(Eigen::Vector3d(v.cast<double>().cwiseProduct(scale)));
    return b;
  }
};

} // namespace adarpg
