#pragma once
/// How the console reads a model's links and samples one of them as a part cloud, for the
/// annotation workbench's link picker. The simulator library fills it in
/// (sim/objects/ModelLinks.h): the widgets do not link the simulator.
#include "core/geometry/PartCloud.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace adarpg {

/// One link of a model: its name, its parent's (empty for the root), its mesh visuals.
struct ModelLink {
  std::string name;
  std::string parent;
  int meshes = 0;
};

/// How a link's surface is sampled.
struct LinkSurfaceOptions {
  bool singleView = false;   ///< one depth-camera view; else the full surface
  std::uint64_t seed = 1;    ///< the samples, the view's camera and a declared object's parameters
  std::size_t points = 6000; ///< full surface: the samples
};

/// A sampled link: the cloud and the `source` a part set records for it.
struct SampledLink {
  PartCloud cloud;
  std::string source;
};

struct ModelLinkSource {
  /// The links of the model at `path` (root first); throws adarpg::Error naming the file.
  std::function<std::vector<ModelLink>(const std::string& path, std::uint64_t seed)> links;
  /// Samples `link` of the model at `path`; throws adarpg::Error naming the file and link (a
  /// link without a mesh, a mesh file that cannot be read).
  std::function<SampledLink(const std::string& path, const std::string& link, const LinkSurfaceOptions& options)> sample;
  explicit operator bool() const { return links && sample; }
};

} // namespace adarpg
