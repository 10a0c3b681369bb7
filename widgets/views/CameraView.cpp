#include "widgets/views/CameraView.h"

#include "core/geometry/BoxSuppression.h"

#include <QAction>
#include <QContextMenuEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace adarpg::widgets {
namespace {

const QColor kBoxColour(255, 214, 0);
constexpr double kMinZoom = 1.0, kMaxZoom = 16.0;
constexpr double kMinBoxPixels = 3.0; // smaller drags are clicks, not boxes
constexpr int kFaintAlpha = 110;      // the proposals that are not the chosen box

} // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAutoFillBackground(false);
  showAll_ = new QAction(this);
  showAll_->setObjectName(QStringLiteral("actionShowAllBoxes"));
  showAll_->setCheckable(true);
  connect(showAll_, &QAction::toggled, this, qOverload<>(&QWidget::update));
  addAction(showAll_);
  retranslate();
}

void CameraView::retranslate() {
  showAll_->setText(tr("Show all proposal boxes"));
  showAll_->setToolTip(tr("Draw every box the grounder proposed, not only the chosen one and those that do not "
                          "overlap it (IoU above %1)")
                           .arg(kProposalIou));
}

void CameraView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void CameraView::clear() {
  image_ = {};
  depth_ = {};
  record_.reset();
  maskOverlay_ = {};
  boxes_.clear();
  update();
}

void CameraView::showRecord(const EpisodeRecord& r) { showView(*makeRecordView(r)); }

void CameraView::showView(const RecordView& view) {
  const QSize before = image_.size();
  // Reference counts only: the images were converted where the view was made.
  image_ = view.rgb;
  if (image_.size() != before) resetView();
  record_ = view.record;
  depth_ = image_.isNull() ? DepthColouring{} : view.depth;
  maskOverlay_ = image_.isNull() ? QImage() : view.maskOverlay;
  boxes_ = image_.isNull() || !record_ ? std::vector<Box>{} : record_->boxes;
  update();
}

QColor CameraView::maskColour() { return maskOverlayColour(); }

void CameraView::setChannel(Channel channel) {
  if (channel == channel_) return;
  channel_ = channel;
  update();
  Q_EMIT channelChanged(channel);
}

float CameraView::depthAt(const QPointF& pixel) const {
  const int u = static_cast<int>(std::floor(pixel.x())), v = static_cast<int>(std::floor(pixel.y()));
  if (depth_.image.isNull() || !record_ || u < 0 || v < 0 || u >= depth_.image.width() || v >= depth_.image.height())
    return std::numeric_limits<float>::quiet_NaN();
  const float d = record_->frame.depth[static_cast<std::size_t>(v) * depth_.image.width() + u];
  return DepthColouring::isValid(d) ? d : std::numeric_limits<float>::quiet_NaN();
}

QString CameraView::boxLabel(int i) const {
  if (i < 0 || i >= boxCount()) return {};
  const Box& b = boxes_[static_cast<std::size_t>(i)];
  return QStringLiteral("%1 %2").arg(QString::fromStdString(b.phrase)).arg(b.score, 0, 'f', 2);
}

QRectF CameraView::fittedRect() const {
  if (image_.isNull()) return {};
  const QSizeF s = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return {QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s};
}

QRectF CameraView::imageRect() const {
  const QRectF fit = fittedRect();
  if (fit.isEmpty()) return fit;
  const QPointF c = fit.center() + pan_;
  const QSizeF s = fit.size() * zoom_;
  return {c - QPointF(s.width() / 2, s.height() / 2), s};
}

QPointF CameraView::toImage(const QPointF& p) const {
  const QRectF r = imageRect();
  if (r.isEmpty()) return {};
  return {(p.x() - r.left()) * image_.width() / r.width(), (p.y() - r.top()) * image_.height() / r.height()};
}

void CameraView::setZoom(double zoom, const QPointF& about) {
  const QRectF before = imageRect();
  zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  if (before.isEmpty() || zoom == zoom_) return;
  // Keep the image point under `about` where it is.
  const QPointF rel((about.x() - before.left()) / before.width(), (about.y() - before.top()) / before.height());
  zoom_ = zoom;
  const QRectF after = imageRect();
  pan_ += about - QPointF(after.left() + rel.x() * after.width(), after.top() + rel.y() * after.height());
  if (zoom_ == kMinZoom) pan_ = {};
  update();
}

