#include "widgets/views/VtkView.h"

#include "widgets/views/VtkRenderThread.h"

#include <QEvent>
#include <QGuiApplication>
#include <QLabel>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QPainter>
#include <QPointer>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <future>

namespace adarpg::widgets {

void VtkView::setDefaultSurfaceFormat() {
  QSurfaceFormat f;
  f.setRenderableType(QSurfaceFormat::OpenGL);
  f.setVersion(3, 2);
  f.setProfile(QSurfaceFormat::CoreProfile);
  f.setDepthBufferSize(24);
  f.setStencilBufferSize(8);
  QSurfaceFormat::setDefaultFormat(f);
}

QString VtkView::glUnavailableReason() {
  static const QString reason = [] {
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))
      return tr("3D views need OpenGL 3.2, which the \"%1\" window-system platform does not provide.").arg(platform);
    QOpenGLContext ctx;
    ctx.setFormat(QSurfaceFormat::defaultFormat());
    if (!ctx.create()) return tr("No OpenGL context could be created on this display.");
    QOffscreenSurface surface;
    surface.setFormat(ctx.format());
    surface.create();
    if (!surface.isValid() || !ctx.makeCurrent(&surface))
      return tr("The OpenGL context could not be made current on this display.");
    const auto v = ctx.format().version();
    ctx.doneCurrent();
    if (v < qMakePair(3, 2))
      return tr("OpenGL %1.%2 was found; 3D views need 3.2 or later.").arg(v.first).arg(v.second);
    return QString();
  }();
  return reason;
}

VtkView::VtkView(QWidget* parent) : QWidget(parent) {
  reason_ = glUnavailableReason();
  throttle_ = new QTimer(this);
  throttle_->setSingleShot(true);
  connect(throttle_, &QTimer::timeout, this, &VtkView::render);
  sinceFrame_.start();
  if (reason_.isEmpty()) {
    auto surface = std::make_unique<QOffscreenSurface>();
    surface->setFormat(QSurfaceFormat::defaultFormat());
    surface->create();
    thread_ = std::make_shared<RenderThread>(std::move(surface));
    hasGl_ = true;
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent); // the frame covers the whole view
    setMinimumSize(64, 48);
  } else {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    placeholder_ = new QLabel(this);
    placeholder_->setObjectName(QStringLiteral("glPlaceholder"));
    placeholder_->setAlignment(Qt::AlignCenter);
    placeholder_->setWordWrap(true);
    placeholder_->setFrameShape(QFrame::StyledPanel);
    placeholder_->setText(placeholderText());
    layout->addWidget(placeholder_);
  }
}

VtkView::~VtkView() { shutdown(); }

void VtkView::shutdown() {
  if (thread_) thread_->stop();
}

QString VtkView::placeholderText() const {
  if (hasGl_) return QString();
  return tr("3D view unavailable: %1").arg(reason_);
}

void VtkView::change(std::function<void(vtkRenderer*)> c) {
  if (thread_) thread_->post(std::move(c));
}

void VtkView::setMaxFrameRate(double hz) { minFrameMs_ = hz > 0 ? int(1000.0 / hz) : 0; }

void VtkView::render() {
  if (!thread_) return;
  // A hidden view (a closed dock, a tab behind another) draws when it is shown again.
  if (!isVisible()) {
    dirty_ = true;
    return;
  }
  // Changes that arrive faster than the frame rate are drawn together in the next frame.
  const qint64 since = sinceFrame_.elapsed();
  if (since < minFrameMs_) {
    if (!throttle_->isActive()) throttle_->start(int(minFrameMs_ - since));
    return;
  }
  requestFrame();
}

void VtkView::requestFrame() {
  dirty_ = false;
  sinceFrame_.restart();
  const double dpr = devicePixelRatioF();
  QPointer<VtkView> self(this);
  thread_->requestFrame(size() * dpr, size(), dpr, [self](const QImage& image, quint64 number) {
    // From the render thread: shown by the GUI thread, unless the view has gone meanwhile.
    QMetaObject::invokeMethod(
        self.data(),
        [self, image, number] {
          if (self) self->showFrame(image, number);
        },
        Qt::QueuedConnection);
  });
}

