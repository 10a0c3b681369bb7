#pragma once
/// The Qt 6 <-> VTK bridge, drawn on a render thread of its own: a vtkGenericOpenGLRenderWindow
/// renders into a framebuffer object of an OpenGL context that belongs to that thread (VTK's
/// own Qt widget is built for Qt 5 on this platform), and the finished frame is shown as an
/// image by this plain widget. On a software rasteriser (llvmpipe) one frame takes tens to
/// hundreds of milliseconds; none of it is spent on the GUI thread, which only paints the
/// image, so the window keeps taking input while a view draws.
///
/// The VTK scene belongs to the render thread: callers change it only through change(),
/// whose closures run there, in order, before the next frame. Frames are throttled to
/// maxFrameRate and skipped while the view is hidden (it draws when shown again).
///
/// Where no OpenGL 3.2 context can be made (the offscreen platform of widget tests, a display
/// without GL) the view shows a placeholder that says why, and change() does nothing.
/// VTK headers stay in the .cpp: callers forward-declare the VTK classes they use.
#include <QElapsedTimer>
#include <QImage>
#include <QWidget>

#include <functional>
#include <memory>

class vtkRenderer;

class QLabel;
class QTimer;

namespace adarpg::widgets {

class VtkView : public QWidget {
  Q_OBJECT
public:
  explicit VtkView(QWidget* parent = nullptr);
  /// Stops the render thread (shutdown()).
  ~VtkView() override;

  /// Makes OpenGL 3.2 core with a 24-bit depth buffer the default surface format, as the
  /// bridge needs. Call before constructing QApplication.
  static void setDefaultSurfaceFormat();
  /// Why there is no OpenGL view here, or an empty string when there is one.
  static QString glUnavailableReason();

  bool hasGl() const { return hasGl_; }
  /// Placeholder text shown instead of the view (empty when the view is live).
  QString placeholderText() const;

  /// Runs `change` on the render thread with the renderer, after the changes sent before it
  /// and before the next frame. It must touch VTK objects of this view only there; anything
  /// it captures must outlive the view's shutdown() or be captured by value.
  void change(std::function<void(vtkRenderer*)> change);
  /// Asks for a frame: at most maxFrameRate a second, only while the view is visible.
  void render();
  /// Frames a second render() allows (default 30; 0: no limit).
  void setMaxFrameRate(double hz);
  /// Applies pending changes, draws a frame and waits for it (measurements, screenshots);
  /// false without GL or when the frame failed.
  bool renderNow();
  /// The last frame drawn (after renderNow() or a render()); a null image without GL.
  QImage grabImage() const { return frame_; }
  /// GL_RENDERER of the render thread's context ("llvmpipe ..."), empty without GL.
  QString glRendererName();
  /// Frames drawn so far.
  int frameCount() const { return frames_; }
  /// Called on the render thread, from within a change, with the view-pixel position (origin
  /// bottom-left, device pixels) of a click that did not drag; the context is current there,
  /// so pickers can run.
  void setClickHandler(std::function<void(vtkRenderer*, int x, int y)> handler);
  /// Stops the render thread after the frame in progress; changes still queued are dropped.
  /// Owners call it first in their destructor, before what their changes refer to is gone.
  void shutdown();

Q_SIGNALS:
  /// A new frame is shown (frameCount() went up).
  void frameShown();

protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void changeEvent(QEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  class RenderThread;
  void requestFrame();
  void showFrame(const QImage& image, quint64 number);
  void interact(int vtkEvent, QPointF pos, Qt::KeyboardModifiers mods);

  std::shared_ptr<RenderThread> thread_;
  bool hasGl_ = false;
  QLabel* placeholder_ = nullptr;
  QString reason_;
  QImage frame_;
  int frames_ = 0;
  quint64 shownNumber_ = 0; ///< number of the frame shown (frames are numbered as drawn)
  QTimer* throttle_ = nullptr;
  QElapsedTimer sinceFrame_;
  int minFrameMs_ = 33;
  bool dirty_ = false;
  QPoint pressAt_;
  std::function<void(vtkRenderer*, int, int)> clickHandler_;
};

} // namespace adarpg::widgets
