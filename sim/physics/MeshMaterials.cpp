#include "sim/physics/MeshMaterials.h"
#include "core/common/Error.h"
#include "core/common/FileRead.h"
#include "core/common/PrintableText.h"
#include "sim/physics/MeshFile.h"
#include "sim/physics/MtlFile.h"
#include "sim/physics/TextureFile.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>

#include <QDir>
#include <QFileInfo>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace adarpg::sim {
namespace {

/// The cell data that carry each face's material index, and whether it is twinned, through
/// triangulation.
constexpr const char* kFaceMaterial = "FaceMaterial";
constexpr const char* kFaceTwinned = "FaceTwinned";

std::vector<std::string> stringsOf(vtkPolyData* poly, const char* name) {
  std::vector<std::string> out;
  if (auto* a = vtkStringArray::SafeDownCast(poly->GetFieldData()->GetAbstractArray(name)))
    for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i) out.push_back(a->GetValue(i));
  return out;
}

void warn(TriangleMesh& mesh, const std::string& text) {
  if (std::find(mesh.warnings.begin(), mesh.warnings.end(), text) == mesh.warnings.end()) mesh.warnings.push_back(text);
}

/// The file `name` (as a library or a texture names it, relative to `dir`) when it lies inside
/// `folder`; otherwise a warning naming `what` and the path, and nothing. The warning names no
/// more than the file, so the same problem in many meshes reads as one.
std::string fileInside(const std::string& name, const QString& dir, const std::string& folder, const std::string& what,
                       TriangleMesh& mesh, const std::string& consequence) {
  const QString given = QString::fromStdString(name);
  const std::string candidate = QDir::cleanPath(QFileInfo(given).isAbsolute() ? given : QDir(dir).filePath(given))
                                    .toStdString();
  if (!pathExists(candidate)) {
    warn(mesh, what + " " + printable(candidate) + " not found; " + consequence);
    return {};
  }
  try {
    return pathInsideFolder(candidate, folder, what);
  } catch (const Error& e) {
    warn(mesh, printable(e.what()) + "; " + consequence);
    return {};
  }
}

/// The materials of the libraries `libs` (named in the OBJ at `objPath`), by name.
/// `*allRead` is false when one of them could not be read.
std::map<std::string, MtlEntry> readLibraries(const std::vector<std::string>& libs, const std::string& objPath,
                                              const std::string& folder, TriangleMesh& mesh,
                                              std::map<std::string, std::string>& libraryOf, bool* allRead) {
  *allRead = true;
  std::map<std::string, MtlEntry> byName;
  const QString objDir = QFileInfo(QString::fromStdString(objPath)).absolutePath();
  for (const auto& lib : libs) {
    const std::string path = fileInside(lib, objDir, folder, objPath + ": material library", mesh,
                                        "its materials are drawn grey");
    *allRead = *allRead && !path.empty();
    if (path.empty()) continue;
    std::string text;
    try {
      text = readRegularFile(path, kMaxTextFileBytes, "a material library", "object");
    } catch (const Error& e) {
      warn(mesh, printable(e.what()) + "; its materials are drawn grey");
      *allRead = false;
      continue;
    }
    std::vector<std::string> problems;
    for (auto& entry : parseMtl(text, problems)) {
      libraryOf.emplace(entry.name, path);
      byName.emplace(entry.name, std::move(entry));
    }
    for (const auto& p : problems) warn(mesh, path + ": " + p + " (skipped)");
  }
  return byName;
}

/// Texture coordinates of the triangles of material `m` from the point array named after it
/// (vtkOBJReader keeps one per material), or the active one.
bool copyUv(vtkPolyData* poly, const std::string& name, std::int32_t m, TriangleMesh& mesh) {
  vtkDataArray* uv = poly->GetPointData()->GetArray(name.c_str());
  if (!uv || uv->GetNumberOfComponents() < 2) uv = poly->GetPointData()->GetTCoords();
  if (!uv || uv->GetNumberOfComponents() < 2 || uv->GetNumberOfTuples() != poly->GetNumberOfPoints()) return false;
  if (mesh.uv.empty()) mesh.uv.assign(mesh.vertices.size(), Eigen::Vector2f::Zero());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (mesh.triangleMaterials[t] != m) continue;
    for (std::uint32_t v : mesh.triangles[t]) {
      const double s = uv->GetComponent(vtkIdType(v), 0), r = uv->GetComponent(vtkIdType(v), 1);
      mesh.uv[v] = Eigen::Vector2f(std::isfinite(s) ? float(s) : 0.f, std::isfinite(r) ? float(r) : 0.f);
    }
  }
  return true;
}

/// Per polygon of `faces` (1 or 0, as cell data): whether `faces` also holds it reversed, corner for
/// corner (TriangleMesh::twinned). A polygon's key is its corners' coordinates from its smallest
/// corner on, so that a polygon and its rotations match; its twin's key is that of its reverse.
vtkSmartPointer<vtkUnsignedCharArray> twinsOf(vtkPolyData* faces) {
  using Key = std::vector<double>;
  auto keyOf = [&](const vtkIdType* ids, vtkIdType n, bool reversed) {
    std::vector<std::array<double, 3>> p(static_cast<std::size_t>(n));
    for (vtkIdType i = 0; i < n; ++i) faces->GetPoint(ids[reversed ? n - 1 - i : i], p[std::size_t(i)].data());
    const std::size_t first = std::size_t(std::min_element(p.begin(), p.end()) - p.begin());
    Key k;
    for (std::size_t i = 0; i < p.size(); ++i)
      k.insert(k.end(), p[(first + i) % p.size()].begin(), p[(first + i) % p.size()].end());
    return k;
  };
  vtkCellArray* polys = faces->GetPolys();
  std::set<Key> keys;
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);) keys.insert(keyOf(ids, n, false));
  auto twinned = vtkSmartPointer<vtkUnsignedCharArray>::New();
  twinned->SetName(kFaceTwinned);
  twinned->SetNumberOfTuples(faces->GetNumberOfCells());
  twinned->FillValue(0);
  vtkIdType cell = faces->GetNumberOfVerts() + faces->GetNumberOfLines(); // cells: verts, lines, polys
  for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++cell)
    twinned->SetValue(cell, keys.count(keyOf(ids, n, true)) ? 1 : 0);
  return twinned;
}

} // namespace

