#include "sim/render/ShapeSource.h"
#include "core/geometry/MeshPolyData.h"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkImageData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkSphereSource.h>
#include <vtkTexture.h>
#include <vtkTransform.h>
#include <vtkTrivialProducer.h>

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>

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

std::vector<ShapeSurface> materialSurfaces(const VisualShape& s) {
  if (s.kind != VisualShape::Kind::Mesh || !s.meshMaterials || !s.mesh || s.mesh->materials.empty()) return {};
  const TriangleMesh& mesh = *s.mesh;
  // Triangles by how they are drawn, in the order that first appears (the same draw order every
  // run): (texture, r, g, b, front only).
  using Look = std::tuple<const MeshTexture*, float, float, float, bool>;
  const Look plain{nullptr, s.rgb.x(), s.rgb.y(), s.rgb.z(), false};
  std::map<Look, std::size_t> slot;
  std::vector<ShapeSurface> out;
  std::vector<std::vector<std::uint32_t>> triangles;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::int32_t m = t < mesh.triangleMaterials.size() ? mesh.triangleMaterials[t] : -1;
    const MeshMaterial* mat = m >= 0 && std::size_t(m) < mesh.materials.size() ? &mesh.materials[std::size_t(m)]
                                                                               : nullptr;
    const bool own = mat && mat->defined;
    ShapeSurface surface;
    surface.rgb = own ? mat->rgb : s.rgb;
    if (own) surface.texture = mat->texture;
    surface.frontOnly = t < mesh.twinned.size() && mesh.twinned[t];
    const Look look{surface.texture.get(), surface.rgb.x(), surface.rgb.y(), surface.rgb.z(), surface.frontOnly};
    auto [it, added] = slot.emplace(look, out.size());
    if (added) {
      out.push_back(std::move(surface));
      triangles.emplace_back();
    }
    triangles[it->second].push_back(std::uint32_t(t));
  }
  if (out.size() == 1 && slot.begin()->first == plain) return {};
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k].polys = meshPolyData(mesh, s.size, &triangles[k], out[k].frontOnly);
  return out;
}

/// A texture image as VTK's texture (bilinear, repeated outside 0..1).
vtkSmartPointer<vtkTexture> textureOf(const MeshTexture& t) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(t.width, t.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(image->GetScalarPointer(), t.rgb.data(), t.rgb.size());
  auto texture = vtkSmartPointer<vtkTexture>::New();
  texture->SetInputData(image);
  texture->InterpolateOn();
  texture->RepeatOn();
  return texture;
}

/// The lit look of a shape's polygons: `rgb` (times `texture`, where given), shaded.
vtkSmartPointer<vtkActor> litActor(vtkAlgorithmOutput* port, vtkPolyData* polys, const Eigen::Vector3f& rgb,
                                   vtkTexture* texture, vtkTransform* transform, bool frontOnly) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  if (port)
    mapper->SetInputConnection(port);
  else
    mapper->SetInputData(polys);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->SetUserTransform(transform);
  if (texture) actor->SetTexture(texture);
  auto* lp = actor->GetProperty();
  lp->SetColor(rgb.x(), rgb.y(), rgb.z());
  lp->SetAmbient(0.25);
  lp->SetDiffuse(0.8);
  lp->SetSpecular(0.15);
  lp->SetSpecularPower(25.0);
  lp->SetInterpolationToGouraud();
  lp->SetBackfaceCulling(frontOnly);
  return actor;
}

} // namespace adarpg::sim
