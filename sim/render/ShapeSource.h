#pragma once
/// The VTK source of a visual shape's polygons, for the offscreen renderer. Internal to
/// sim/render.
#include "sim/render/Visuals.h"

#include <vtkAlgorithm.h>
#include <vtkSmartPointer.h>

namespace adarpg::sim {

/// A source of the shape's polygons, centred on its frame and of its size. A cylinder's
/// source runs along its y axis, URDF's along z: `local` (the shape's pose in its link) is
/// turned to match.
vtkSmartPointer<vtkAlgorithm> shapeSource(const VisualShape& s, Eigen::Isometry3d& local);

} // namespace adarpg::sim
