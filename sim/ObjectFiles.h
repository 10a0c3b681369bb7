#pragma once
/// Object files from outside the simulator's own code: checking one, and exporting a task's
/// object as a PartNet-Mobility-style folder (sim/objects/ObjectExport.h).
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace adarpg::sim {

struct ObjectSummary {
  struct Part {
    std::string link, kind, surface;
    Eigen::Vector3d size = Eigen::Vector3d::Zero(); ///< bounding box in the link frame, metres
  };
  std::string task, instruction, mechanism;
  std::vector<Part> parts;
  bool successAtRest = false; ///< the success check already holds: a broken file
};

/// Builds the object file at `path` for `seed` in a world of its own and describes it. Throws
/// adarpg::Error("object", "<file>: <field>: <problem>") when the file is refused.
ObjectSummary inspectObjectFile(const std::string& path, std::uint64_t seed);

/// Writes `task`'s embedded object for `seed` to the folder `dir` (mobility.urdf,
/// textured_objs/*.obj, adarpg.json). Returns the sidecar's path.
std::string exportTaskObject(const std::string& task, std::uint64_t seed, const std::string& dir);

} // namespace adarpg::sim
