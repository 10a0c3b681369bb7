#include "sim/physics/TextureFile.h"
#include "core/common/Error.h"
#include "core/common/FileRead.h"
#include "sim/physics/FileCache.h"

#include <QBuffer>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>

#include <cstring>

namespace adarpg::sim {
namespace {

std::shared_ptr<const MeshTexture> read(const std::string& path) {
  const QByteArray bytes = QByteArray::fromStdString(
      readRegularFile(path, kMaxTextureFileBytes, "a texture image", "object"));
  QBuffer buffer;
  buffer.setData(bytes);
  buffer.open(QIODevice::ReadOnly);
  QImageReader reader(&buffer);
  reader.setDecideFormatFromContent(true);
  const QByteArray format = reader.format();
  if (format != "png" && format != "jpeg")
    throw Error("object", path + ": not a PNG or JPEG image" +
                              (format.isEmpty() ? std::string() : " (it reads as " + format.toStdString() + ")"));
  const QSize size = reader.size();
  if (!size.isValid() || size.isEmpty()) throw Error("object", path + ": the image header gives no size");
  if (std::int64_t(size.width()) * size.height() > kMaxTexturePixels)
    throw Error("object", path + ": the image is " + std::to_string(size.width()) + " x " +
                              std::to_string(size.height()) + " pixels, over the limit of " +
                              std::to_string(kMaxTexturePixels) + " for a texture");
  QImage image;
  if (!reader.read(&image) || image.isNull())
    throw Error("object", path + ": not a readable image (" + reader.errorString().toStdString() + ")");
  image = image.convertToFormat(QImage::Format_RGB888);
  auto texture = std::make_shared<MeshTexture>();
  texture->source = path;
  texture->width = image.width();
  texture->height = image.height();
  const std::size_t row = std::size_t(image.width()) * 3;
  texture->rgb.resize(row * std::size_t(image.height()));
  for (int y = 0; y < image.height(); ++y) // an image's first row is its top, a texture's its bottom
    std::memcpy(texture->rgb.data() + row * std::size_t(image.height() - 1 - y), image.constScanLine(y), row);
  return texture;
}

} // namespace

std::shared_ptr<const MeshTexture> loadTexture(const std::string& path) {
  if (!pathExists(path)) throw Error("object", path + ": no such texture image");
  static FileCache<MeshTexture> cache;
  const std::string absolute = QFileInfo(QString::fromStdString(path)).absoluteFilePath().toStdString();
  return cache.get(path, {}, [&] { return read(absolute); });
}

} // namespace adarpg::sim
