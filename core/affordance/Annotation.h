#pragma once
/// The annotation algorithm that turns a part cloud, its bounding box and its affordance
/// surface into per-point labels: find the part centre on the surface (the centroid of the
/// surface points, pulled toward the bounding-box centre), then mark the points that lie on
/// the surface (within a band of the plane) and near that centre (within a radius scaled to
/// the part's extent across the surface).
#include "core/affordance/LabelledPart.h"

namespace adarpg {

struct AnnotationParams {
  /// Surface band: max(bandFraction * box depth along the normal, minBand) from the plane.
  float bandFraction = 0.25f;
  float minBand = 0.002f; ///< metres
  /// Radius: radiusFraction * the larger half-extent of the box across the surface.
  float radiusFraction = 0.6f;
  /// Weight of the bounding-box centre in the refined centre (0: centroid only).
  float boxWeight = 0.5f;
};

/// What the algorithm found, for diagnostics and tests.
struct Annotation {
  std::vector<std::uint8_t> labels;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(); ///< on the surface plane
  float radius = 0;
  float band = 0;
  std::size_t positives = 0;
};

/// The band about the surface plane within which annotate() labels points (see
/// AnnotationParams), from the part's box and surface. Throws as annotate() for a degenerate box.
float surfaceBand(const LabelledPart& part, const AnnotationParams& params = {});

/// Labels `part.cloud`; with a part mask (whole-object clouds) only the part's own points
/// take part and can be labelled, so the labels equal those of the part cloud alone. Throws adarpg::Error("annotate", ...) for an empty cloud, a
/// degenerate box, a surface normal that is not a unit vector or a part mask of another size
/// or with no point on the part.
Annotation annotate(const LabelledPart& part, const AnnotationParams& params = {});

/// annotate() and store the labels in `part`.
void annotateInPlace(LabelledPart& part, const AnnotationParams& params = {});

} // namespace adarpg
