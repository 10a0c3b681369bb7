#pragma once
/// A TriangleMesh as VTK polygon data with point normals, for the two places that draw meshes
/// (the simulated camera and the console's scene view). Header-only so that adarpg_core needs
/// no VTK: include it only from a .cpp file of a target that links VTK.
#include "core/geometry/TriangleMesh.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>

namespace adarpg {

/// The mesh scaled per axis by `scale`, with smooth normals split at creases sharper than 40°.
inline vtkSmartPointer<vtkPolyData> meshPolyData(const TriangleMesh& mesh, const Eigen::Vector3d& scale) {
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(vtkIdType(mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.vertices[i].cast<double>().cwiseProduct(scale);
    points->SetPoint(vtkIdType(i), p.x(), p.y(), p.z());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : mesh.triangles) {
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    cells->InsertNextCell(3, ids);
  }
  vtkNew<vtkPolyData> raw;
  raw->SetPoints(points);
  raw->SetPolys(cells);
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(raw);
  normals->SetFeatureAngle(40);
  normals->SplittingOn();
  normals->ConsistencyOn();
  normals->Update();
  return normals->GetOutput();
}

} // namespace adarpg
