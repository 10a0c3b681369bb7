#include "episode/EpisodeJson.h"
#include "common/Error.h"

#include <QDir>
#include <QImage>
#include <QSaveFile>
#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace adarpg {
namespace {

nlohmann::json toJson(const EpisodeRecord& r) {
  using nlohmann::json;
  json j;
  j["task"] = r.task;
  j["seed"] = r.seed;
  j["instruction"] = r.instruction;
  j["variant"] = toString(r.variant);
  j["success"] = r.success();
  j["judged"] = r.verdict.has_value();
  if (r.verdict)
    j["verdict"] = {{"quantity", r.verdict->quantity}, {"value", r.verdict->progress},
                    {"threshold", r.verdict->threshold}, {"success", r.verdict->success},
                    {"hidden_mechanism", r.verdict->mechanism}};
  j["backends"] = r.backends;
  json stages = json::array();
  for (const auto& t : r.timings) stages.push_back({{"name", toString(t.stage)}, {"ms", t.ms}});
  j["stages"] = stages;
  j["description"] = r.description.text;
  j["grounding_prompt"] = r.groundingPrompt;
  json boxes = json::array();
  for (const auto& b : r.boxes)
    boxes.push_back({{"xyxy", {b.x0, b.y0, b.x1, b.y1}}, {"score", b.score}, {"phrase", b.phrase}});
  j["boxes"] = boxes;
  j["mask_pixels"] = r.mask.count();
  j["part_points"] = r.cloud.size();
  if (r.grasp) {
    const auto& g = *r.grasp;
    j["grasp"] = {{"position", {g.pose.position.x(), g.pose.position.y(), g.pose.position.z()}},
                  {"normal", {g.normal.x(), g.normal.y(), g.normal.z()}},
                  {"selected_points", g.selected}};
  }
  j["policy_source"] = r.codeSource;
  j["policy_code"] = r.code.code;
  j["policy_status"] = toString(r.policy.status);
  json calls = json::array();
  for (const auto& e : r.skillEvents) {
    json c = {{"name", e.call.name}, {"line", e.call.line}, {"result", e.result}, {"note", e.note}};
    if (!e.call.part.empty()) c["part"] = e.call.part;
    if (e.call.name == "rotate_part") c["clockwise"] = e.call.flag;
    if (e.call.name == "move_part") c["positive"] = e.call.flag;
    calls.push_back(c);
  }
  j["primitive_calls"] = calls;
  j["policy_log"] = r.policyLog;
  j["error"] = r.error.empty() ? json(nullptr) : json(r.errorStage + ": " + r.error);
  return j;
}

void saveAtomically(const QString& path, const QByteArray& bytes) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
    throw Error("record", "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

void saveImage(const QString& path, const QImage& img) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || !img.save(&f, "PNG") || !f.commit())
    throw Error("record", "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

} // namespace

std::string episodeJson(const EpisodeRecord& rec, int indent) { return toJson(rec).dump(indent); }

void writeEpisodeFolder(const EpisodeRecord& r, const std::string& dirPath) {
  const QDir dir(QString::fromStdString(dirPath));
  if (!QDir().mkpath(dir.path())) throw Error("record", "cannot create folder " + dirPath);
  saveAtomically(dir.filePath("manifest.json"), QByteArray::fromStdString(toJson(r).dump(2) + "\n"));
  saveAtomically(dir.filePath("policy.py"), QByteArray::fromStdString(r.code.code));
  const Frame& f = r.frame;
  if (f.width > 0 && f.rgb.size() == std::size_t(f.width) * f.height * 3) {
    QImage rgb(f.rgb.data(), f.width, f.height, f.width * 3, QImage::Format_RGB888);
    saveImage(dir.filePath("rgb.png"), rgb.copy());
    QImage depth(f.width, f.height, QImage::Format_Grayscale16);
    for (int v = 0; v < f.height; ++v) {
      auto* row = reinterpret_cast<quint16*>(depth.scanLine(v));
      for (int u = 0; u < f.width; ++u) {
        const float d = f.depth[std::size_t(v) * f.width + u];
        row[u] = std::isfinite(d) ? quint16(std::min(65535.0f, d * 1000.0f)) : 0;
      }
    }
    saveImage(dir.filePath("depth.png"), depth);
  }
  if (r.mask.width > 0) {
    QImage m(r.mask.width, r.mask.height, QImage::Format_Grayscale8);
    for (int v = 0; v < r.mask.height; ++v)
      for (int u = 0; u < r.mask.width; ++u)
        m.scanLine(v)[u] = r.mask.data[std::size_t(v) * r.mask.width + u] ? 255 : 0;
    saveImage(dir.filePath("mask.png"), m);
  }
  if (r.cloud.size() > 0) {
    std::ostringstream ply;
    ply << "ply\nformat ascii 1.0\nelement vertex " << r.cloud.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n"
           "property float nx\nproperty float ny\nproperty float nz\nproperty float score\nend_header\n";
    for (std::size_t i = 0; i < r.cloud.size(); ++i) {
      const auto& p = r.cloud.points[i];
      const auto& n = r.cloud.normals[i];
      ply << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << n.x() << ' ' << n.y() << ' ' << n.z() << ' '
          << (i < r.scores.size() ? r.scores[i] : 0.0f) << '\n';
    }
    saveAtomically(dir.filePath("part_cloud.ply"), QByteArray::fromStdString(ply.str()));
  }
}

} // namespace adarpg
