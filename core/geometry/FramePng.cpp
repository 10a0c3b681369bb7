#include "core/geometry/FramePng.h"
#include "core/common/Error.h"

#include <QBuffer>
#include <QImage>
#include <QImageReader>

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

std::string decodePng(const QByteArray& bytes, QImage* image, int expectedWidth, int expectedHeight) {
  QBuffer buffer;
  buffer.setData(bytes);
  buffer.open(QIODevice::ReadOnly);
  QImageReader reader(&buffer, "PNG");
  const QSize size = reader.size(); // from the header alone
  if (!size.isValid()) return "is not a PNG image";
  const std::string claimed = std::to_string(size.width()) + "x" + std::to_string(size.height());
  if (size.width() > kMaxImageSide || size.height() > kMaxImageSide)
    return "is " + claimed + ", over the " + std::to_string(kMaxImageSide) + " pixel limit a side";
  if (expectedWidth > 0 && expectedHeight > 0 && (size.width() != expectedWidth || size.height() != expectedHeight))
    return "is " + claimed + ", the image " + std::to_string(expectedWidth) + "x" + std::to_string(expectedHeight);
  if (!reader.read(image)) return "is not a PNG image";
  return {};
}

} // namespace adarpg
