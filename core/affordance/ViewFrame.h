#pragma once
/// The affordance model's input frame. A part is seen from a camera, and the side a person
/// acts on (a cap's top, a handle's front) faces that camera in all but odd views; a turn
/// about the vertical that puts the camera in one direction removes the room's yaw, which
/// carries no information about the part, and leaves gravity where it is (an upright cap's
/// top stays +z, a knob on a vertical face shows its front toward -x).
#include "core/geometry/PartCloud.h"

#include <Eigen/Core>

namespace adarpg {

/// Rotation about the world z axis that brings the horizontal direction from the cloud's
/// centroid to its viewpoint onto -x. Identity when the cloud has no viewpoint or no points,
/// or when the camera is (within a millimetre) straight above or below the centroid.
Eigen::Matrix3f viewRotation(const PartCloud& cloud);

} // namespace adarpg
