#include "app/AnnotateCommand.h"
#include "app/CommandLine.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxFit.h"
#include "core/affordance/CloudFile.h"
#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartShapes.h"
#include "core/common/Error.h"
#include "sim/objects/ModelLinks.h"

#include <QFile>
#include <nlohmann/json.hpp>

#include <chrono>
#include <iostream>

namespace adarpg::cli {
namespace {

using json = nlohmann::json;

json vec(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }

/// A box as the dataset's JSON holds it ({"pose", "min", "max"}), from a file that is such a
/// box or a part's JSON with one in its "box" field.
PartBox readBoxFile(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) throw Error("annotate", "cannot read the box file '" + path + "'");
  try {
    json j = json::parse(f.readAll().toStdString());
    if (j.contains("box")) j = j.at("box");
    PartBox b;
    const json& pose = j.at("pose");
    if (!pose.is_array() || pose.size() != 16)
      throw Error("annotate", "'" + path + "': field 'pose' must be 16 numbers");
    for (int i = 0; i < 16; ++i) b.pose.matrix().data()[i] = pose.at(std::size_t(i)).get<float>();
    Eigen::Vector3f lo, hi;
    for (int k = 0; k < 3; ++k)
      lo[k] = j.at("min").at(std::size_t(k)).get<float>(), hi[k] = j.at("max").at(std::size_t(k)).get<float>();
    b.local = Eigen::AlignedBox3f(lo, hi);
    return b;
  } catch (const json::exception& e) {
    throw Error("annotate", "'" + path + "' is not a box ({\"pose\": 16 numbers, \"min\", \"max\"}): " + e.what());
  }
}

std::optional<SurfacePlane> readPlane(const QString& text) {
  const QStringList w = text.split(',');
  if (w.size() != 4) return std::nullopt;
  float v[4];
  for (int k = 0; k < 4; ++k) {
    bool ok = false;
    v[k] = w[k].trimmed().toFloat(&ok);
    if (!ok || !std::isfinite(v[k])) return std::nullopt;
  }
  SurfacePlane s;
  s.normal = Eigen::Vector3f(v[0], v[1], v[2]);
  const float n = s.normal.norm();
  if (!(n > 1e-6f)) return std::nullopt;
  s.normal /= n;
  s.offset = v[3] / n;
  return s;
}

int fail(const Error& e) {
  std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
  return 2;
}

} // namespace

