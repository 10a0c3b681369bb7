#pragma once
/// Normals of a part cloud, estimated as the back-projection of an episode estimates them;
/// its own small library, so that the part library (training data) and the perception
/// stages share it without depending on each other.
#include "core/geometry/PartCloud.h"

namespace adarpg {

/// Replaces the cloud's normals by PCL's estimate from its `neighbours` nearest points,
/// oriented toward its viewpoint (without one: away from its centroid); a point without a
/// usable neighbourhood faces the camera (or points away from the centroid).
void estimateNormals(PartCloud& cloud, int neighbours = 16);

} // namespace adarpg
