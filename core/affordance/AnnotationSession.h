#pragma once
/// One part being annotated by a person: the cloud, the bounding box and the affordance
/// surface they placed, and the points they forced on or off with the brush. The labels are
/// the annotation algorithm's (Annotation.h) with those forced points on top, recomputed
/// after every edit. Edits are plain data; apply() returns the edit that undoes it, so that
/// the console's undo stack and a batch on the command line run the same steps.
#include "core/affordance/Annotation.h"

#include <string>

namespace adarpg {

/// Points a cloud needs before it can be a part: the network's first sampling level.
constexpr std::size_t kMinAnnotationPoints = 1024;

/// Throws adarpg::Error("annotate", ...) for a cloud that cannot be annotated: empty, with a
/// non-finite point or normal, fewer than `minPoints` points, normals of another count.
/// `what` names the cloud (a file) in the message.
void checkAnnotationCloud(const PartCloud& cloud, const std::string& what, std::size_t minPoints = kMinAnnotationPoints);

/// One step a person takes. Geometry: the box, and the surface as a box face (`face` 0-5,
/// which follows the box when it moves) or a free plane (`face` -1). Brush: per point of
/// `indices`, 1 forces the label on, -1 off, 0 gives it back to the algorithm.
struct AnnotationEdit {
  enum Kind { Geometry, Brush };
  Kind kind = Geometry;
  PartBox box;
  int face = -1;
  SurfacePlane plane;
  std::vector<std::uint32_t> indices;
  std::vector<std::int8_t> values;

  /// The box with one of its faces as the surface.
  static AnnotationEdit onFace(const PartBox& box, int face);
  /// The box with a freely placed plane.
  static AnnotationEdit onPlane(const PartBox& box, const SurfacePlane& plane);
  /// The brush: every index forced to `value`.
  static AnnotationEdit brush(std::vector<std::uint32_t> indices, std::int8_t value);
};

class AnnotationSession {
public:
  /// Starts on `part` (checked by checkAnnotationCloud). A part loaded from a dataset keeps
  /// its box, surface and forced points; one with no box yet gets the fitted box and its +z
  /// face. Throws adarpg::Error("annotate", ...) naming `what`.
  explicit AnnotationSession(LabelledPart part, const std::string& what, const AnnotationParams& params = {});

  /// The part with the current box, surface, forced points (manual) and labels.
  const LabelledPart& part() const { return part_; }
  /// The algorithm's result before the forced points (centre, radius, band).
  const Annotation& annotation() const { return annotation_; }
  int face() const { return part_.manual.face; }
  std::size_t positives() const { return positives_; }
  std::size_t negatives() const { return part_.cloud.size() - positives_; }
  /// Why the labels are not usable as they stand (empty when they are): the box is degenerate,
  /// no point touches the surface.
  const std::string& problem() const { return problem_; }

  /// Applies `edit` and relabels; returns the edit that undoes it. A degenerate box is taken
  /// (the person is still dragging) and reported by problem(); a brush index outside the cloud
  /// throws adarpg::Error("annotate", ...) and changes nothing.
  AnnotationEdit apply(const AnnotationEdit& edit);

  /// The part ready to be saved: category and kind set. Throws adarpg::Error("annotate", ...)
  /// with problem() when there is one, or when the category is empty.
  LabelledPart annotatedPart(const std::string& category, const std::string& kind) const;

  /// Recomputes the labels (after a change of parameters).
  void setParams(const AnnotationParams& params);

private:
  /// Runs the annotation algorithm, then applyForced().
  void relabel();
  /// The labels: the algorithm's last result with the forced points on top.
  void applyForced();

  LabelledPart part_;
  AnnotationParams params_;
  Annotation annotation_;
  std::vector<std::int8_t> forced_; ///< per point: 1 on, -1 off, 0 the algorithm's
  std::size_t positives_ = 0;
  std::string problem_, algorithmProblem_;
  std::string what_;
};

} // namespace adarpg
