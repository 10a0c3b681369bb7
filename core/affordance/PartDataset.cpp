#include "core/affordance/PartDataset.h"
#include "core/common/FileRead.h"
#include "core/common/JsonRead.h"
#include "core/affordance/Annotation.h"
#include "core/common/AtomicFolder.h"
#include "core/common/Error.h"
#include "core/geometry/CloudNormals.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <nlohmann/json.hpp>
#include <pcl/console/print.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace adarpg {
namespace {

using json = nlohmann::json;

/// What the PLY header says of the vertex element, read before PCL sees the file: PCL takes a
/// negative or huge count as an allocation (and aborts), and fills coordinates it cannot map
/// (double x, y, z, as some tools write) with zeros without a word.
struct PlyVertexHeader {
  bool present = false; ///< an 'element vertex' line was found
  bool numeric = false; ///< ...and its count is a number
  long long count = 0;
  std::map<std::string, std::string> types; ///< property name -> type, of the vertex element
};

PlyVertexHeader plyVertexHeader(const std::string& path) {
  PlyVertexHeader h;
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) return h;
  bool inVertex = false;
  for (int lines = 0; lines < 1000 && !f.atEnd(); ++lines) {
    const QList<QByteArray> w = f.readLine(4096).simplified().split(' ');
    if (w.value(0) == "end_header") break;
    if (w.value(0) == "element") {
      inVertex = w.value(1) == "vertex";
      if (inVertex) {
        h.present = true;
        h.count = w.value(2).toLongLong(&h.numeric);
      }
    } else if (inVertex && w.value(0) == "property" && w.size() == 3) {
      h.types[w[2].toStdString()] = w[1].toStdString();
    }
  }
  return h;
}

/// Refuses a header PCL would misread. `bytes`: the file's size.
void checkPlyHeader(const std::string& ply, const PlyVertexHeader& h, qint64 bytes, bool labelled) {
  if (!h.numeric || h.count < 0)
    throw Error("dataset", "cloud '" + ply + "': the header's 'element vertex' count is not a number of points");
  // Every vertex takes at least three coordinates: 12 bytes in binary, 6 characters in ASCII.
  if (h.count > bytes / 6)
    throw Error("dataset", "cloud '" + ply + "' declares " + std::to_string(h.count) + " vertices, more than its " +
                               std::to_string(bytes) + " bytes can hold");
  for (const char* axis : {"x", "y", "z"}) {
    const auto t = h.types.find(axis);
    if (t == h.types.end())
      throw Error("dataset", "cloud '" + ply + "' has no '" + axis + "' property on its vertices");
    if (t->second != "float" && t->second != "float32")
      throw Error("dataset", "cloud '" + ply + "' stores '" + axis + "' as " + t->second +
                                 "; the loader reads float (float32) coordinates: convert the file");
  }
  // A whole-object cloud's 'label' marks the part's points; of another type PCL reads zeros.
  if (labelled) {
    const auto t = h.types.find("label");
    if (t == h.types.end() || (t->second != "uint" && t->second != "uint32"))
      throw Error("dataset", "cloud '" + ply +
                                 "' is a whole-object cloud but has no 'label' property of type uint "
                                 "(1 on the part's points, 0 on the object's)");
  }
}

} // namespace

void checkPlyFile(const std::string& ply) {
  const PlyVertexHeader header = plyVertexHeader(ply);
  if (!header.present) throw Error("dataset", "cloud '" + ply + "' has no 'element vertex' in its header");
  checkPlyHeader(ply, header, QFileInfo(QString::fromStdString(ply)).size(), false);
}

namespace {

/// PCL warns of every element and property it does not map (7 lines for each file it wrote
/// itself): while it reads a part, errors only, so that a real one is seen. The checks above
/// cover what those warnings would have told.
class PclErrorsOnly {
public:
  PclErrorsOnly() : before_(pcl::console::getVerbosityLevel()) {
    pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  }
  ~PclErrorsOnly() { pcl::console::setVerbosityLevel(before_); }
  PclErrorsOnly(const PclErrorsOnly&) = delete;
  PclErrorsOnly& operator=(const PclErrorsOnly&) = delete;

private:
  pcl::console::VERBOSITY_LEVEL before_;
};

void writeText(const QString& path, const std::string& text) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), qint64(text.size())) != qint64(text.size()) || !f.commit())
    throw Error("dataset", "cannot write '" + path.toStdString() + "'");
}

