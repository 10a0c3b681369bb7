#include "core/geometry/FramePng.h"
#include "core/common/Error.h"

#include <QBuffer>
#include <QImage>

namespace adarpg {

std::string framePng(const Frame& f, const std::string& stage) {
  if (f.width <= 0 || f.height <= 0 || f.rgb.size() != std::size_t(f.width) * f.height * 3)
    throw Error(stage, "the camera frame has no colour image of its size");
  const QImage img(f.rgb.data(), f.width, f.height, f.width * 3, QImage::Format_RGB888);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!img.save(&buffer, "PNG")) throw Error(stage, "cannot encode the camera image as PNG");
  return bytes.toStdString();
}

} // namespace adarpg
