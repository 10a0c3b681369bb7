#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxFit.h"
#include "core/common/Error.h"

#include <algorithm>

namespace adarpg {

void checkAnnotationCloud(const PartCloud& cloud, const std::string& what, std::size_t minPoints) {
  if (cloud.points.empty()) throw Error("annotate", "'" + what + "': the cloud has no points");
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    if (!cloud.points[i].allFinite())
      throw Error("annotate", "'" + what + "': point " + std::to_string(i) + " has a NaN or infinite coordinate");
  if (!cloud.normals.empty() && cloud.normals.size() != cloud.points.size())
    throw Error("annotate", "'" + what + "': " + std::to_string(cloud.normals.size()) + " normals for " +
                                std::to_string(cloud.points.size()) + " points");
  for (std::size_t i = 0; i < cloud.normals.size(); ++i)
    if (!cloud.normals[i].allFinite())
      throw Error("annotate", "'" + what + "': the normal of point " + std::to_string(i) + " is not finite");
  if (cloud.points.size() < minPoints)
    throw Error("annotate", "'" + what + "' has " + std::to_string(cloud.points.size()) +
                                " points, fewer than the model's first sampling level (" + std::to_string(minPoints) +
                                " centres)");
}

AnnotationEdit AnnotationEdit::onFace(const PartBox& box, int face) {
  AnnotationEdit e;
  e.box = box;
  e.face = face;
  e.plane = boxFacePlane(box, face);
  return e;
}

AnnotationEdit AnnotationEdit::onPlane(const PartBox& box, const SurfacePlane& plane) {
  AnnotationEdit e;
  e.box = box;
  e.face = -1;
  e.plane = plane;
  return e;
}

AnnotationEdit AnnotationEdit::brush(std::vector<std::uint32_t> indices, std::int8_t value) {
  AnnotationEdit e;
  e.kind = Brush;
  e.values.assign(indices.size(), value);
  e.indices = std::move(indices);
  return e;
}

AnnotationSession::AnnotationSession(LabelledPart part, const std::string& what, const AnnotationParams& params)
    : part_(std::move(part)), params_(params), what_(what) {
  checkAnnotationCloud(part_.cloud, what);
  const std::size_t n = part_.cloud.size();
  part_.partMask.clear(); // a person annotates part clouds, not whole objects
  forced_.assign(n, 0);
  for (auto i : part_.manual.added)
    if (i < n) forced_[i] = 1;
  for (auto i : part_.manual.removed)
    if (i < n) forced_[i] = -1;
  const bool noBox = part_.box.local.isEmpty();
  if (noBox) {
    part_.box = fitOrientedBox(part_.cloud);
    part_.manual.face = 5;
  }
  if (part_.manual.face >= 0)
    part_.surface = boxFacePlane(part_.box, part_.manual.face);
  else
    part_.manual.face = faceOfPlane(part_.box, part_.surface);
  relabel();
}

AnnotationEdit AnnotationSession::apply(const AnnotationEdit& edit) {
  if (edit.kind == AnnotationEdit::Brush) {
    if (edit.values.size() != edit.indices.size())
      throw Error("annotate", "a brush edit has " + std::to_string(edit.values.size()) + " values for " +
                                  std::to_string(edit.indices.size()) + " points");
    for (auto i : edit.indices)
      if (i >= forced_.size())
        throw Error("annotate",
                    "the brush names point " + std::to_string(i) + " of a cloud of " + std::to_string(forced_.size()));
    AnnotationEdit undo = edit;
    for (std::size_t k = 0; k < edit.indices.size(); ++k) {
      undo.values[k] = forced_[edit.indices[k]];
      forced_[edit.indices[k]] = edit.values[k];
    }
    applyForced(); // the box and surface are as they were: so are the algorithm's labels
    return undo;
  }
  AnnotationEdit undo = AnnotationEdit::onPlane(part_.box, part_.surface);
  undo.face = part_.manual.face;
  part_.box = edit.box;
  part_.manual.face = edit.face >= 0 && edit.face < kBoxFaces ? edit.face : -1;
  part_.surface = part_.manual.face >= 0 ? boxFacePlane(edit.box, part_.manual.face) : edit.plane;
  relabel();
  return undo;
}

void AnnotationSession::setParams(const AnnotationParams& params) {
  params_ = params;
  relabel();
}

void AnnotationSession::relabel() {
  algorithmProblem_.clear();
  annotation_ = Annotation{};
  try {
    checkBox(part_.box);
    const float n = part_.surface.normal.norm();
    if (!(n > 0.5f)) throw Error("annotate", "the surface has no normal");
    part_.surface.normal /= n;
    part_.surface.offset /= n;
    annotation_ = annotate(part_, params_);
    if (annotation_.positives == 0)
      algorithmProblem_ = "no point of the cloud touches the affordance surface within its band";
  } catch (const Error& e) {
    algorithmProblem_ = e.what();
  }
  applyForced();
}

void AnnotationSession::applyForced() {
  problem_ = algorithmProblem_;
  const std::size_t count = part_.cloud.size();
  part_.labels = annotation_.labels.size() == count ? annotation_.labels : std::vector<std::uint8_t>(count, 0);
  part_.manual.added.clear();
  part_.manual.removed.clear();
  for (std::size_t i = 0; i < count; ++i) {
    if (forced_[i] > 0) part_.manual.added.push_back(std::uint32_t(i)), part_.labels[i] = 1;
    if (forced_[i] < 0) part_.manual.removed.push_back(std::uint32_t(i)), part_.labels[i] = 0;
  }
  positives_ = std::size_t(std::count(part_.labels.begin(), part_.labels.end(), std::uint8_t(1)));
  // The brush can label a part whose surface touches nothing; then there is no problem left.
  if (!problem_.empty() && annotation_.labels.size() == count && positives_ > 0) problem_.clear();
}

LabelledPart AnnotationSession::annotatedPart(const std::string& category, const std::string& kind) const {
  if (!problem_.empty()) throw Error("annotate", "'" + what_ + "': " + problem_);
  if (category.empty()) throw Error("annotate", "'" + what_ + "': the part has no category");
  LabelledPart p = part_;
  p.category = category;
  p.kind = kind;
  if (p.source.empty()) p.source = "annotated:" + what_;
  return p;
}

} // namespace adarpg