int runAffordanceAnnotate(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "Annotates one part from a cloud or a URDF link, a bounding box and an affordance surface, "
      "and adds it to a part set (PLY + JSON), as the console's annotation workbench does.");
  p.addOptions(
      {{"cloud", "Part cloud: a .ply or .pcd file, or a record folder (its part_cloud.ply).", "FILE"},
       {"urdf", "Model whose link is the part (with --link): a URDF file, a model folder or an object file.", "FILE"},
       {"link", "Link of --urdf to sample.", "NAME"},
       {"list-links", "With --urdf: print the model's links and stop."},
       {"view", "With --urdf: sample one depth-camera view instead of the full surface."},
       {"seed", "With --urdf: seed of the samples, the view's camera and a declared object's parameters.", "S", "1"},
       {"points", "With --urdf: full-surface samples.", "N", "6000"},
       {"box", "'fit' (an oriented box from the points) or a JSON file with a box (a part's JSON works).", "BOX", "fit"},
       {"face", "Box face that is the affordance surface: -x, +x, -y, +y, -z, +z.", "F", "+z"},
       {"plane", "A free affordance plane instead of a face: nx,ny,nz,d (n.x = d, world frame).", "PLANE"},
       {"category", "Object category (the paper's: Window, Bottle, ... or a new one).", "C"},
       {"kind", "Part kind, e.g. handle, cap, knob.", "K", ""},
       {"out", "Part set folder to add the part to (created if needed).", "DIR"},
       {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  if (p.isSet("cloud") == p.isSet("urdf")) return usageError("give one of --cloud FILE and --urdf FILE");
  std::uint64_t seed = 0;
  if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
  bool okPoints = false;
  const int points = p.value("points").toInt(&okPoints);
  if (!okPoints || points < 1) return usageError("--points must be a positive integer");
  try {
    if (p.isSet("urdf") && p.isSet("list-links")) {
      const auto links = sim::modelLinks(p.value("urdf").toStdString(), seed);
      json out = json::array();
      for (const auto& l : links) {
        if (p.isSet("json"))
          out.push_back({{"link", l.name}, {"parent", l.parent}, {"meshes", l.meshes}});
        else
          std::cout << l.name << (l.parent.empty() ? "" : "  (child of " + l.parent + ")") << "  " << l.meshes
                    << " mesh(es)\n";
      }
      if (p.isSet("json")) std::cout << out.dump() << std::endl;
      return 0;
    }
    if (!p.isSet("out")) return usageError("--out DIR is required");
    if (!p.isSet("category") || p.value("category").trimmed().isEmpty()) return usageError("--category C is required");
    const int face = p.isSet("plane") ? -1 : parseBoxFace(p.value("face").toStdString());
    if (face < 0 && !p.isSet("plane")) return usageError("--face must be one of -x, +x, -y, +y, -z, +z");
    std::optional<SurfacePlane> plane;
    if (p.isSet("plane") && !(plane = readPlane(p.value("plane"))))
      return usageError("--plane must be four numbers nx,ny,nz,d with a non-zero normal");

    LabelledPart part;
    std::string what;
    if (p.isSet("cloud")) {
      what = p.value("cloud").toStdString();
      part.cloud = readCloudFile(what);
      part.source = "annotated:" + what;
    } else {
      if (!p.isSet("link")) return usageError("--urdf needs --link NAME (--list-links shows them)");
      sim::LinkSampling s;
      s.singleView = p.isSet("view");
      s.seed = seed;
      s.points = std::size_t(points);
      what = p.value("urdf").toStdString() + ":" + p.value("link").toStdString();
      part.cloud = sim::sampleModelLink(p.value("urdf").toStdString(), p.value("link").toStdString(), s);
      part.source = sim::modelLinkSourceName(p.value("urdf").toStdString(), p.value("link").toStdString(), s);
    }
    checkAnnotationCloud(part.cloud, what);
    const PartBox box = p.value("box") == "fit" ? fitOrientedBox(part.cloud)
                                                : readBoxFile(p.value("box").toStdString());
    AnnotationSession session(part, what);
    // The time of one relabelling after a box or surface change, as the workbench pays it live.
    const auto t0 = std::chrono::steady_clock::now();
    session.apply(plane ? AnnotationEdit::onPlane(box, *plane) : AnnotationEdit::onFace(box, face));
    const double relabelMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const LabelledPart done = session.annotatedPart(p.value("category").trimmed().toStdString(),
                                                    p.value("kind").trimmed().toStdString());
    const std::string out = p.value("out").toStdString();
    const std::string name = appendPart(out, done);
    const Annotation& a = session.annotation();
    if (p.isSet("json")) {
      std::cout << json{{"out", out},
                        {"json", name},
                        {"points", done.cloud.size()},
                        {"positives", session.positives()},
                        {"negatives", session.negatives()},
                        {"face", face >= 0 ? boxFaceName(face) : "plane"},
                        {"centre", vec(a.centre)},
                        {"radius", a.radius},
                        {"band", a.band},
                        {"category", done.category},
                        {"kind", done.kind},
                        {"relabel_ms", relabelMs}}
                       .dump()
                << std::endl;
    } else {
      std::cout << out << "/" << name << ": " << done.category << " " << done.kind << ", " << session.positives()
                << " of " << done.cloud.size() << " points positive\n";
    }
    return 0;
  } catch (const Error& e) {
    return fail(e);
  }
}

int runAffordanceDataset(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Lists a part set (every part, counts per category beside the paper's) or checks that "
                              "every entry loads (exit status 1 when one does not).");
  p.addPositionalArgument("action", "list or check");
  p.addPositionalArgument("dir", "Part set folder.");
  p.addOptions({{"category", "list: only this category.", "C"}, {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  const QStringList pos = p.positionalArguments();
  if (pos.size() != 2 || (pos[0] != "list" && pos[0] != "check"))
    return usageError("usage: adarpg affordance dataset list|check DIR [--json]");
  const bool check = pos[0] == "check";
  try {
    const std::string dir = pos[1].toStdString();
    std::vector<DatasetEntry> entries = listDataset(dir);
    const std::map<std::string, int> counts = categoryCounts(entries);
    std::size_t failed = 0;
    json list = json::array();
    for (const auto& e : entries) {
      failed += !e.error.empty();
      if (p.isSet("category") && e.category != p.value("category").toStdString()) continue;
      if (check && e.error.empty() && !p.isSet("json")) continue;
      json j{{"json", e.json},     {"category", e.category},   {"kind", e.kind},    {"source", e.source},
             {"points", e.points}, {"positives", e.positives}, {"manual", e.manual}};
      if (!e.error.empty()) j["error"] = e.error;
      list.push_back(j);
      if (!p.isSet("json")) {
        if (e.error.empty())
          std::cout << e.json << "  " << e.category << "  " << e.kind << "  " << e.positives << "/" << e.points
                    << (e.manual ? "  (annotated by hand)" : "") << "\n";
        else
          std::cout << e.json << "  ERROR " << e.error << "\n";
      }
    }
    json perCategory = json::object();
    for (const auto& cc : trainingCategories()) perCategory[cc.category] = {{"parts", 0}, {"paper", cc.count}};
    for (const auto& [c, n] : counts) {
      if (!perCategory.contains(c)) perCategory[c] = {{"parts", 0}, {"paper", nullptr}};
      perCategory[c]["parts"] = n;
    }
    if (p.isSet("json")) {
      std::cout << json{{"dir", dir},
                        {"entries", entries.size()},
                        {"failed", failed},
                        {"parts", list},
                        {"categories", perCategory}}
                       .dump()
                << std::endl;
    } else {
      if (!check)
        for (const auto& [c, v] : perCategory.items())
          std::cout << c << ": " << v["parts"].get<int>()
                    << (v["paper"].is_null() ? " (not one of the paper's)" : " (paper " + v["paper"].dump() + ")")
                    << "\n";
      std::cout << entries.size() << " entries, " << failed << " failed\n";
    }
    return check && failed ? 1 : 0;
  } catch (const Error& e) {
    return fail(e);
  }
}

} // namespace adarpg::cli
