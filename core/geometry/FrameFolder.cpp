#include "core/geometry/FrameFolder.h"
#include "core/common/Error.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

namespace adarpg {
using nlohmann::json;

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) { throw Error("frame", path + ": " + why); }

/// Metres per depth count of a unit name.
double unitMetres(const std::string& unit, const std::string& path) {
  if (unit == "mm" || unit == "millimetre" || unit == "millimeter") return 0.001;
  if (unit == "m" || unit == "metre" || unit == "meter") return 1.0;
  if (unit == "tum" || unit == "1/5000") return 1.0 / 5000;
  if (unit == "0.1mm") return 0.0001;
  refuse(path, "unknown depth_unit '" + unit + "' (mm, m, 0.1mm, tum)");
}

double positive(const json& j, const char* key, const std::string& path) {
  if (!j.contains(key) || !j[key].is_number() || !std::isfinite(j[key].get<double>()) || !(j[key].get<double>() > 0))
    refuse(path, std::string(key) + " must be a positive number");
  return j[key].get<double>();
}

/// The first line of a TUM list that is not a comment: "timestamp filename".
std::string tumFirst(const std::string& list) {
  std::ifstream in(list);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream s(line);
    std::string stamp, file;
    if (s >> stamp >> file) return file;
  }
  refuse(list, "lists no image");
}

} // namespace

Frame readFrameFolder(const std::string& dirIn) {
  const QDir dir(QString::fromStdString(dirIn));
  if (!dir.exists()) refuse(dirIn, "no such folder");
  std::string rgbPath = dir.filePath("rgb.png").toStdString(), depthPath = dir.filePath("depth.png").toStdString();
  bool tum = false;
  if (!QFileInfo::exists(QString::fromStdString(rgbPath))) {
    if (QFileInfo::exists(dir.filePath("rgb.txt")) && QFileInfo::exists(dir.filePath("depth.txt"))) {
      rgbPath = dir.filePath(QString::fromStdString(tumFirst(dir.filePath("rgb.txt").toStdString()))).toStdString();
      depthPath = dir.filePath(QString::fromStdString(tumFirst(dir.filePath("depth.txt").toStdString()))).toStdString();
      tum = true;
    } else if (QDir(dir.filePath("rgb")).exists() && QDir(dir.filePath("depth")).exists()) {
      // Open3D's layout: the first colour image that has a depth image of the same name.
      const QStringList names = QDir(dir.filePath("rgb")).entryList({"*.png", "*.jpg"}, QDir::Files, QDir::Name);
      for (const QString& n : names) {
        const QString stem = QFileInfo(n).completeBaseName();
        const QString d = dir.filePath("depth/" + stem + ".png");
        if (QFileInfo::exists(d)) {
          rgbPath = dir.filePath("rgb/" + n).toStdString();
          depthPath = d.toStdString();
          break;
        }
      }
    }
  }
  if (!QFileInfo::exists(QString::fromStdString(rgbPath))) refuse(rgbPath, "missing (a frame folder holds rgb.png)");
  if (!QFileInfo::exists(QString::fromStdString(depthPath))) refuse(depthPath, "missing");
  const std::string camPath = dir.filePath("camera.json").toStdString();
  QFile camFile(QString::fromStdString(camPath));
  if (!camFile.open(QIODevice::ReadOnly)) refuse(camPath, "missing (width, height, fx, fy, cx, cy, depth_unit)");
  const json cam = json::parse(camFile.read(1 << 20).toStdString(), nullptr, false);
  if (!cam.is_object()) refuse(camPath, "not a JSON object");

  const cv::Mat bgr = cv::imread(rgbPath, cv::IMREAD_COLOR);
  if (bgr.empty()) refuse(rgbPath, "not a readable image");
  const cv::Mat raw = cv::imread(depthPath, cv::IMREAD_ANYDEPTH);
  if (raw.empty()) refuse(depthPath, "not a readable image");
  if (raw.depth() != CV_16U || raw.channels() != 1) refuse(depthPath, "depth must be a 16-bit single-channel PNG");
  if (raw.cols != bgr.cols || raw.rows != bgr.rows)
    refuse(depthPath, "depth is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) + ", the colour image " +
                          std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));

  Frame f;
  f.width = bgr.cols;
  f.height = bgr.rows;
  f.K = {positive(cam, "fx", camPath),
         positive(cam, "fy", camPath),
         positive(cam, "cx", camPath),
         positive(cam, "cy", camPath),
         f.width,
         f.height};
  if (cam.contains("width") && cam.contains("height") &&
      (cam["width"] != json(f.width) || cam["height"] != json(f.height)))
    refuse(camPath, "says " + cam["width"].dump() + "x" + cam["height"].dump() + ", the images are " +
                        std::to_string(f.width) + "x" + std::to_string(f.height));
  std::string unit = tum ? "tum" : "mm";
  if (cam.contains("depth_unit")) {
    if (!cam["depth_unit"].is_string()) refuse(camPath, "depth_unit is a name (mm, m, 0.1mm, tum)");
    unit = cam["depth_unit"].get<std::string>();
  }
  const double scale = unitMetres(unit, camPath);
  if (cam.contains("T_world_cam")) {
    const json& T = cam["T_world_cam"];
    if (!T.is_array() || T.size() != 16) refuse(camPath, "T_world_cam is 16 numbers, row-major");
    for (int i = 0; i < 16; ++i) {
      if (!T[std::size_t(i)].is_number() || !std::isfinite(T[std::size_t(i)].get<double>()))
        refuse(camPath, "T_world_cam holds a value that is not a finite number");
      f.T_world_cam.matrix()(i / 4, i % 4) = T[std::size_t(i)].get<double>();
    }
  }
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  f.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  f.depth.resize(std::size_t(f.width) * f.height);
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::uint16_t d = raw.at<std::uint16_t>(v, u);
      f.depth[std::size_t(v) * f.width + u] = d == 0 ? NAN : float(d * scale); // 0: no measurement
    }
  return f;
}

void writeFrameFolder(const Frame& f, const std::string& dirIn) {
  if (f.width <= 0 || f.rgb.size() != std::size_t(f.width) * f.height * 3 ||
      f.depth.size() != std::size_t(f.width) * f.height)
    throw Error("frame", "the frame has no colour and depth image of its size");
  QDir().mkpath(QString::fromStdString(dirIn));
  const QDir dir(QString::fromStdString(dirIn));
  cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data())), bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::Mat depth(f.height, f.width, CV_16UC1);
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const float d = f.depth[std::size_t(v) * f.width + u];
      depth.at<std::uint16_t>(v, u) = std::isfinite(d) && d > 0
                                          ? std::uint16_t(std::min(65535.0f, std::round(d * 1000)))
                                          : 0;
    }
  if (!cv::imwrite(dir.filePath("rgb.png").toStdString(), bgr) ||
      !cv::imwrite(dir.filePath("depth.png").toStdString(), depth))
    throw Error("frame", "cannot write the images to " + dirIn);
  json T = json::array();
  for (int i = 0; i < 16; ++i) T.push_back(f.T_world_cam.matrix()(i / 4, i % 4));
  const json cam = {{"width", f.width}, {"height", f.height}, {"fx", f.K.fx},     {"fy", f.K.fy},      {"cx", f.K.cx},
                    {"cy", f.K.cy},     {"depth_unit", "mm"}, {"T_world_cam", T}, {"sensor", "adarpg"}};
  std::ofstream out(dir.filePath("camera.json").toStdString());
  out << cam.dump(2) << "\n";
  if (!out) throw Error("frame", "cannot write " + dir.filePath("camera.json").toStdString());
}

} // namespace adarpg
