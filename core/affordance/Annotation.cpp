#include "core/affordance/Annotation.h"
#include "core/common/Error.h"

#include <algorithm>
#include <cmath>

namespace adarpg {

namespace {

struct BoxExtent {
  float depth = 0;  ///< along the surface normal
  float across = 0; ///< the larger half-extent across the surface
};

/// Box extents along the normal and across it, from the box axes in the world; checks the
/// box and the normal.
BoxExtent boxExtent(const LabelledPart& part) {
  if (part.box.local.isEmpty() || part.box.local.sizes().minCoeff() < 0)
    throw Error("annotate", "part '" + part.source + "': the bounding box is empty");
  const Eigen::Vector3f n = part.surface.normal;
  if (!std::isfinite(n.norm()) || std::abs(n.norm() - 1.0f) > 1e-3f)
    throw Error("annotate", "part '" + part.source + "': the surface normal is not a unit vector");
  const Eigen::Matrix3f R = part.box.pose.linear();
  const Eigen::Vector3f half = part.box.local.sizes() / 2;
  BoxExtent e;
  for (int a = 0; a < 3; ++a) {
    const float along = std::abs(R.col(a).dot(n));
    e.depth += 2 * half[a] * along;
    // An axis mostly across the surface contributes its half-extent to the in-plane size.
    if (along < 0.7f) e.across = std::max(e.across, half[a]);
  }
  if (e.across <= 0) e.across = half.maxCoeff();
  return e;
}

float bandFor(const BoxExtent& e, const AnnotationParams& params) {
  return std::max(params.bandFraction * e.depth, params.minBand);
}

} // namespace

float surfaceBand(const LabelledPart& part, const AnnotationParams& params) { return bandFor(boxExtent(part), params); }

Annotation annotate(const LabelledPart& part, const AnnotationParams& params) {
  const auto& pts = part.cloud.points;
  if (pts.empty()) throw Error("annotate", "part '" + part.source + "': the cloud is empty");
  const BoxExtent extent = boxExtent(part);
  const Eigen::Vector3f n = part.surface.normal;

  Annotation a;
  a.band = bandFor(extent, params);
  a.radius = params.radiusFraction * extent.across;

  // Centroid of the surface points (all points when none lie in the band, e.g. a view that
  // missed the surface), refined toward the box centre; both projected onto the plane.
  // A whole-object cloud is annotated on the part's own points only, so that its labels are
  // the ones the part alone would get (object-body points near the plane move no centre).
  const bool masked = !part.partMask.empty();
  if (masked && part.partMask.size() != pts.size())
    throw Error("annotate", "part '" + part.source + "': the part mask and the cloud differ in number");
  auto onPart = [&](std::size_t i) { return !masked || part.partMask[i] != 0; };
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t count = 0;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (onPart(i) && std::abs(part.surface.distance(pts[i])) <= a.band) {
      sum += pts[i].cast<double>();
      ++count;
    }
  if (count == 0) {
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (onPart(i)) {
        sum += pts[i].cast<double>();
        ++count;
      }
  }
  if (count == 0) throw Error("annotate", "part '" + part.source + "': the part mask marks no point");
  const Eigen::Vector3f centroid = (sum / double(count)).cast<float>();
  const Eigen::Vector3f boxCentre = part.box.pose * part.box.local.center();
  Eigen::Vector3f c = (1 - params.boxWeight) * centroid + params.boxWeight * boxCentre;
  c -= part.surface.distance(c) * n;
  a.centre = c;

  a.labels.assign(pts.size(), 0);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const float d = part.surface.distance(pts[i]);
    if (!onPart(i) || std::abs(d) > a.band) continue;
    const Eigen::Vector3f inPlane = (pts[i] - d * n) - c;
    if (inPlane.norm() <= a.radius) {
      a.labels[i] = 1;
      ++a.positives;
    }
  }
  return a;
}

void annotateInPlace(LabelledPart& part, const AnnotationParams& params) {
  part.labels = annotate(part, params).labels;
}

} // namespace adarpg
