#pragma once
/// The model whose links a person picks a part from, named as the console's link picker and
/// `adarpg affordance annotate --urdf` take it: a URDF file; a folder holding adarpg.json,
/// mobility.urdf or a single .urdf file; or an object file (docs/objects.md): a sidecar's URDF
/// with the sidecar's `scale`, or a declared object's primitive links exported as meshes for
/// the seed (sim/objects/ObjectExport.h).
#include "core/affordance/ModelLinkSource.h"
#include "sim/objects/LinkSurface.h"

#include <cstdint>
#include <string>
#include <vector>

namespace adarpg::sim {

/// The links of the model at `path`, root first. Throws adarpg::Error("object", ...) naming
/// the file (or the object file's field) when it cannot be read.
std::vector<UrdfLinkInfo> modelLinks(const std::string& path, std::uint64_t seed);

/// Samples `link` of the model at `path` (sampleUrdfLink, the seed also building a declared
/// object; a sidecar's scale applied). Throws as sampleUrdfLink does.
PartCloud sampleModelLink(const std::string& path, const std::string& link, const LinkSampling& sampling);

/// What a part set records as the sampled part's source:
/// "urdf:<path>:<link>:full|view:seed=<seed>".
std::string modelLinkSourceName(const std::string& path, const std::string& link, const LinkSampling& sampling);

/// modelLinks and sampleModelLink for the console.
ModelLinkSource modelLinkSource();

} // namespace adarpg::sim
