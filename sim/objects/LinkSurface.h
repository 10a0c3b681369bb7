#pragma once
/// A part taken out of a URDF model (a PartNet-Mobility mobility.urdf with its meshes): the
/// visual meshes of one link, in the model's rest pose, sampled as a point cloud with normals,
/// either as a full surface (exact normals) or as one depth-camera view (the visible side,
/// normals estimated as the lift stage does), as the part library samples its parts.
#include "core/geometry/PartCloud.h"

#include <cstdint>
#include <string>
#include <vector>

namespace adarpg::sim {

/// One link of a model as a person picks it: its name, its parent's, and how many mesh
/// visuals it has.
struct UrdfLinkInfo {
  std::string name;
  std::string parent; ///< empty for the root
  int meshes = 0;
};

/// The links of the URDF file `path`, root first, children after their parent. Throws
/// adarpg::Error("object", ...) naming the file when it does not parse.
std::vector<UrdfLinkInfo> urdfLinks(const std::string& path);

struct LinkSampling {
  bool singleView = false;    ///< the visible side from one camera; else the full surface
  std::uint64_t seed = 1;     ///< the camera's direction and the samples
  std::size_t points = 6000;  ///< full surface: samples; a view draws more and keeps the visible ones
  float focalPixels = 579.4f; ///< the simulator camera's, as the part library's views
  float scale = 1.0f;         ///< of every length of the model (an object file's `scale`)
};

/// Samples the meshes of `link` (the model's rest pose: every joint at 0; frame of the root
/// link; mesh scales and `sampling.scale` applied). Throws adarpg::Error("object", ...) naming the file and link
/// when the link does not exist, has no mesh visual, or a mesh file is missing or unreadable.
PartCloud sampleUrdfLink(const std::string& path, const std::string& link, const LinkSampling& sampling = {});

} // namespace adarpg::sim