void writePly(const QString& path, const LabelledPart& p) {
  pcl::PointCloud<pcl::PointXYZLNormal> c;
  c.resize(p.cloud.size());
  for (std::size_t i = 0; i < p.cloud.size(); ++i) {
    auto& q = c[i];
    q.x = p.cloud.points[i].x();
    q.y = p.cloud.points[i].y();
    q.z = p.cloud.points[i].z();
    const Eigen::Vector3f n = i < p.cloud.normals.size() ? p.cloud.normals[i] : Eigen::Vector3f::Zero();
    q.normal_x = n.x();
    q.normal_y = n.y();
    q.normal_z = n.z();
    q.curvature = 0;
    q.label = p.partMask.empty() ? 1u : std::uint32_t(p.partMask[i]);
  }
  // PCL writes in place; a temporary name and a rename keep a reader from seeing half a file.
  const QString tmp = path + ".part";
  if (pcl::io::savePLYFileBinary(tmp.toStdString(), c) != 0 ||
      std::rename(tmp.toLocal8Bit().constData(), path.toLocal8Bit().constData()) != 0) {
    QFile::remove(tmp);
    throw Error("dataset", "cannot write '" + path.toStdString() + "'");
  }
}

json vec(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }

Eigen::Vector3f readVec(const json& j, const std::string& file, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw Error("dataset", "'" + file + "': field '" + field + "' must be 3 numbers");
  Eigen::Vector3f v;
  for (int k = 0; k < 3; ++k) {
    if (!j[k].is_number()) throw Error("dataset", "'" + file + "': field '" + field + "' must be 3 numbers");
    v[k] = j[k].get<float>();
  }
  if (!v.allFinite()) throw Error("dataset", "'" + file + "': field '" + field + "' is not finite");
  return v;
}

const json& field(const json& j, const char* name, const std::string& file) {
  if (!j.is_object() || !j.contains(name)) throw Error("dataset", "'" + file + "': missing field '" + name + "'");
  return j.at(name);
}

json indexArray(const std::vector<std::uint32_t>& v) {
  json a = json::array();
  for (const auto i : v) a.push_back(i);
  return a;
}

} // namespace

void writePartFiles(const std::string& dirPath, const std::string& base, const LabelledPart& p) {
  const QDir dir(QString::fromStdString(dirPath));
  const QString b = QString::fromStdString(base);
  {
    writePly(dir.filePath(b + ".ply"), p);
    json j;
    j["category"] = p.category;
    j["kind"] = p.kind;
    j["source"] = p.source;
    j["whole_object"] = !p.partMask.empty();
    json pose = json::array();
    const Eigen::Matrix4f M = p.box.pose.matrix();
    for (int i = 0; i < 16; ++i) pose.push_back(M.data()[i]);
    j["box"] = {{"pose", pose}, {"min", vec(p.box.local.min())}, {"max", vec(p.box.local.max())}};
    j["surface"] = {{"normal", vec(p.surface.normal)}, {"offset", p.surface.offset}};
    if (p.cloud.viewpoint) j["viewpoint"] = vec(*p.cloud.viewpoint);
    if (!p.labels.empty()) {
      json pos = json::array();
      for (std::size_t i = 0; i < p.labels.size(); ++i)
        if (p.labels[i]) pos.push_back(i);
      j["positives"] = pos;
    }
    if (!p.manual.empty())
      j["annotation"] = {
          {"face", p.manual.face}, {"added", indexArray(p.manual.added)}, {"removed", indexArray(p.manual.removed)}};
    writeText(dir.filePath(b + ".json"), j.dump(1));
  }
}

namespace {

void writeDataset(const QDir& dir, const std::vector<LabelledPart>& parts, const std::string& note) {
  json index = json::array();
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const LabelledPart& p = parts[k];
    const QString base = QString("%1").arg(k, 4, 10, QChar('0'));
    writePartFiles(dir.absolutePath().toStdString(), base.toStdString(), p);
    index.push_back({{"json", (base + ".json").toStdString()}, {"category", p.category}, {"kind", p.kind}});
  }
  writeText(dir.filePath("index.json"), json{{"format", "adarpg-part-set 1"}, {"note", note}, {"parts", index}}.dump(1));
}

} // namespace