void CameraView::resetView() {
  zoom_ = 1.0;
  pan_ = {};
  update();
}

void CameraView::wheelEvent(QWheelEvent* e) {
  if (image_.isNull()) return e->ignore();
  // One notch (120) zooms by 1.25.
  setZoom(zoom_ * std::pow(1.25, e->angleDelta().y() / 120.0), e->position());
  e->accept();
}

void CameraView::mousePressEvent(QMouseEvent* e) {
  if (image_.isNull()) return e->ignore();
  dragStart_ = dragNow_ = e->position();
  if (e->button() == Qt::LeftButton)
    drag_ = Drag::Box;
  else if (e->button() == Qt::RightButton || e->button() == Qt::MiddleButton)
    drag_ = Drag::Pan;
  e->accept();
}

void CameraView::popUpMenu(const QPoint& globalPos) {
  QMenu menu(this);
  menu.addActions(actions());
  menu.exec(globalPos);
}

void CameraView::contextMenuEvent(QContextMenuEvent* e) {
  // A right-button drag pans: the mouse's menu opens on a release without a drag instead.
  if (e->reason() == QContextMenuEvent::Keyboard) popUpMenu(e->globalPos());
  e->accept();
}

void CameraView::mouseMoveEvent(QMouseEvent* e) {
  if (drag_ == Drag::Pan) pan_ += e->position() - dragNow_;
  dragNow_ = e->position();
  if (drag_ != Drag::None) update();
}

void CameraView::mouseReleaseEvent(QMouseEvent* e) {
  const Drag was = drag_;
  drag_ = Drag::None;
  dragNow_ = e->position();
  update();
  if (was == Drag::Pan && e->button() == Qt::RightButton && (dragNow_ - dragStart_).manhattanLength() < kMinBoxPixels)
    return popUpMenu(e->globalPosition().toPoint());
  if (was != Drag::Box || image_.isNull()) return;
  const QPointF a = toImage(dragStart_), b = toImage(dragNow_);
  Box box;
  box.x0 = std::clamp(std::min(a.x(), b.x()), 0.0, double(image_.width()));
  box.x1 = std::clamp(std::max(a.x(), b.x()), 0.0, double(image_.width()));
  box.y0 = std::clamp(std::min(a.y(), b.y()), 0.0, double(image_.height()));
  box.y1 = std::clamp(std::max(a.y(), b.y()), 0.0, double(image_.height()));
  box.score = 1.0;
  box.phrase = "operator";
  if (box.x1 - box.x0 >= kMinBoxPixels && box.y1 - box.y0 >= kMinBoxPixels) Q_EMIT boxDrawn(box);
}

void CameraView::mouseDoubleClickEvent(QMouseEvent*) { resetView(); }

void CameraView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().color(QPalette::Dark));
  if (image_.isNull()) {
    p.setPen(palette().color(QPalette::BrightText));
    p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
               tr("No camera image yet.\nStart a new episode and step through the capture stage."));
    return;
  }
  const QRectF target = imageRect();
  p.setClipRect(rect());
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  const bool depth = channel_ == Channel::Depth;
  if (depth && !depth_.image.isNull()) {
    // Depth pixels are measurements: no smoothing between them (nor across the checkerboard).
    p.setRenderHint(QPainter::SmoothPixmapTransform, false);
    p.drawImage(target, depth_.image);
    p.setRenderHint(QPainter::SmoothPixmapTransform);
  } else {
    p.drawImage(target, image_);
  }
  if (!maskOverlay_.isNull()) p.drawImage(target, maskOverlay_);

  drawBoxes(p, target);
  if (depth) drawDepthScale(p);
  if (drag_ == Drag::Box) {
    p.setPen(QPen(Qt::white, 1.5, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(dragStart_, dragNow_).normalized());
  }
}