void VtkView::showFrame(const QImage& image, quint64 number) {
  // A frame delivered late (queued while a newer one was drawn for renderNow()) is older
  // than what is shown: never go back to it.
  if (image.isNull() || number <= shownNumber_) return;
  shownNumber_ = number;
  frame_ = image;
  ++frames_;
  update();
  Q_EMIT frameShown();
}

bool VtkView::renderNow() {
  if (!thread_ || thread_->failed()) return false;
  auto done = std::make_shared<std::promise<std::pair<QImage, quint64>>>();
  auto result = done->get_future();
  dirty_ = false;
  sinceFrame_.restart();
  const double dpr = devicePixelRatioF();
  thread_->requestFrame(size() * dpr, size(), dpr, [done](const QImage& image, quint64 number) {
    done->set_value({image, number});
  });
  const auto [image, number] = result.get();
  showFrame(image, number);
  return !image.isNull();
}

QString VtkView::glRendererName() { return thread_ ? thread_->rendererName() : QString(); }

void VtkView::setClickHandler(std::function<void(vtkRenderer*, int, int)> handler) {
  clickHandler_ = std::move(handler);
}

void VtkView::paintEvent(QPaintEvent*) {
  if (!hasGl_) return;
  QPainter p(this);
  if (frame_.isNull()) {
    p.fillRect(rect(), QColor(26, 28, 33));
    return;
  }
  p.drawImage(rect(), frame_);
}

void VtkView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  render();
}

void VtkView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  if (dirty_ || frame_.isNull()) render();
}

void VtkView::interact(int vtkEvent, QPointF pos, Qt::KeyboardModifiers mods) {
  if (!thread_) return;
  const double dpr = devicePixelRatioF();
  const int x = int(pos.x() * dpr), y = int(pos.y() * dpr);
  const int ctrl = mods & Qt::ControlModifier ? 1 : 0, shift = mods & Qt::ShiftModifier ? 1 : 0;
  auto* interactor = thread_->interactor();
  thread_->post([interactor, vtkEvent, x, y, ctrl, shift](vtkRenderer*) {
    interactor->SetEventInformationFlipY(x, y, ctrl, shift);
    interactor->InvokeEvent(static_cast<unsigned long>(vtkEvent));
  });
  requestFrame(); // the operator's own motion is drawn at once, not throttled
}

void VtkView::mousePressEvent(QMouseEvent* e) {
  pressAt_ = e->position().toPoint();
  interact(e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonPressEvent
           : e->button() == Qt::RightButton ? vtkCommand::RightButtonPressEvent
                                            : vtkCommand::MiddleButtonPressEvent,
           e->position(), e->modifiers());
}

void VtkView::mouseReleaseEvent(QMouseEvent* e) {
  interact(e->button() == Qt::LeftButton    ? vtkCommand::LeftButtonReleaseEvent
           : e->button() == Qt::RightButton ? vtkCommand::RightButtonReleaseEvent
                                            : vtkCommand::MiddleButtonReleaseEvent,
           e->position(), e->modifiers());
  // A click that did not drag picks instead of orbiting.
  if (e->button() == Qt::LeftButton && clickHandler_ && thread_ &&
      (e->position().toPoint() - pressAt_).manhattanLength() <= 3) {
    const double dpr = devicePixelRatioF();
    const int x = int(e->position().x() * dpr), y = int((height() - e->position().y()) * dpr);
    thread_->post([handler = clickHandler_, x, y](vtkRenderer* r) { handler(r, x, y); });
    requestFrame();
  }
}

void VtkView::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() != Qt::NoButton) interact(vtkCommand::MouseMoveEvent, e->position(), e->modifiers());
}

void VtkView::wheelEvent(QWheelEvent* e) {
  interact(e->angleDelta().y() > 0 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent,
           e->position(), e->modifiers());
}

void VtkView::keyPressEvent(QKeyEvent* e) {
  // 'r' resets the camera as in every VTK view; other keys belong to the application.
  if (e->key() == Qt::Key_R && thread_) {
    change([](vtkRenderer* r) { r->ResetCamera(); });
    requestFrame();
    return;
  }
  QWidget::keyPressEvent(e);
}

void VtkView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange && placeholder_) {
    // The cached reason was translated when first asked; the frame of the sentence follows.
    placeholder_->setText(placeholderText());
  }
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
