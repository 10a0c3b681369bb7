#pragma once
/// VtkView's render thread (VtkView.h): private to the view, included by its sources only, so
/// the VTK and OpenGL headers it needs stay out of the view's own header.
#include "widgets/views/VtkView.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QSize>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

namespace adarpg::widgets {

/// The render thread of one view: its OpenGL context (current on it for its whole life), a
/// framebuffer object of the view's size and the VTK window, renderer and interactor. It
/// waits for changes and frame requests and serves them in order.
class VtkView::RenderThread {
public:
  using Change = std::function<void(vtkRenderer*)>;
  /// The frame and its number: frames are numbered in the order they were drawn.
  using Delivery = std::function<void(const QImage&, quint64)>;

  /// `surface` is made on the GUI thread (as Qt requires) and used only here.
  explicit RenderThread(std::unique_ptr<QOffscreenSurface> surface);
  ~RenderThread() { stop(); }

  void post(Change c);
  /// A frame of `size` device pixels; frames asked for while one is drawn become one more.
  void requestFrame(QSize size, QSize logical, double dpr, Delivery deliver);
  /// The context's GL_RENDERER string (waits for the thread to answer).
  QString rendererName();
  vtkGenericRenderWindowInteractor* interactor() const { return interactor_; }
  bool failed() const { return failed_; }

  void stop();

private:
  void loop();
  void start();
  void finish();
  QImage frame(QSize size, QSize logical, double dpr);

  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLContext> ctx_;
  std::unique_ptr<QOpenGLFramebufferObject> fbo_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  vtkNew<vtkInteractorStyleTrackballCamera> style_;
  vtkNew<vtkRenderer> renderer_;
  bool initialised_ = false;
  bool failed_ = false;
  quint64 drawn_ = 0;

  std::mutex m_;
  std::condition_variable cv_;
  std::deque<Change> changes_;
  bool want_ = false, stopping_ = false;
  QSize size_, logical_;
  double dpr_ = 1;
  Delivery deliver_;
  std::thread thread_;
};

} // namespace adarpg::widgets