bool ObjFaceMaterials::read(const QByteArray& line) {
  auto command = [&](const char* word, int n) {
    return line.startsWith(word) && (line.size() == n || line[n] == ' ' || line[n] == '\t');
  };
  if (command("f", 1)) {
    ofFace.push_back(current);
    return true;
  }
  if (!command("usemtl", 6)) return false;
  const std::string name = line.mid(6).simplified().split(' ').front().toStdString(); // VTK takes one word
  const auto [it, added] = indexOf.emplace(name, std::int32_t(names.size()));
  if (added) names.push_back(name);
  current = it->second;
  return true;
}

vtkSmartPointer<vtkPolyData> withFaceMaterials(vtkPolyData* faces, const ObjFaceMaterials& materials) {
  if (materials.names.empty() || faces->GetNumberOfPolys() != vtkIdType(materials.ofFace.size())) return faces;
  auto tagged = vtkSmartPointer<vtkPolyData>::New();
  tagged->ShallowCopy(faces);
  vtkNew<vtkIntArray> ids;
  ids->SetName(kFaceMaterial);
  ids->SetNumberOfTuples(faces->GetNumberOfCells());
  ids->FillValue(-1);
  const vtkIdType first = faces->GetNumberOfVerts() + faces->GetNumberOfLines(); // cells: verts, lines, polys
  for (std::size_t k = 0; k < materials.ofFace.size(); ++k) ids->SetValue(first + vtkIdType(k), materials.ofFace[k]);
  tagged->GetCellData()->AddArray(ids);
  tagged->GetCellData()->AddArray(twinsOf(faces));
  return tagged;
}

void readObjMaterials(vtkPolyData* poly, const std::vector<vtkIdType>& cells, const ObjFaceMaterials& materials,
                      const std::string& objPath, const std::string& folder, TriangleMesh& mesh) {
  const std::vector<std::string>& names = materials.names;
  if (names.empty()) return; // no usemtl: one look for the whole mesh
  vtkDataArray* ids = poly->GetCellData()->GetArray(kFaceMaterial);
  if (!ids) {
    warn(mesh, objPath + ": its faces could not be matched with their materials (VTK read " +
                   std::to_string(poly->GetNumberOfCells()) + " polygons); drawn grey");
    return;
  }
  const std::vector<std::string> libs = stringsOf(poly, "MaterialLibraries");
  vtkDataArray* twins = poly->GetCellData()->GetArray(kFaceTwinned);
  mesh.triangleMaterials.assign(mesh.triangles.size(), -1);
  mesh.twinned.assign(mesh.triangles.size(), false);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double id = ids->GetComponent(cells[t], 0);
    if (id >= 0 && id < double(names.size())) mesh.triangleMaterials[t] = std::int32_t(id);
    mesh.twinned[t] = twins && twins->GetComponent(cells[t], 0) > 0;
  }
  if (libs.empty()) {
    warn(mesh, objPath + ": names materials (usemtl) but no library (mtllib); drawn grey");
    return;
  }
  std::map<std::string, std::string> libraryOf;
  bool librariesRead = true;
  const std::map<std::string, MtlEntry> entries = readLibraries(libs, objPath, folder, mesh, libraryOf, &librariesRead);

  mesh.materials.resize(names.size());
  for (std::size_t m = 0; m < names.size(); ++m) {
    MeshMaterial& mat = mesh.materials[m];
    mat.name = names[m];
    const auto it = entries.find(mat.name);
    if (it == entries.end()) {
      if (librariesRead)
        warn(mesh, objPath + ": material '" + printable(mat.name) + "' is in none of its libraries; drawn grey");
      continue;
    }
    const MtlEntry& e = it->second;
    mat.defined = true;
    if (e.kd) mat.rgb = *e.kd;
    if (e.mapKd.empty()) continue;
    const QString libDir = QFileInfo(QString::fromStdString(libraryOf[mat.name])).absolutePath();
    const std::string texturePath = fileInside(e.mapKd, libDir, folder, "texture", mesh,
                                               "the materials that use it are drawn grey");
    if (texturePath.empty()) {
      mat.defined = false;
      continue;
    }
    try {
      mat.texture = loadTexture(texturePath);
    } catch (const Error& err) {
      warn(mesh, printable(err.what()) + "; the materials that use it are drawn grey");
      mat.defined = false;
      continue;
    }
    if (!copyUv(poly, mat.name, std::int32_t(m), mesh)) {
      warn(mesh, objPath + ": material '" + printable(mat.name) +
                     "' has a texture but its faces have no texture coordinates; drawn in its Kd colour");
      mat.texture = nullptr;
    }
  }
}

} // namespace adarpg::sim
