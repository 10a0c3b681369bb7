#pragma once
/// A declared object written out as a PartNet-Mobility-style folder, for use in other
/// simulators and as the reference input of the URDF loader:
///   mobility.urdf          links whose shapes are meshes, with their masses and joints
///   textured_objs/*.obj    one triangulated mesh per distinct shape
///   adarpg.json            the sidecar: parts, mechanism and success check of the object file
#include <cstdint>
#include <string>

namespace adarpg::sim {

class DeclaredObject;

/// Writes `object` (built from the object file `description`, read from `source`, for `seed`)
/// to the folder `dir`, atomically. An existing folder is replaced only if it holds an export.
/// Throws adarpg::Error("object", ...).
void exportObject(const DeclaredObject& object, const std::string& description, const std::string& source,
                  std::uint64_t seed, const std::string& dir);

} // namespace adarpg::sim
