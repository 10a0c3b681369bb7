#pragma once
/// The Camera dock's content: the camera view under a small bar that switches it between the
/// RGB image and the depth image (the overlays stay on both).
#include <QWidget>

class QAction;

namespace adarpg::widgets {

class CameraView;

class CameraPanel : public QWidget {
  Q_OBJECT
public:
  explicit CameraPanel(QWidget* parent = nullptr);
  CameraView* view() const { return view_; }
  /// Checkable, exclusive: show the RGB image / the depth image.
  QAction* rgbAction() const { return rgb_; }
  QAction* depthAction() const { return depth_; }

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  CameraView* view_ = nullptr;
  QAction* rgb_ = nullptr;
  QAction* depth_ = nullptr;
};

} // namespace adarpg::widgets
