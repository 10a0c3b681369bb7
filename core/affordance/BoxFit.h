#pragma once
/// The bounding box and the affordance surface a person starts from when annotating a part:
/// an oriented box fitted to the points, and the plane of one of its six faces.
#include "core/affordance/LabelledPart.h"

#include <string>

namespace adarpg {

/// An oriented box around every point: axes from the principal components of the points
/// (largest first, a right-handed frame), extents from the points' range along each axis.
/// Throws adarpg::Error("annotate", ...) for an empty cloud or one with a non-finite point.
PartBox fitOrientedBox(const PartCloud& cloud);

/// The six faces of a box: 0 -x, 1 +x, 2 -y, 3 +y, 4 -z, 5 +z of its own frame.
constexpr int kBoxFaces = 6;

/// The outward plane of face `face` (0-5) of `box`, in the world frame. Throws
/// adarpg::Error("annotate", ...) for another face number.
SurfacePlane boxFacePlane(const PartBox& box, int face);

/// "-x", "+x", "-y", "+y", "-z", "+z".
std::string boxFaceName(int face);

/// The face number of a name boxFaceName() gives; -1 for anything else.
int parseBoxFace(const std::string& name);

/// The box face whose outward plane is `plane` (normal within about 1 degree, offset within
/// a millimetre), or -1.
int faceOfPlane(const PartBox& box, const SurfacePlane& plane);

/// Throws adarpg::Error("annotate", ...) when the box cannot carry an annotation: a size that
/// is not finite or under 0.1 mm on an axis, or a pose that is not a rotation.
void checkBox(const PartBox& box);

} // namespace adarpg
