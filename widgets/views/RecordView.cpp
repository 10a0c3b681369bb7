#include "widgets/views/RecordView.h"

namespace adarpg::widgets {
namespace {

const QColor kMaskColour(0, 190, 255, 110);

QImage frameImage(const Frame& f) {
  const auto bytes = static_cast<std::size_t>(f.width) * f.height * 3;
  if (f.width <= 0 || f.height <= 0 || f.rgb.size() < bytes) return {};
  // copy(): the QImage outlives any one record's buffer.
  return QImage(f.rgb.data(), f.width, f.height, f.width * 3, QImage::Format_RGB888).copy();
}

QImage toOverlay(const Mask& m, int width, int height) {
  if (m.width != width || m.height != height || m.data.size() != static_cast<std::size_t>(width) * height) return {};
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

bool sameFrameImages(const Frame& a, const Frame& b) {
  return a.width == b.width && a.height == b.height && a.rgb == b.rgb && a.depth == b.depth;
}

bool sameMask(const Mask& a, const Mask& b) { return a.width == b.width && a.height == b.height && a.data == b.data; }

} // namespace

QColor maskOverlayColour() { return kMaskColour; }

SharedRecordView makeRecordView(const EpisodeRecord& record, const RecordView* previous) {
  return makeRecordView(std::make_shared<const EpisodeRecord>(record), previous);
}

SharedRecordView makeRecordView(std::shared_ptr<const EpisodeRecord> record, const RecordView* previous) {
  auto view = std::make_shared<RecordView>();
  if (!record) record = std::make_shared<const EpisodeRecord>();
  const Frame& f = record->frame;
  const EpisodeRecord* before = previous && previous->record ? previous->record.get() : nullptr;
  if (before && sameFrameImages(before->frame, f)) {
    view->rgb = previous->rgb;
    view->depth = previous->depth;
  } else {
    view->rgb = frameImage(f);
    if (!view->rgb.isNull()) view->depth = colourDepth(f.depth, f.width, f.height);
  }
  if (!view->rgb.isNull()) {
    if (before && !previous->rgb.isNull() && previous->rgb.size() == view->rgb.size() &&
        sameMask(before->mask, record->mask))
      view->maskOverlay = previous->maskOverlay;
    else
      view->maskOverlay = toOverlay(record->mask, view->rgb.width(), view->rgb.height());
  }
  view->record = std::move(record);
  return view;
}

} // namespace adarpg::widgets
