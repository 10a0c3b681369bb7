#include "sim/render/ShapeSource.h"
#include "core/geometry/MeshPolyData.h"

#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkSphereSource.h>
#include <vtkTrivialProducer.h>

#include <cmath>

namespace adarpg::sim {
namespace {

constexpr int kCylinderResolution = 32;

} // namespace

vtkSmartPointer<vtkAlgorithm> shapeSource(const VisualShape& s, Eigen::Isometry3d& local) {
  vtkSmartPointer<vtkAlgorithm> source;
  switch (s.kind) {
  case VisualShape::Kind::Box: {
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(s.size.x());
    cube->SetYLength(s.size.y());
    cube->SetZLength(s.size.z());
    source = cube;
    break;
  }
  case VisualShape::Kind::Cylinder: {
    auto cyl = vtkSmartPointer<vtkCylinderSource>::New();
    cyl->SetRadius(s.size.x());
    cyl->SetHeight(s.size.y());
    cyl->SetResolution(kCylinderResolution);
    cyl->CappingOn();
    source = cyl;
    // VTK's cylinder runs along its local y, URDF's along z: rotate y onto z.
    local = local * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
    break;
  }
  case VisualShape::Kind::Sphere: {
    auto sph = vtkSmartPointer<vtkSphereSource>::New();
    sph->SetRadius(s.size.x());
    sph->SetThetaResolution(32);
    sph->SetPhiResolution(20);
    source = sph;
    break;
  }
  case VisualShape::Kind::Mesh: {
    auto producer = vtkSmartPointer<vtkTrivialProducer>::New();
    producer->SetOutput(meshPolyData(*s.mesh, s.size));
    source = producer;
    break;
  }
  }
  return source;
}

} // namespace adarpg::sim
