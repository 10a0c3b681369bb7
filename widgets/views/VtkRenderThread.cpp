#include "widgets/views/VtkRenderThread.h"

#include "widgets/session/ThreadPriority.h"

#include <QOpenGLFunctions>
#include <QSurfaceFormat>

#include <vtkOpenGLState.h>

#include <future>

namespace adarpg::widgets {

VtkView::RenderThread::RenderThread(std::unique_ptr<QOffscreenSurface> surface) : surface_(std::move(surface)) {
  window_->SetMultiSamples(0);
  window_->AddRenderer(renderer_);
  interactor_->SetRenderWindow(window_);
  interactor_->SetInteractorStyle(style_);
  // The interactor must not render by itself: frames are drawn only by frame().
  interactor_->EnableRenderOff();
  renderer_->SetBackground(0.10, 0.11, 0.13);
  renderer_->SetBackground2(0.24, 0.26, 0.30);
  renderer_->GradientBackgroundOn();
  thread_ = std::thread([this] { loop(); });
}

void VtkView::RenderThread::post(Change c) {
  {
    std::lock_guard<std::mutex> lock(m_);
    changes_.push_back(std::move(c));
  }
  cv_.notify_one();
}

void VtkView::RenderThread::requestFrame(QSize size, QSize logical, double dpr, Delivery deliver) {
  {
    std::lock_guard<std::mutex> lock(m_);
    want_ = true;
    size_ = size;
    logical_ = logical;
    dpr_ = dpr;
    deliver_ = std::move(deliver);
  }
  cv_.notify_one();
}

QString VtkView::RenderThread::rendererName() {
  auto answer = std::make_shared<std::promise<QString>>();
  auto result = answer->get_future();
  post([this, answer](vtkRenderer*) {
    const auto* s = ctx_ ? reinterpret_cast<const char*>(ctx_->functions()->glGetString(GL_RENDERER)) : nullptr;
    answer->set_value(s ? QString::fromLatin1(s) : QString());
  });
  return result.get();
}

void VtkView::RenderThread::stop() {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (stopping_) return;
    stopping_ = true;
    changes_.clear();
  }
  cv_.notify_one();
  if (thread_.joinable()) thread_.join();
}

void VtkView::RenderThread::loop() {
  start();
  for (;;) {
    std::deque<Change> changes;
    bool want = false;
    QSize size, logical;
    double dpr = 1;
    Delivery deliver;
    {
      std::unique_lock<std::mutex> lock(m_);
      cv_.wait(lock, [this] { return stopping_ || want_ || !changes_.empty(); });
      if (stopping_) break;
      changes.swap(changes_);
      std::swap(want, want_);
      size = size_;
      logical = logical_;
      dpr = dpr_;
      deliver = deliver_;
    }
    for (auto& c : changes) c(renderer_);
    if (want && deliver) {
      const QImage image = frame(size, logical, dpr);
      deliver(image, ++drawn_);
    }
  }
  finish();
}

void VtkView::RenderThread::start() {
  // Before the context: its rasteriser threads (llvmpipe) inherit this thread's priority.
  yieldToGuiThread(kBackgroundNice);
  ctx_ = std::make_unique<QOpenGLContext>();
  ctx_->setFormat(QSurfaceFormat::defaultFormat());
  if (!ctx_->create() || !ctx_->makeCurrent(surface_.get())) {
    failed_ = true;
    ctx_.reset();
    return;
  }
  // The context stays current on this thread: changes may release GL resources too.
}

void VtkView::RenderThread::finish() {
  if (!ctx_) return;
  if (initialised_) window_->Finalize();
  fbo_.reset();
  ctx_->doneCurrent();
  ctx_.reset();
}

QImage VtkView::RenderThread::frame(QSize size, QSize logical, double dpr) {
  if (!ctx_ || size.isEmpty()) return {};
  if (!fbo_ || fbo_->size() != size) {
    fbo_ = std::make_unique<QOpenGLFramebufferObject>(size, QOpenGLFramebufferObject::CombinedDepthStencil);
    window_->SetSize(size.width(), size.height());
    interactor_->SetSize(logical.width(), logical.height());
  }
  fbo_->bind();
  if (!initialised_) {
    // As the Qt 6 <-> VTK bridge (docs/architecture.md) does in initializeGL, with our framebuffer bound.
    window_->SetOwnContext(false);
    window_->SetFrameBlitModeToBlitToCurrent();
    window_->InitializeFromCurrentContext();
    window_->SetSize(size.width(), size.height());
    interactor_->Initialize();
    interactor_->SetSize(logical.width(), logical.height());
    initialised_ = true;
  }
  // Qt's framebuffer calls (creating, binding, reading back) bypass VTK's cache of the GL
  // state; have it read the real state again, or its translucent passes draw into the
  // wrong framebuffer.
  vtkOpenGLState* state = window_->GetState();
  state->ResetFramebufferBindings();
  state->ResetGLViewportState();
  state->ResetGLScissorState();
  state->ResetGLBlendFuncState();
  state->ResetGLActiveTexture();
  window_->SetIsCurrent(true);
  window_->SetReadyForRendering(true);
  window_->Render();
  window_->SetReadyForRendering(false);
  ctx_->functions()->glFinish();
  QImage image = fbo_->toImage();
  // VTK leaves partial alpha where translucent surfaces are; on screen a GL view is opaque,
  // so the colour channels as drawn are the picture. (Every 32-bit format Qt reads a
  // framebuffer into keeps alpha in the fourth byte.)
  if (image.depth() == 32) {
    for (int y = 0; y < image.height(); ++y) {
      uchar* line = image.scanLine(y);
      for (int x = 0; x < image.width(); ++x) line[4 * x + 3] = 0xff;
    }
  }
  image.setDevicePixelRatio(dpr);
  return image;
}

} // namespace adarpg::widgets
