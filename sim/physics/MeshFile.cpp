#include "sim/physics/MeshFile.h"
#include "core/common/Error.h"
#include "core/common/FileRead.h"
#include "sim/physics/FileCache.h"
#include "sim/physics/MeshHeader.h"
#include "sim/physics/MeshMaterials.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataAlgorithm.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cmath>

namespace adarpg::sim {
namespace {

/// A quote from a file for an error message: a binary file's bytes would garble the terminal.
std::string printable(std::string text, std::size_t most = 60) {
  if (text.size() > most) text = text.substr(0, most) + "...";
  for (char& c : text)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e) c = '?';
  return text;
}

/// vtkOBJReader reads a coordinate it cannot parse ("nan", "1.2.3") as 0 and says nothing, so
/// the vertex lines are checked first: three finite numbers each. The same pass notes the
/// material of each face (sim/physics/MeshMaterials.h says why VTK's is not used).
ObjFaceMaterials scanObj(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw Error("object", path + ": cannot read: " + f.errorString().toStdString());
  ObjFaceMaterials materials;
  int lineNo = 0;
  while (!f.atEnd()) {
    const QByteArray line = f.readLine().trimmed();
    ++lineNo;
    if (materials.read(line) || (!line.startsWith("v ") && !line.startsWith("v\t"))) continue;
    const QList<QByteArray> fields = line.simplified().split(' ');
    bool ok = fields.size() >= 4;
    for (int k = 1; ok && k < 4; ++k) {
      const double x = fields[k].toDouble(&ok);
      ok = ok && std::isfinite(x);
    }
    if (!ok)
      throw Error("object", path + ": line " + std::to_string(lineNo) + ": a vertex needs three finite coordinates ('" +
                                printable(line.toStdString()) + "')");
  }
  return materials;
}

template <class Reader>
vtkSmartPointer<vtkPolyDataAlgorithm> readerOf(const std::string& path) {
  auto r = vtkSmartPointer<Reader>::New();
  r->SetFileName(path.c_str());
  return r;
}

std::shared_ptr<const TriangleMesh> read(const QFileInfo& info, const std::string& materialFolder) {
  const std::string path = info.absoluteFilePath().toStdString();
  const QString ext = info.suffix().toLower();
  // Only a regular file of bounded size whose header its size can hold reaches VTK.
  std::uint64_t size = 0;
  const std::string head = readRegularFileStart(path, kMaxMeshFileBytes, kMeshHeadBytes, "a mesh file", "object", &size);
  checkMeshHeader(path, ext.toStdString(), head, size);
  vtkSmartPointer<vtkPolyDataAlgorithm> reader;
  ObjFaceMaterials faceMaterials;
  if (ext == "obj") {
    faceMaterials = scanObj(path);
    reader = readerOf<vtkOBJReader>(path);
  } else if (ext == "stl") {
    reader = readerOf<vtkSTLReader>(path);
  } else if (ext == "ply") {
    reader = readerOf<vtkPLYReader>(path);
  } else {
    throw Error("object", path + ": mesh files are read as .obj, .stl or .ply, not '." + ext.toStdString() + "'");
  }
  // A reader's complaints (a malformed line, a face naming a vertex that is not there) arrive as
  // error events; any of them refuses the file.
  std::string complaint;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&complaint);
  onError->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    auto& text = *static_cast<std::string*>(clientData);
    if (text.empty() && callData) text = static_cast<const char*>(callData);
  });
  reader->AddObserver(vtkCommand::ErrorEvent, onError);
  vtkNew<vtkTriangleFilter> triangles; // quads and polygons become triangles; lines and points go
  try {                                // an allocation the reader cannot make, or a library's own exception
    reader->Update();
  } catch (const std::exception& e) {
    throw Error("object", path + ": not a readable mesh (" + printable(e.what(), 80) + ")");
  }
  if (!complaint.empty()) {
    while (!complaint.empty() && (complaint.back() == '\n' || complaint.back() == ' ')) complaint.pop_back();
    const auto cut = complaint.rfind(": ");
    throw Error("object", path + ": not a readable mesh (" +
                              printable(cut == std::string::npos ? complaint : complaint.substr(cut + 2), 80) + ")");
  }

  if (ext == "obj")
    triangles->SetInputData(withFaceMaterials(reader->GetOutput(), faceMaterials));
  else
    triangles->SetInputConnection(reader->GetOutputPort());
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  try {
    triangles->Update();
  } catch (const std::exception& e) {
    throw Error("object", path + ": not a readable mesh (" + printable(e.what(), 80) + ")");
  }
  vtkPolyData* poly = triangles->GetOutput();

  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = path;
  const vtkIdType n = poly->GetNumberOfPoints();
  mesh->vertices.reserve(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i) {
    double p[3];
    poly->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw Error("object", path + ": vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
    mesh->vertices.emplace_back(float(p[0]), float(p[1]), float(p[2]));
  }
  vtkCellArray* polys = poly->GetPolys();
  polys->InitTraversal();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  std::vector<vtkIdType> cells; // the cell of each triangle, for the materials
  for (vtkIdType cell = 0; polys->GetNextCell(count, ids); ++cell) {
    if (count != 3) continue;
    cells.push_back(cell);
    for (int k = 0; k < 3; ++k)
      if (ids[k] < 0 || ids[k] >= n)
        throw Error("object", path + ": a face names vertex " + std::to_string(ids[k] + 1) + " of " + std::to_string(n));
    mesh->triangles.push_back({std::uint32_t(ids[0]), std::uint32_t(ids[1]), std::uint32_t(ids[2])});
  }
  if (mesh->triangles.empty())
    throw Error("object",
                path + ": the mesh holds no triangles (an unreadable or empty " + ext.toStdString() + " file)");
  if (ext == "obj") readObjMaterials(poly, cells, faceMaterials, path, materialFolder, *mesh);
  return mesh;
}

} // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const std::string& materialFolder) {
  const QFileInfo info(QString::fromStdString(path));
  if (!pathExists(path)) throw Error("object", path + ": no such mesh file");
  const std::string folder = materialFolder.empty() ? info.absolutePath().toStdString() : materialFolder;
  static FileCache<TriangleMesh> cache;
  return cache.get(path, folder, [&] { return read(info, folder); });
}

