#include "widgets/measure/AnnotationDrag.h"

#include "widgets/annotate/AnnotationView.h"
#include "widgets/views/VtkView.h"

#include <cmath>

namespace adarpg::widgets {

HandleDrag outwardDrag(const AnnotationView& view) {
  HandleDrag best;
  if (!view.showsBox()) return best;
  const PartBox& box = view.shownBox();
  const AnnotationCamera& camera = view.camera();
  double longest = 0;
  for (int f = 0; f < 6; ++f) {
    const Eigen::Vector3f n = (f % 2 ? 1.0f : -1.0f) * box.pose.linear().col(f / 2);
    if (n.dot(camera.back()) < 0.2f) continue; // faces away, or seen edge-on
    const QPointF at = view.handlePosition(f);
    Eigen::Vector3f local = box.local.center();
    local[f / 2] = f % 2 ? box.local.max()[f / 2] : box.local.min()[f / 2];
    const QPointF ahead = camera.project(box.pose * local + 0.01f * n, view.vtkView()->size()) - at;
    const double length = std::hypot(ahead.x(), ahead.y());
    if (length > longest) longest = length, best = {f, at, ahead / length};
  }
  return best;
}

} // namespace adarpg::widgets
