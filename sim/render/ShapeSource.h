#pragma once
/// The VTK pieces of a visual shape for the offscreen renderer: the source of its polygons,
/// the surfaces of a mesh's materials, and the lit actor of each. Internal to sim/render.
#include "sim/render/Visuals.h"

#include <vtkAlgorithm.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <vector>

class vtkActor;
class vtkAlgorithmOutput;
class vtkPolyData;
class vtkTexture;
class vtkTransform;

namespace adarpg::sim {

/// A source of the shape's polygons, centred on its frame and of its size. A cylinder's
/// source runs along its y axis, URDF's along z: `local` (the shape's pose in its link) is
/// turned to match.
vtkSmartPointer<vtkAlgorithm> shapeSource(const VisualShape& s, Eigen::Isometry3d& local);

/// Polygons of a shape drawn in one colour, with one texture or none.
struct ShapeSurface {
  vtkSmartPointer<vtkPolyData> polys;
  Eigen::Vector3f rgb = Eigen::Vector3f::Ones();
  std::shared_ptr<const MeshTexture> texture;
  bool frontOnly = false; ///< triangles whose backs are triangles of their own (TriangleMesh::twinned)
};

/// What the lit pass draws of a mesh shown with its file's materials: one surface per distinct
/// colour, texture and frontOnly, the triangles without a defined material in s.rgb; in the
/// frame of shapeSource()'s polygons. Empty where the shape has one colour, s.rgb, and no
/// twinned triangles (shapeSource() serves).
std::vector<ShapeSurface> materialSurfaces(const VisualShape& s);

/// A texture image as VTK's texture (bilinear, repeated outside 0..1).
vtkSmartPointer<vtkTexture> textureOf(const MeshTexture& t);

/// The lit look of polygons (from `port`, or `polys` where it is null): `rgb` (times `texture`,
/// where given), shaded, placed by `transform`; with `frontOnly`, back faces are culled.
vtkSmartPointer<vtkActor> litActor(vtkAlgorithmOutput* port, vtkPolyData* polys, const Eigen::Vector3f& rgb,
                                   vtkTexture* texture, vtkTransform* transform, bool frontOnly = false);

} // namespace adarpg::sim
