#pragma once
/// The workbench's 3D view: the part's points coloured by label (the heatmap's ends: positives
/// warm, negatives cool), the bounding box as a VTK box widget with handles, the surface face,
/// the part centre and radius. Drawn through the VTK bridge (VtkView) with the workbench's own
/// parallel camera, so that what the brush picks is what is drawn. Offscreen it shows the
/// bridge's placeholder.
///
/// The box widget: the six face handles move one face each (resize), the centre handle moves
/// the box, dragging a face turns it. The widget lives on the render thread; the view reports
/// each step of a drag (boxDragged) and its end (boxDropped) on the GUI thread, and
/// showSession() puts the widget where the document's box is whenever that differs from what
/// the widget shows (a fit, an undo, typed values).
///
/// The points are uploaded once per part (setCloud); a label change rewrites their colours in
/// place. While the operator turns the view, brushes or drags the box (setInteracting), a
/// cloud of more than kInteractivePoints points is drawn as an even subset of that many, all of
/// them again when the interaction ends: a software rasteriser spends about a microsecond a
/// point (docs/annotation.md has the figures).
#include "widgets/annotate/AnnotationCamera.h"

#include "core/affordance/LabelledPart.h"

#include <QWidget>

#include <array>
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

  /// The points of a part just opened; showSession() colours them.
  void setCloud(const PartCloud& cloud);
  /// Draws the session's part as it is now (setCloud() first when its cloud is not shown yet).
  void showSession(const AnnotationSession& session);
  /// Nothing open.
  void clear();
  AnnotationCamera& camera() { return camera_; }
  const AnnotationCamera& camera() const { return camera_; }
  /// Sets the VTK camera from camera() and draws.
  void applyCamera();
  /// The bridge (screenshots, frame timing, whether GL is there).
  VtkView* vtkView() const { return view_; }

  /// Points drawn while interacting, at most.
  static constexpr std::size_t kInteractivePoints = 20000;
  /// The operator is turning the view, brushing or dragging: draw the subset (true) or, when
  /// that ends, every point again.
  void setInteracting(bool interacting);
  bool interacting() const { return interacting_; }

  /// The box the widget shows (the document's, or where a drag has taken it).
  const PartBox& shownBox() const { return box_; }
  /// Whether a box is shown (a part is open).
  bool showsBox() const { return hasBox_; }
  /// Widget pixel of handle `handle` of the box shown: 0-5 the faces (numbered as
  /// boxFacePlane() numbers them), 6 the centre.
  QPointF handlePosition(int handle) const;
  /// Whether a press at widget pixel `pixel` lands on the box or one of its handles (the box
  /// widget takes it) rather than beside it (it turns the view).
  bool hitsBox(const QPointF& pixel) const;

Q_SIGNALS:
  /// The box widget is being dragged; `box` is where it is now.
  void boxDragged(const adarpg::PartBox& box);
  /// A drag of the box widget ended with the box at `box`.
  void boxDropped(const adarpg::PartBox& box);

private:
  struct Scene;
  void fromWidget(const std::array<Eigen::Vector3d, 8>& corners, bool finished);
  void placeWidget();

  VtkView* view_ = nullptr;
  std::shared_ptr<Scene> scene_;
  AnnotationCamera camera_;
  PartBox box_;
  bool hasBox_ = false;
  std::size_t points_ = 0; ///< points of the cloud uploaded
  bool interacting_ = false;
};

} // namespace adarpg::widgets
