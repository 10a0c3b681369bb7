#include "core/affordance/CloudFile.h"
#include "core/affordance/PartDataset.h"
#include "core/common/Error.h"
#include "core/geometry/CloudNormals.h"

#include <QFile>
#include <QFileInfo>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

namespace adarpg {
namespace {

/// The camera position of a record's PLY ("comment viewpoint x y z" in the header).
std::optional<Eigen::Vector3f> plyViewpoint(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return std::nullopt;
  for (int lines = 0; lines < 200 && !f.atEnd(); ++lines) {
    const QList<QByteArray> w = f.readLine(4096).simplified().split(' ');
    if (w.value(0) == "end_header") break;
    if (w.size() == 5 && w[0] == "comment" && w[1] == "viewpoint") {
      bool ok[3];
      const Eigen::Vector3f v(w[2].toFloat(&ok[0]), w[3].toFloat(&ok[1]), w[4].toFloat(&ok[2]));
      if (ok[0] && ok[1] && ok[2] && v.allFinite()) return v;
    }
  }
  return std::nullopt;
}

} // namespace

PartCloud readCloudFile(const std::string& given) {
  QString path = QString::fromStdString(given);
  if (QFileInfo(path).isDir()) path += "/part_cloud.ply";
  const std::string p = path.toStdString();
  if (!QFileInfo::exists(path)) throw Error("annotate", "cloud '" + p + "' does not exist");
  const QString ext = QFileInfo(path).suffix().toLower();
  pcl::PointCloud<pcl::PointNormal> c;
  const auto before = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  int rc = -1;
  try {
    if (ext == "ply") {
      checkPlyFile(p);
      rc = pcl::io::loadPLYFile(p, c);
    } else if (ext == "pcd") {
      rc = pcl::io::loadPCDFile(p, c);
    } else {
      pcl::console::setVerbosityLevel(before);
      throw Error("annotate", "cloud '" + p + "' is neither .ply nor .pcd");
    }
  } catch (const Error& e) {
    pcl::console::setVerbosityLevel(before);
    throw Error("annotate", e.what());
  }
  pcl::console::setVerbosityLevel(before);
  if (rc != 0) throw Error("annotate", "cloud '" + p + "' is not a readable " + ext.toUpper().toStdString() + " file");
  if (c.empty()) throw Error("annotate", "cloud '" + p + "' has no points");
  PartCloud out;
  if (ext == "ply") out.viewpoint = plyViewpoint(path);
  bool needNormals = false;
  for (const auto& q : c) {
    out.points.emplace_back(q.x, q.y, q.z);
    const Eigen::Vector3f n(q.normal_x, q.normal_y, q.normal_z);
    const bool usable = n.allFinite() && n.norm() > 1e-6f;
    needNormals |= !usable;
    out.normals.push_back(usable ? n.normalized() : Eigen::Vector3f::Zero());
  }
  // PCL's estimate needs finite points: a cloud with NaNs keeps zero normals and is refused
  // by checkAnnotationCloud() with the point's index.
  bool finite = true;
  for (const auto& x : out.points) finite &= x.allFinite();
  if (needNormals && finite) estimateNormals(out);
  return out;
}

} // namespace adarpg
