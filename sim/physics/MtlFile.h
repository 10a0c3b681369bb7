#pragma once
/// An OBJ material library (`.mtl`): the parts of it the camera draws. VTK 9.1's own parser
/// (vtkOBJPolyDataProcessor::ParseOBJandMTL) crashes on a `map_Kd` line before any `newmtl`,
/// so files from outside are read here, within the bounds of the file's size.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace adarpg::sim {

struct MtlEntry {
  std::string name;
  std::optional<Eigen::Vector3f> kd; ///< `Kd r g b` (or `Kd r`: grey), each clamped to 0..1
  std::string mapKd;                 ///< the `map_Kd` file as written, options dropped
};

/// The materials of .mtl `text`, in order; a name defined twice keeps its first definition.
/// Statements other than `newmtl`, `Kd` and `map_Kd` are ignored. A statement that cannot be
/// used (`Kd` or `map_Kd` before any `newmtl`, a `Kd` that is not one or three finite numbers,
/// `newmtl` or `map_Kd` without a name) is skipped and described in `problems`
/// ("line 4: ..."), at most kMaxMtlProblems of them.
std::vector<MtlEntry> parseMtl(const std::string& text, std::vector<std::string>& problems);

constexpr std::size_t kMaxMtlProblems = 3;

} // namespace adarpg::sim
