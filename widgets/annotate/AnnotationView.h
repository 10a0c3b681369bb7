#pragma once
/// The workbench's 3D view: the part's points coloured by label (the heatmap's ends: positives
/// warm, negatives cool), the bounding box, the surface face, the part centre and radius. Drawn
/// through the VTK bridge (VtkView) with the workbench's own parallel camera, so that what the
/// brush picks is what is drawn. Offscreen it shows the bridge's placeholder.
#include "widgets/annotate/AnnotationCamera.h"

#include <QWidget>

#include <memory>

namespace adarpg {
class AnnotationSession;
}

namespace adarpg::widgets {

class VtkView;

class AnnotationView : public QWidget {
  Q_OBJECT
public:
  explicit AnnotationView(QWidget* parent = nullptr);
  ~AnnotationView() override;

  /// Draws the session's part as it is now.
  void showSession(const AnnotationSession& session);
  /// Nothing open.
  void clear();
  AnnotationCamera& camera() { return camera_; }
  /// Sets the VTK camera from camera() and draws.
  void applyCamera();
  /// The bridge (screenshots, frame timing, whether GL is there).
  VtkView* vtkView() const { return view_; }

private:
  struct Scene;
  VtkView* view_ = nullptr;
  std::shared_ptr<Scene> scene_;
  AnnotationCamera camera_;
};

} // namespace adarpg::widgets
