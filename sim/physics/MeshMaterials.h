#pragma once
/// An OBJ file's materials: which faces use which, and what each looks like (its `.mtl`
/// library's `Kd` and `map_Kd`). vtkOBJReader gives the libraries (field data
/// "MaterialLibraries") and texture coordinates per material name; its per-face "MaterialIds"
/// are not used: VTK 9.1 gives the faces before the first `usemtl` the first material's id, and
/// the first run of faces written without texture coordinates (`f 1 2 3`) a "NO_MATERIAL" id.
/// The `usemtl` in force at each face is read from the file's own lines instead, in the pass
/// that checks its vertices. Internal to sim/physics.
#include "core/geometry/TriangleMesh.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <QByteArray>

#include <map>
#include <string>
#include <vector>

class vtkPolyData;

namespace adarpg::sim {

/// The `usemtl` in force at each face (`f` line) of an OBJ file, as an index into `names`
/// (the names in the order they first appear), -1 before any.
struct ObjFaceMaterials {
  std::vector<std::string> names;
  std::vector<std::int32_t> ofFace;
  std::int32_t current = -1;                   ///< the one in force at the line read last
  std::map<std::string, std::int32_t> indexOf; ///< name -> index into names
  /// Reads one line of the file (trimmed); false when it is neither a `usemtl` nor a face.
  bool read(const QByteArray& line);
};

/// `faces` (vtkOBJReader's output for the file) with each polygon's material index as cell data,
/// so that it follows the polygons through triangulation; `faces` itself when the file names no
/// materials, or when VTK's polygons are not the file's faces one for one (none is tagged then).
vtkSmartPointer<vtkPolyData> withFaceMaterials(vtkPolyData* faces, const ObjFaceMaterials& materials);

/// Fills mesh.materials, mesh.triangleMaterials and mesh.uv from `poly`, the triangulated
/// withFaceMaterials() for `objPath`, where mesh.triangles[i] is poly's cell cells[i].
/// Libraries are found beside the OBJ file, textures beside their library; both must lie
/// inside `folder` (the object's folder). Nothing here throws for a bad material file: what is
/// missing, outside the folder, oversized or unreadable goes to mesh.warnings, and the
/// materials it concerns stay undefined (drawn grey).
void readObjMaterials(vtkPolyData* poly, const std::vector<vtkIdType>& cells, const ObjFaceMaterials& materials,
                      const std::string& objPath, const std::string& folder, TriangleMesh& mesh);

} // namespace adarpg::sim
