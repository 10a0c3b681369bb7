#pragma once
/// The part library D_pa: procedurally generated part point clouds of the paper's eleven
/// training categories (124 parts), with no object around them, each sampled as
/// single depth-camera views (the visible side from a random viewpoint through a camera of
/// the simulator's focal length, depth noise, dropout, no voxels, like the simulator's
/// back-projection) and as full surfaces, and
/// labelled by the annotation algorithm from the part's affordance-surface plane.
#include "core/affordance/LabelledPart.h"

#include <cstdint>
#include <vector>

namespace adarpg {

struct PartLibraryOptions {
  std::uint64_t seed = 1; ///< shapes, poses, viewpoints and noise all follow from it
  int viewsPerPart = 4;   ///< single depth-camera views of each part
  int fullPerPart = 1;    ///< full-surface samples of each part
  /// The VAT-MART-style baseline's data: the same parts on a procedurally generated object
  /// body; labels stay on the part (partMask says which points are the part's).
  bool wholeObject = false;
  /// Voxel size of the views, metres; 0 (the default) keeps one point per pixel, as
  /// PartCloudParams::voxelSize does by default.
  float voxelSize = 0.0f;
  /// Focal length of the views' camera in pixels: the simulator's (640 x 480, 45 degree
  /// vertical field of view: 240 / tan(22.5 deg)), so a part at a given distance gets the
  /// point density the simulator's back-projection gives it.
  float focalPixels = 579.4f;
};

/// Every sample of the library, annotated (LabelledPart::labels filled). Reproducible:
/// the same options give the same clouds bit for bit.
std::vector<LabelledPart> generatePartLibrary(const PartLibraryOptions& options);

/// Number of parts in the library (the sum of the paper's category counts: 124).
int partLibrarySize();

} // namespace adarpg
