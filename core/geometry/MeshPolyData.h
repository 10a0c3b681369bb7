#pragma once
/// A TriangleMesh as VTK polygon data with point normals, for the two places that draw meshes
/// (the simulated camera and the console's scene view). Header-only so that adarpg_core needs
/// no VTK: include it only from a .cpp file of a target that links VTK.
#include "core/geometry/TriangleMesh.h"

#include <vector>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>

namespace adarpg {

/// The mesh scaled per axis by `scale`, with smooth normals split at creases sharper than 40°,
/// and the texture coordinates of mesh.uv where it has them. With `subset` (indices into
/// mesh.triangles), only those triangles and the vertices they use. `asWound` leaves the
/// triangles as the file winds them and computes no normals (VTK then shades each triangle flat,
/// facing the viewer), for triangles drawn only from their front.
inline vtkSmartPointer<vtkPolyData> meshPolyData(const TriangleMesh& mesh, const Eigen::Vector3d& scale,
                                                 const std::vector<std::uint32_t>* subset = nullptr,
                                                 bool asWound = false) {
  const bool withUv = mesh.uv.size() == mesh.vertices.size();
  std::vector<vtkIdType> index(mesh.vertices.size(), -1); // vertex -> point, -1 when unused
  vtkIdType used = 0;
  if (!subset)
    for (auto& i : index) i = used++;
  else
    for (std::uint32_t t : *subset)
      for (std::uint32_t v : mesh.triangles[t])
        if (index[v] < 0) index[v] = used++;
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(used);
  vtkNew<vtkFloatArray> uv;
  uv->SetNumberOfComponents(2);
  uv->SetNumberOfTuples(withUv ? used : 0);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (index[i] < 0) continue;
    const Eigen::Vector3d p = mesh.vertices[i].cast<double>().cwiseProduct(scale);
    points->SetPoint(index[i], p.x(), p.y(), p.z());
    if (withUv) uv->SetTypedTuple(index[i], mesh.uv[i].data());
  }
  vtkNew<vtkCellArray> cells;
  auto add = [&](const std::array<std::uint32_t, 3>& t) {
    const vtkIdType ids[3] = {index[t[0]], index[t[1]], index[t[2]]};
    cells->InsertNextCell(3, ids);
  };
  if (subset)
    for (std::uint32_t t : *subset) add(mesh.triangles[t]);
  else
    for (const auto& t : mesh.triangles) add(t);
  vtkNew<vtkPolyData> raw;
  raw->SetPoints(points);
  raw->SetPolys(cells);
  if (withUv) raw->GetPointData()->SetTCoords(uv);
  if (asWound) return raw;
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(raw);
  normals->SetFeatureAngle(40);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->Update();
  return normals->GetOutput();
}

} // namespace adarpg