void CameraView::drawDepthScale(QPainter& p) const {
  // The scale stands at the right edge of the view, outside the zoom: near at the bottom.
  p.setRenderHint(QPainter::Antialiasing, false);
  const QFontMetrics fm(font());
  if (depth_.image.isNull() || depth_.valid == 0) {
    const QString text = tr("No depth in this frame");
    const QRect tag(8, 8, fm.horizontalAdvance(text) + 12, fm.height() + 6);
    p.fillRect(tag, QColor(0, 0, 0, 170));
    p.setPen(Qt::white);
    p.drawText(tag, Qt::AlignCenter, text);
    return;
  }
  const QString farText = tr("%1 m").arg(depth_.farM, 0, 'f', 2), nearText = tr("%1 m").arg(depth_.nearM, 0, 'f', 2);
  const QString missingText = tr("no depth");
  const int textW = std::max(
      {fm.horizontalAdvance(farText), fm.horizontalAdvance(nearText), fm.horizontalAdvance(missingText)});
  const int barW = 14, barH = std::max(40, std::min(height() - 3 * fm.height() - 40, 240));
  const QRect panel(width() - barW - textW - 26, 10, barW + textW + 18, barH + 2 * fm.height() + 22);
  p.fillRect(panel, QColor(0, 0, 0, 170));
  const QRect bar(panel.left() + 6, panel.top() + fm.height() / 2 + 6, barW, barH);
  p.drawImage(bar, DepthColouring::scaleBar(barW, barH));
  p.setPen(Qt::white);
  p.drawText(QPoint(bar.right() + 6, bar.top() + fm.ascent() / 2), farText);
  p.drawText(QPoint(bar.right() + 6, bar.bottom() + fm.ascent() / 2), nearText);
  // The swatch of pixels without a reading, drawn as they are drawn in the image.
  const QRect swatch(bar.left(), bar.bottom() + fm.height() / 2 + 6, barW, fm.height());
  for (int y = 0; y < swatch.height(); y += DepthColouring::kMissingTile)
    for (int x = 0; x < swatch.width(); x += DepthColouring::kMissingTile)
      p.fillRect(QRect(swatch.left() + x, swatch.top() + y, std::min(DepthColouring::kMissingTile, swatch.width() - x),
                       std::min(DepthColouring::kMissingTile, swatch.height() - y)),
                 ((x + y) / DepthColouring::kMissingTile) & 1 ? DepthColouring::missingLight()
                                                              : DepthColouring::missingDark());
  p.drawText(QPoint(swatch.right() + 6, swatch.top() + fm.ascent()), missingText);
}

std::vector<CameraView::DrawnBox> CameraView::drawnBoxes() const {
  std::vector<DrawnBox> out;
  const bool all = showAll_->isChecked();
  std::vector<std::size_t> shown;
  if (all)
    for (std::size_t i = 0; i < boxes_.size(); ++i) shown.push_back(i);
  else
    shown = suppressOverlappingBoxes(boxes_, kProposalIou);
  for (std::size_t i : shown) {
    DrawnBox d;
    d.index = static_cast<int>(i);
    d.chosen = i == 0;
    d.labelled = d.chosen || all;
    QColor c = kBoxColour;
    if (!d.chosen) c.setAlpha(kFaintAlpha);
    d.pen = QPen(c, d.chosen ? 2.5 : 1.0, d.chosen ? Qt::SolidLine : Qt::DashLine);
    out.push_back(d);
  }
  return out;
}

void CameraView::drawBoxes(QPainter& p, const QRectF& target) const {
  const double sx = target.width() / image_.width(), sy = target.height() / image_.height();
  const QFontMetrics fm(font());
  // Drawn back to front: the chosen box and its label over the faint ones.
  const std::vector<DrawnBox> drawn = drawnBoxes();
  for (auto it = drawn.rbegin(); it != drawn.rend(); ++it) {
    const Box& b = boxes_[static_cast<std::size_t>(it->index)];
    const QRectF r(target.left() + b.x0 * sx, target.top() + b.y0 * sy, (b.x1 - b.x0) * sx, (b.y1 - b.y0) * sy);
    p.setRenderHint(QPainter::Antialiasing, !it->chosen); // the chosen outline in whole, solid pixels
    p.setPen(it->pen);
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);
    if (!it->labelled) continue;
    const QString label = boxLabel(it->index);
    const QRectF tag(r.left(), std::max(target.top(), r.top() - fm.height() - 4), fm.horizontalAdvance(label) + 8,
                     fm.height() + 4);
    p.fillRect(tag, it->pen.color());
    p.setPen(Qt::black);
    p.drawText(tag, Qt::AlignCenter, label);
  }
}

} // namespace adarpg::widgets