std::string pathInsideFolder(const std::string& path, const std::string& folder, const std::string& what) {
  const QString file = QFileInfo(QString::fromStdString(path)).canonicalFilePath();
  const QString root = QFileInfo(QString::fromStdString(folder)).canonicalFilePath();
  if (file.isEmpty() || root.isEmpty())
    throw Error("object", what + " " + path + " does not resolve to a file (a dangling link?)");
  if (!file.startsWith(root + "/"))
    throw Error("object", what + " " + path + " lies outside the object's folder " + root.toStdString() +
                              " (it resolves to " + file.toStdString() + "): an object may name only its own files");
  return file.toStdString();
}

std::string resolveMeshPath(const std::string& filename, const std::string& urdfDir, const std::string& field) {
  QString name = QString::fromStdString(filename);
  const QDir base(QString::fromStdString(urdfDir));
  if (name.startsWith("file://")) name = name.mid(7);
  QString candidate;
  if (name.startsWith("package://"))
    candidate = base.filePath(name.mid(10).section('/', 1)); // drop the package name: the folder is the package
  else
    candidate = QFileInfo(name).isAbsolute() ? name : base.filePath(name);
  if (!pathExists(candidate.toStdString()))
    throw Error("object", field + ": mesh '" + filename + "' not found (looked for " + candidate.toStdString() + ")");
  return pathInsideFolder(QDir::cleanPath(candidate).toStdString(), urdfDir, field + ": mesh '" + filename + "':");
}

} // namespace adarpg::sim
