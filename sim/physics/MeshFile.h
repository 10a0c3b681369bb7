#pragma once
/// Mesh files named by URDF models: OBJ, STL and PLY read through VTK, triangulated, and
/// kept while the process runs (a benchmark builds the same object for every seed).
#include "core/geometry/TriangleMesh.h"

#include <memory>
#include <string>

namespace adarpg::sim {

/// Reads `path` (.obj, .stl or .ply). Throws adarpg::Error("object", ...) naming the file when
/// it is missing, of another kind, holds no triangles or has coordinates that are not finite.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path);

/// The file a URDF `<mesh filename>` means, relative to the folder of the URDF file:
/// "file://" and "package://<package>/" prefixes are dropped, and a package path is looked for
/// in that folder and up to three above it. Throws naming `field` when nothing is there.
std::string resolveMeshPath(const std::string& filename, const std::string& urdfDir, const std::string& field);

} // namespace adarpg::sim