void saveDataset(const std::string& dirPath, const std::vector<LabelledPart>& parts, const std::string& note) {
  // Whole or not at all: a set written over another one and cut short would mix the two under
  // one index. Only a part set (and an eval dump's scores) is replaced.
  replaceFolder(dirPath, {"index.json", "[0-9][0-9][0-9][0-9]*.json", "[0-9][0-9][0-9][0-9]*.ply", "scores.json"},
                "dataset", [&](const QDir& dir) { writeDataset(dir, parts, note); });
}

LabelledPart loadPart(const std::string& jsonPath) {
  const QString jp = QString::fromStdString(jsonPath);
  const std::string text = readRegularFile(jsonPath, kMaxJsonFileBytes, "a part's JSON file", "dataset");
  json j;
  try {
    j = parseJson(text);
  } catch (const json::exception& e) {
    throw Error("dataset", "'" + jsonPath + "' is not valid JSON: " + e.what());
  }
  LabelledPart p;
  try {
    p.category = field(j, "category", jsonPath).get<std::string>();
    p.kind = j.value("kind", std::string());
    p.source = j.value("source", jsonPath);
    const json& box = field(j, "box", jsonPath);
    const json& pose = field(box, "pose", jsonPath);
    if (!pose.is_array() || pose.size() != 16)
      throw Error("dataset", "'" + jsonPath + "': field 'box.pose' must be 16 numbers");
    Eigen::Matrix4f M;
    for (int i = 0; i < 16; ++i) M.data()[i] = pose[i].get<float>();
    if (!M.allFinite()) throw Error("dataset", "'" + jsonPath + "': field 'box.pose' is not finite");
    p.box.pose.matrix() = M;
    p.box.local = Eigen::AlignedBox3f(readVec(field(box, "min", jsonPath), jsonPath, "box.min"),
                                      readVec(field(box, "max", jsonPath), jsonPath, "box.max"));
    const json& s = field(j, "surface", jsonPath);
    p.surface.normal = readVec(field(s, "normal", jsonPath), jsonPath, "surface.normal");
    p.surface.offset = field(s, "offset", jsonPath).get<float>();
    if (j.contains("viewpoint")) p.cloud.viewpoint = readVec(j.at("viewpoint"), jsonPath, "viewpoint");
    if (j.contains("annotation")) {
      const json& a = j.at("annotation");
      p.manual.face = a.value("face", -1);
      for (const char* name : {"added", "removed"}) {
        const json& list = a.value(name, json::array());
        if (!list.is_array())
          throw Error("dataset",
                      "'" + jsonPath + "': field 'annotation." + name + "' must be an array of point indices");
        for (const auto& v : list) {
          if (!v.is_number_unsigned())
            throw Error("dataset",
                        "'" + jsonPath + "': field 'annotation." + name + "' must be an array of point indices");
          (std::string(name) == "added" ? p.manual.added : p.manual.removed).push_back(v.get<std::uint32_t>());
        }
      }
      if (p.manual.face < -1 || p.manual.face > 5)
        throw Error("dataset", "'" + jsonPath + "': field 'annotation.face' must be -1 or a box face 0-5");
    }
  } catch (const json::exception& e) {
    throw Error("dataset", "'" + jsonPath + "': a field has the wrong type: " + e.what());
  }
  const QFileInfo fi(jp);
  const std::string ply = (fi.absolutePath() + "/" + fi.completeBaseName() + ".ply").toStdString();
  if (!QFileInfo::exists(QString::fromStdString(ply))) throw Error("dataset", "cloud '" + ply + "' does not exist");
  if (j.contains("whole_object") && !j["whole_object"].is_boolean())
    throw Error("dataset", "'" + jsonPath + "': field 'whole_object' must be true or false");
  const bool whole = j.value("whole_object", false);
  // The header is read before PCL and PCL reads the file itself: a FIFO or a device there
  // would hang both, or feed them without end.
  checkRegularFile(ply, kMaxCloudFileBytes, "a point cloud", "dataset");
  const PlyVertexHeader header = plyVertexHeader(ply);
  if (header.present) checkPlyHeader(ply, header, QFileInfo(QString::fromStdString(ply)).size(), whole);
  pcl::PointCloud<pcl::PointXYZLNormal> c;
  {
    const PclErrorsOnly quiet;
    bool read = false;
    try {
      read = pcl::io::loadPLYFile(ply, c) == 0;
    } catch (const std::exception& e) { // PCL's own exceptions and an allocation it cannot make
      throw Error("dataset", "cloud '" + ply + "' is not a readable PLY file: " + e.what());
    }
    if (!read) throw Error("dataset", "cloud '" + ply + "' is not a readable PLY file");
  }
  if (c.empty()) throw Error("dataset", "cloud '" + ply + "' has no points");
  // PCL sizes the cloud from a 'camera' element's viewport when the file has one: a file whose
  // points were cut or added without mending that element would read with garbage points (or
  // lose some) without a word.
  if (header.present && std::size_t(header.count) != c.size())
    throw Error("dataset", "cloud '" + ply + "' declares " + std::to_string(header.count) + " vertices but reads as " +
                               std::to_string(c.size()) +
                               " points: its 'camera' element's viewport disagrees with that count "
                               "(set the viewport to " +
                               std::to_string(header.count) + " x 1 or remove the element)");
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3f x(c[i].x, c[i].y, c[i].z);
    if (!x.allFinite())
      throw Error("dataset", "cloud '" + ply + "': point " + std::to_string(i) + " has a NaN or infinite coordinate");
    p.cloud.points.push_back(x);
    Eigen::Vector3f n(c[i].normal_x, c[i].normal_y, c[i].normal_z);
    p.cloud.normals.push_back(n.allFinite() && n.norm() > 1e-6f ? n.normalized() : Eigen::Vector3f::Zero());
    if (whole) p.partMask.push_back(c[i].label ? 1 : 0);
  }
  // A cloud saved without normals (a sensor's bare xyz) gets them as backProject() gives them.
  if (std::any_of(p.cloud.normals.begin(), p.cloud.normals.end(), [](const Eigen::Vector3f& n) { return n.isZero(); }))
    estimateNormals(p.cloud);
  for (const auto* list : {&p.manual.added, &p.manual.removed})
    for (const auto i : *list)
      if (i >= p.cloud.size())
        throw Error("dataset", "'" + jsonPath + "': 'annotation' holds an index outside the " +
                                   std::to_string(p.cloud.size()) + " points");
  if (j.contains("positives")) {
    if (!j["positives"].is_array())
      throw Error("dataset", "'" + jsonPath + "': field 'positives' must be an array of point indices");
    p.labels.assign(p.cloud.size(), 0);
    for (const auto& v : j["positives"]) {
      if (!v.is_number_unsigned() || v.get<std::size_t>() >= p.cloud.size())
        throw Error("dataset", "'" + jsonPath + "': 'positives' holds an index outside the " +
                                   std::to_string(p.cloud.size()) + " points");
      p.labels[v.get<std::size_t>()] = 1;
    }
  } else {
    try {
      annotateInPlace(p);
    } catch (const Error& e) { // it names the part's source; the user needs the file
      throw Error("dataset", "'" + jsonPath + "': " + e.what());
    }
    for (std::size_t i = 0; i < p.partMask.size(); ++i) p.labels[i] &= p.partMask[i];
  }
  return p;
}

