#pragma once
/// Where to drag a handle of the annotation view's box widget, for the measurements and the GL
/// tests that drive it with the mouse as an operator does.
#include <QPointF>

namespace adarpg::widgets {

class AnnotationView;

/// A face handle of the box shown and the screen direction in which dragging it moves that
/// face outward.
struct HandleDrag {
  int face = -1;   ///< 0-5, -1 when no box is shown
  QPointF at;      ///< the handle, widget pixels of the view's VtkView
  QPointF outward; ///< unit screen direction
};

/// The handle of a face turned toward the camera whose outward motion shows most on the screen.
HandleDrag outwardDrag(const AnnotationView& view);

} // namespace adarpg::widgets
