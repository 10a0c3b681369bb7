#include "CameraView.h"

#include <QPainter>

namespace adarpg::widgets {
namespace {

const QColor kMaskColour(0, 190, 255, 110);
const QColor kBoxColour(255, 214, 0);

QImage toImage(const Frame& f) {
  const auto bytes = static_cast<std::size_t>(f.width) * f.height * 3;
  if (f.width <= 0 || f.height <= 0 || f.rgb.size() < bytes) return {};
  // copy(): the record's buffer is not ours to keep.
  return QImage(f.rgb.data(), f.width, f.height, f.width * 3, QImage::Format_RGB888).copy();
}

QImage toOverlay(const Mask& m, int width, int height) {
  if (m.width != width || m.height != height || m.data.size() != static_cast<std::size_t>(width) * height)
    return {};
  QImage out(width, height, QImage::Format_ARGB32_Premultiplied);
  out.fill(Qt::transparent);
  const QRgb c = qPremultiply(kMaskColour.rgba());
  bool any = false;
  for (int v = 0; v < height; ++v) {
    auto* line = reinterpret_cast<QRgb*>(out.scanLine(v));
    const std::uint8_t* src = m.data.data() + static_cast<std::size_t>(v) * width;
    for (int u = 0; u < width; ++u)
      if (src[u]) {
        line[u] = c;
        any = true;
      }
  }
  return any ? out : QImage();
}

} // namespace

CameraView::CameraView(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("cameraView"));
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  setAutoFillBackground(false);
}

void CameraView::clear() {
  image_ = {};
  maskOverlay_ = {};
  boxes_.clear();
  update();
}

void CameraView::showRecord(const EpisodeRecord& r) {
  image_ = toImage(r.frame);
  maskOverlay_ = image_.isNull() ? QImage() : toOverlay(r.mask, image_.width(), image_.height());
  boxes_ = image_.isNull() ? std::vector<Box>{} : r.boxes;
  update();
}

QString CameraView::boxLabel(int i) const {
  if (i < 0 || i >= boxCount()) return {};
  const Box& b = boxes_[static_cast<std::size_t>(i)];
  return QStringLiteral("%1 %2").arg(QString::fromStdString(b.phrase)).arg(b.score, 0, 'f', 2);
}

QRectF CameraView::imageRect() const {
  if (image_.isNull()) return {};
  const QSizeF s = QSizeF(image_.size()).scaled(QSizeF(size()), Qt::KeepAspectRatio);
  return {QPointF((width() - s.width()) / 2, (height() - s.height()) / 2), s};
}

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
  p.setRenderHint(QPainter::SmoothPixmapTransform);
  p.drawImage(target, image_);
  if (!maskOverlay_.isNull()) p.drawImage(target, maskOverlay_);

  const double sx = target.width() / image_.width(), sy = target.height() / image_.height();
  p.setRenderHint(QPainter::Antialiasing);
  const QFontMetrics fm(font());
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const Box& b = boxes_[i];
    const QRectF r(target.left() + b.x0 * sx, target.top() + b.y0 * sy, (b.x1 - b.x0) * sx, (b.y1 - b.y0) * sy);
    // The first box is the one the episode segments; the others are drawn fainter.
    QColor c = kBoxColour;
    if (i > 0) c.setAlpha(140);
    p.setPen(QPen(c, i == 0 ? 2.0 : 1.0));
    p.setBrush(Qt::NoBrush);
    p.drawRect(r);

    const QString label = boxLabel(static_cast<int>(i));
    const QRectF tag(r.left(), std::max(target.top(), r.top() - fm.height() - 4),
                     fm.horizontalAdvance(label) + 8, fm.height() + 4);
    p.fillRect(tag, c);
    p.setPen(Qt::black);
    p.drawText(tag, Qt::AlignCenter, label);
  }
}

} // namespace adarpg::widgets