std::vector<LabelledPart> loadDataset(const std::string& dirPath) {
  const QDir dir(QString::fromStdString(dirPath));
  if (!dir.exists()) throw Error("dataset", "folder '" + dirPath + "' does not exist");
  QStringList files;
  QFile idx(dir.filePath("index.json"));
  if (pathExists(idx.fileName().toStdString())) {
    const std::string text = readRegularFile(idx.fileName().toStdString(), kMaxJsonFileBytes, "a part set's index",
                                             "dataset");
    json j;
    try {
      j = parseJson(text);
      if (!j.at("parts").is_array())
        throw Error("dataset", "'" + idx.fileName().toStdString() + "': 'parts' must be an array");
      for (const auto& e : j.at("parts")) {
        const QString name = QString::fromStdString(e.at("json").get<std::string>());
        if (files.contains(name)) // it would count twice in training and evaluation
          throw Error("dataset", "'" + idx.fileName().toStdString() + "' lists '" + name.toStdString() + "' twice");
        files << name;
      }
    } catch (const json::exception& e) {
      throw Error("dataset", "'" + idx.fileName().toStdString() + "' is not a valid index: " + e.what());
    }
  } else {
    for (const QString& name : dir.entryList({"*.json"}, QDir::Files, QDir::Name))
      if (QFileInfo::exists(dir.filePath(QFileInfo(name).completeBaseName() + ".ply"))) files << name;
  }
  if (files.isEmpty())
    throw Error("dataset", "folder '" + dirPath + "' holds no part (no index.json, no .json/.ply pairs)");
  std::vector<LabelledPart> out;
  for (const QString& name : files) out.push_back(loadPart(dir.filePath(name).toStdString()));
  return out;
}

} // namespace adarpg
