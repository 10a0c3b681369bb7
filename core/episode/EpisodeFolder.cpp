#include "core/episode/EpisodeFolder.h"
#include "core/common/FileRead.h"
#include "core/common/AtomicFolder.h"
#include "core/common/Error.h"
#include "core/episode/EpisodeJson.h"
#include "core/geometry/FramePng.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QSaveFile>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace adarpg {
namespace {

void saveBytes(const QString& path, const QByteArray& bytes) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
    throw Error("record", "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

void saveImage(const QString& path, const QImage& img) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG") || !f.commit())
    throw Error("record", "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

bool hasImage(const Frame& f) { return f.width > 0 && f.rgb.size() == std::size_t(f.width) * f.height * 3; }

QImage rgbImage(const Frame& f) {
  return QImage(f.rgb.data(), f.width, f.height, f.width * 3, QImage::Format_RGB888).copy();
}

QImage depthImage(const Frame& f) {
  QImage depth(f.width, f.height, QImage::Format_Grayscale16);
  for (int v = 0; v < f.height; ++v) {
    auto* row = reinterpret_cast<quint16*>(depth.scanLine(v));
    for (int u = 0; u < f.width; ++u) {
      const float d = std::size_t(v) * f.width + u < f.depth.size() ? f.depth[std::size_t(v) * f.width + u] : NAN;
      row[u] = std::isfinite(d) ? quint16(std::min(65535.0f, d * 1000.0f)) : 0;
    }
  }
  return depth;
}

QImage maskImage(const Mask& m) {
  QImage img(m.width, m.height, QImage::Format_Grayscale8);
  for (int v = 0; v < m.height; ++v)
    for (int u = 0; u < m.width; ++u) img.scanLine(v)[u] = m.data[std::size_t(v) * m.width + u] ? 255 : 0;
  return img;
}

std::string plyText(const PartCloud& c, const std::vector<float>& scores) {
  std::ostringstream ply;
  ply << "ply\nformat ascii 1.0\n";
  if (c.viewpoint)
    ply << "comment viewpoint " << c.viewpoint->x() << ' ' << c.viewpoint->y() << ' ' << c.viewpoint->z() << '\n';
  ply << "element vertex " << c.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\nproperty float score\nend_header\n";
  for (std::size_t i = 0; i < c.size(); ++i) {
    const auto& p = c.points[i];
    const auto& n = c.normals[i];
    ply << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z() << ' '
        << (i < scores.size() ? scores[i] : 0.0f) << '\n';
  }
  return ply.str();
}

/// Reads what plyText() wrote; throws naming the file when it is not that.
void readPly(const QString& path, PartCloud& cloud, std::vector<float>& scores) {
  if (!pathExists(path.toStdString())) return; // a record without a part cloud
  std::istringstream in(readRegularFile(path.toStdString(), kMaxCloudFileBytes, "a part cloud", "record"));
  std::string line;
  std::size_t n = 0;
  bool header = false;
  std::optional<Eigen::Vector3f> viewpoint;
  while (std::getline(in, line)) {
    if (line.rfind("element vertex ", 0) == 0) {
      bool ok = false;
      const qulonglong count = QByteArray::fromStdString(line.substr(15)).trimmed().toULongLong(&ok);
      if (!ok)
        throw Error("record",
                    path.toStdString() + ": the vertex count '" + line.substr(15) + "' is not a number of points");
      n = std::size_t(count);
    }
    if (line.rfind("comment viewpoint ", 0) == 0) {
      std::istringstream v(line.substr(18));
      Eigen::Vector3f e;
      if (v >> e.x() >> e.y() >> e.z() && e.allFinite()) viewpoint = e;
    }
    if (line == "end_header") {
      header = true;
      break;
    }
  }
  if (!header) throw Error("record", path.toStdString() + " is not an ASCII PLY file");
  cloud = {};
  cloud.viewpoint = viewpoint;
  scores.clear();
  for (std::size_t i = 0; i < n; ++i) {
    float v[7];
    for (float& x : v)
      if (!(in >> x)) throw Error("record", path.toStdString() + " ends before its " + std::to_string(n) + " points");
    cloud.points.emplace_back(v[0], v[1], v[2]);
    cloud.normals.emplace_back(v[3], v[4], v[5]);
    scores.push_back(v[6]);
  }
}

QString numbered(int i) { return QString("%1").arg(i, 2, 10, QChar('0')); }

void writeContents(const EpisodeRecord& r, const QDir& dir) {
  saveBytes(dir.filePath("manifest.json"), QByteArray::fromStdString(episodeJson(r, 2) + "\n"));
  saveBytes(dir.filePath("policy.py"), QByteArray::fromStdString(r.code.code));
  if (hasImage(r.frame)) {
    saveImage(dir.filePath("rgb.png"), rgbImage(r.frame));
    saveImage(dir.filePath("depth.png"), depthImage(r.frame));
    saveImage(dir.filePath("overlay.png"), overlayImage(r.frame, r.boxes, r.mask));
  }
  if (r.mask.width > 0) saveImage(dir.filePath("mask.png"), maskImage(r.mask));
  if (r.cloud.size() > 0)
    saveBytes(dir.filePath("part_cloud.ply"), QByteArray::fromStdString(plyText(r.cloud, r.scores)));
  if (!r.exchanges.empty()) {
    dir.mkpath("texts");
    for (std::size_t i = 0; i < r.exchanges.size(); ++i) {
      const auto& x = r.exchanges[i];
      const QString base = "texts/" + numbered(int(i) + 1) + "_" + QString::fromStdString(x.stage);
      saveBytes(dir.filePath(base + "_sent.txt"), QByteArray::fromStdString(x.sent));
      saveBytes(dir.filePath(base + "_received.txt"), QByteArray::fromStdString(x.received));
    }
  }
  if (!r.partGroundings.empty()) {
    dir.mkpath("parts");
    for (std::size_t i = 0; i < r.partGroundings.size(); ++i) {
      const auto& g = r.partGroundings[i];
      const QString base = "parts/" + numbered(int(i) + 1) + "_";
      if (hasImage(g.frame)) {
        saveImage(dir.filePath(base + "rgb.png"), rgbImage(g.frame));
        saveImage(dir.filePath(base + "overlay.png"), overlayImage(g.frame, g.boxes, g.mask));
      }
      if (g.mask.width > 0) saveImage(dir.filePath(base + "mask.png"), maskImage(g.mask));
      if (g.cloud.size() > 0)
        saveBytes(dir.filePath(base + "cloud.ply"), QByteArray::fromStdString(plyText(g.cloud, g.scores)));
    }
  }
}

/// An existing folder is replaced only when it is empty or is itself a record.
} // namespace

QImage overlayImage(const Frame& f, const std::vector<Box>& boxes, const Mask& mask) {
  if (!hasImage(f)) return {};
  QImage img = rgbImage(f).convertToFormat(QImage::Format_RGB32);
  const bool maskFits = mask.width == f.width && mask.height == f.height;
  for (int v = 0; maskFits && v < f.height; ++v) {
    auto* row = reinterpret_cast<QRgb*>(img.scanLine(v));
    for (int u = 0; u < f.width; ++u)
      if (mask.data[std::size_t(v) * f.width + u]) // half-tint toward magenta
        row[u] = qRgb((qRed(row[u]) + 255) / 2, qGreen(row[u]) / 2, (qBlue(row[u]) + 255) / 2);
  }
  // Outlines drawn pixel by pixel: a QPainter would need a GUI application for nothing here.
  for (std::size_t i = boxes.size(); i-- > 0;) {
    const Box& b = boxes[i];
    const QRgb colour = i == 0 ? qRgb(0, 255, 0) : qRgb(255, 200, 0);
    const int t = i == 0 ? 3 : 1;
    const int x0 = std::clamp(int(std::floor(b.x0)), 0, f.width - 1),
              x1 = std::clamp(int(std::ceil(b.x1)) - 1, 0, f.width - 1);
    const int y0 = std::clamp(int(std::floor(b.y0)), 0, f.height - 1),
              y1 = std::clamp(int(std::ceil(b.y1)) - 1, 0, f.height - 1);
    for (int v = y0; v <= y1; ++v)
      for (int u = x0; u <= x1; ++u)
        if (u < x0 + t || u > x1 - t || v < y0 + t || v > y1 - t) img.setPixel(u, v, colour);
  }
  return img;
}

void writeEpisodeFolder(const EpisodeRecord& r, const std::string& dirPath) {
  replaceFolder(dirPath,
                {"manifest.json", "policy.py", "rgb.png", "depth.png", "overlay.png", "mask.png", "part_cloud.ply",
                 "texts", "parts"},
                "record", [&](const QDir& dir) { writeContents(r, dir); });
}

EpisodeRecord readEpisodeFolder(const std::string& dirPath) {
  const QDir dir(QString::fromStdString(dirPath));
  if (!dir.exists()) throw Error("record", "no record folder " + dirPath);
  const QString manifestPath = dir.filePath("manifest.json");
  EpisodeRecord r = episodeFromJson(
      readRegularFile(manifestPath.toStdString(), kMaxJsonFileBytes, "a record manifest", "record"),
      manifestPath.toStdString());
  // An image the record does not have (an episode that ended before capture) is absent; one
  // that is there but does not decode is a damaged record, not an empty frame.
  const auto loadIfPresent = [&](const char* name, QImage& img) {
    const std::string path = dir.filePath(name).toStdString();
    if (!pathExists(path)) return false;
    const std::string bytes = readRegularFile(path, kMaxImageFileBytes, "a PNG image", "record");
    if (const std::string why = decodePng(QByteArray::fromStdString(bytes), &img); !why.empty())
      throw Error("record", path + " is not a readable PNG image: it " + why);
    return true;
  };
  QImage rgb;
  if (loadIfPresent("rgb.png", rgb)) {
    rgb = rgb.convertToFormat(QImage::Format_RGB888);
    r.frame.width = r.frame.K.width = rgb.width();
    r.frame.height = r.frame.K.height = rgb.height();
    r.frame.rgb.resize(std::size_t(rgb.width()) * rgb.height() * 3);
    for (int v = 0; v < rgb.height(); ++v)
      std::copy_n(rgb.constScanLine(v), rgb.width() * 3, r.frame.rgb.begin() + std::size_t(v) * rgb.width() * 3);
    QImage depth;
    r.frame.depth.assign(r.frame.rgb.size() / 3, NAN);
    if (loadIfPresent("depth.png", depth)) {
      if (depth.size() != rgb.size())
        throw Error("record", dir.filePath("depth.png").toStdString() + " is not the size of rgb.png");
      depth = depth.convertToFormat(QImage::Format_Grayscale16);
      for (int v = 0; v < depth.height(); ++v) {
        const auto* row = reinterpret_cast<const quint16*>(depth.constScanLine(v));
        for (int u = 0; u < depth.width(); ++u)
          if (row[u]) r.frame.depth[std::size_t(v) * depth.width() + u] = row[u] / 1000.0f;
      }
    }
  }
  QImage m;
  if (loadIfPresent("mask.png", m)) {
    m = m.convertToFormat(QImage::Format_Grayscale8);
    r.mask.width = m.width();
    r.mask.height = m.height();
    r.mask.data.resize(std::size_t(m.width()) * m.height());
    for (int v = 0; v < m.height(); ++v)
      for (int u = 0; u < m.width(); ++u) r.mask.data[std::size_t(v) * m.width() + u] = m.constScanLine(v)[u] > 127;
  }
  readPly(dir.filePath("part_cloud.ply"), r.cloud, r.scores);
  return r;
}

} // namespace adarpg
