#pragma once
/// Mesh files named by URDF models: OBJ, STL and PLY read through VTK, triangulated, and
/// kept while the process runs (a benchmark builds the same object for every seed).
#include "core/geometry/TriangleMesh.h"

#include <memory>
#include <string>

namespace adarpg::sim {

/// Reads `path` (.obj, .stl or .ply). Throws adarpg::Error("object", ...) naming the file when
/// it is missing, not a regular file, over kMaxMeshFileBytes, of another kind, has a header
/// that its size cannot hold, holds no triangles or has coordinates that are not finite.
/// An OBJ's materials (`usemtl`, its `.mtl` libraries and their `map_Kd` textures, which must
/// lie inside `materialFolder`: the object's folder, or the mesh's own when empty) come with
/// it; a material file that cannot be used leaves a warning in the mesh, never an error.
std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const std::string& materialFolder = {});

/// The file a URDF `<mesh filename>` means, relative to the folder of the URDF file: "file://"
/// and "package://<package>/" prefixes are dropped (a package path is looked for in that folder
/// only). Throws naming `field` when nothing is there, or when the file lies outside that folder
/// once `..` and symbolic links are resolved: an object's files are its own folder's.
std::string resolveMeshPath(const std::string& filename, const std::string& urdfDir, const std::string& field);

/// The canonical form of the existing `path` when it lies inside `folder` (both resolved:
/// `..`, symbolic links). Throws adarpg::Error("object", ...) naming `what` and the path otherwise.
std::string pathInsideFolder(const std::string& path, const std::string& folder, const std::string& what);

} // namespace adarpg::sim
