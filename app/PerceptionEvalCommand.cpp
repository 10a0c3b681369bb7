#include "app/PerceptionEvalCommand.h"
#include "app/BenchObjects.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/Episode.h"
#include "core/geometry/PartCloud.h"
#include "sim/objects/ArticulatedObject.h"
#include "core/perception/PartLexicon.h"
#include "core/perception/PartRegions.h"
#include "core/reasoning/OfflineReasoner.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <thread>

namespace adarpg::cli {
namespace {

/// The camera's pixels of one part: `label` is the part's label within its object (a link, or
/// "<link>:<region>" for a region of it such as a drawer's handle).
Mask truthMask(const Frame& f, const std::string& label) {
  const std::int32_t id = f.linkIdOf("/" + label);
  Mask m;
  m.width = f.width;
  m.height = f.height;
  m.data.assign(std::size_t(f.width) * f.height, 0);
  if (id < 0) return m;
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = f.linkIds[i] == id;
  return m;
}

double maskIou(const Mask& a, const Mask& b) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.data.size() && i < b.data.size(); ++i) {
    inter += a.data[i] && b.data[i];
    uni += a.data[i] || b.data[i];
  }
  return uni ? double(inter) / double(uni) : 0.0;
}

/// The share of a predicted mask that lies on the part (0 for an empty mask): a mask on the
/// handle of a door whose link holds the handle is wholly on the door, if of a low IoU with it.
double shareOn(const Mask& pred, const Mask& part) {
  std::size_t inter = 0, n = 0;
  for (std::size_t i = 0; i < pred.data.size() && i < part.data.size(); ++i) {
    n += pred.data[i] != 0;
    inter += pred.data[i] && part.data[i];
  }
  return n ? double(inter) / double(n) : 0.0;
}

struct Outcome {
  Mask mask;
  double groundMs = 0, segmentMs = 0, liftMs = 0;
  std::string phrase;
};

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Outcome perceive(const PerceptionBackends& p, const Frame& f, const std::string& text) {
  Outcome o;
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Box> boxes = p.grounder->ground(f, text);
  o.groundMs = msSince(t0);
  if (boxes.empty()) {
    o.mask.width = f.width, o.mask.height = f.height;
    o.mask.data.assign(std::size_t(f.width) * f.height, 0);
    return o;
  }
  o.phrase = boxes.front().phrase;
  t0 = std::chrono::steady_clock::now();
  o.mask = p.segmenter->segment(f, boxes.front());
  o.segmentMs = msSince(t0);
  if (o.mask.count() > 0) {
    t0 = std::chrono::steady_clock::now();
    try {
      (void)backProject(f, o.mask);
    } catch (const Error&) {
      // a mask on missing depth: the IoU already says how bad it is
    }
    o.liftMs = msSince(t0);
  }
  return o;
}

/// The frame with the truth outlined in green and the prediction filled in red, for reading
/// failures by eye.
void dumpOverlay(const QString& dir, const std::string& name, const Frame& f, const Mask& truth, const Mask& pred) {
  cv::Mat img(f.height, f.width, CV_8UC3);
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = std::size_t(v) * f.width + u;
      cv::Vec3b px(f.rgb[3 * i + 2], f.rgb[3 * i + 1], f.rgb[3 * i]); // BGR for imencode
      if (pred.data[i]) px = cv::Vec3b(px[0] / 2, px[1] / 2, uchar(127 + px[2] / 2));
      const bool edge = truth.data[i] &&
                        (u == 0 || v == 0 || u + 1 == f.width || v + 1 == f.height || !truth.data[i - 1] ||
                         !truth.data[i + 1] || !truth.data[i - f.width] || !truth.data[i + f.width]);
      if (edge) px = cv::Vec3b(0, 255, 0);
      img.at<cv::Vec3b>(v, u) = px;
    }
  std::vector<uchar> png;
  cv::imencode(".png", img, png);
  QSaveFile out(dir + "/" + QString::fromStdString(name) + ".png");
  if (!out.open(QIODevice::WriteOnly) ||
      out.write(reinterpret_cast<const char*>(png.data()), qint64(png.size())) != qint64(png.size()) || !out.commit())
    throw Error("eval", "cannot write " + out.fileName().toStdString());
}

/// The embedded backend's part proposals, one colour a region, for reading its failures.
void dumpRegions(const QString& dir, const std::string& name, const Frame& f, const std::string& text) {
  const PartRegionMap map = proposePartRegions(f);
  cv::Mat img(f.height, f.width, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const int l = map.label[std::size_t(v) * f.width + u];
      if (l < 0) continue;
      const unsigned h = unsigned(l) * 2654435761u; // distinct colours for neighbouring ids
      img.at<cv::Vec3b>(v, u) = cv::Vec3b(uchar(64 + (h >> 8) % 192), uchar(64 + (h >> 16) % 192),
                                          uchar(64 + (h >> 24) % 192));
    }
  // Beside it, every region's measured attributes and its score for the description.
  const PartQuery q = parsePartQuery(text);
  const std::vector<double> scores = scorePartRegions(q, map);
  QByteArray table =
      "id pixels x0 y0 x1 y1 r g b zmin zmax extent elongation verticality radial standoff score host assembly\n";
  for (const auto& r : map.regions) {
    QString pieces;
    for (std::size_t k = 1; k < r.assembly.size(); ++k) pieces += (k > 1 ? "," : "") + QString::number(r.assembly[k]);
    table += QString::asprintf("%d %zu %d %d %d %d %.3f %.3f %.3f %.3f %.3f %.3f %.2f %.2f %.3f %.3f %.3f %d %s\n",
                               r.id, r.pixels, r.x0, r.y0, r.x1, r.y1, r.meanRgb.x(), r.meanRgb.y(), r.meanRgb.z(),
                               r.zMin, r.zMax, r.extent, r.elongation, r.verticality, r.radial, r.standoff,
                               scores[std::size_t(r.id)], r.host, pieces.isEmpty() ? "-" : qPrintable(pieces))
                 .toUtf8();
  }
  QSaveFile tableOut(dir + "/" + QString::fromStdString(name) + "_regions.txt");
  if (!tableOut.open(QIODevice::WriteOnly) || tableOut.write(table) != table.size() || !tableOut.commit())
    throw Error("eval", "cannot write " + tableOut.fileName().toStdString());
  std::vector<uchar> png;
  cv::imencode(".png", img, png);
  QSaveFile out(dir + "/" + QString::fromStdString(name) + "_regions.png");
  if (!out.open(QIODevice::WriteOnly) ||
      out.write(reinterpret_cast<const char*>(png.data()), qint64(png.size())) != qint64(png.size()) || !out.commit())
    throw Error("eval", "cannot write " + out.fileName().toStdString());
}

/// The text an offline policy names a later part by when it grounds it ("the button").
std::string policyPartText(const sim::FunctionalPart& part) { return "the " + part.kind; }

/// One later part's IoU over the scenes that showed it.
struct LaterPart {
  std::string text;
  double sum = 0, min = 1;
  int seen = 0;
  nlohmann::json below = nlohmann::json::array();
  void add(double iou, int seed) {
    sum += iou, min = std::min(min, iou), ++seen;
    if (iou < 0.85) below.push_back(seed);
  }
  nlohmann::json json() const {
    return {{"text", text}, {"iou", sum / seen}, {"scenes", seen}, {"min_iou", min}, {"seeds_below_0_85", below}};
  }
};

/// One row of the evaluation: a built-in task, or an object file from disk (named by its folder).
struct EvalRow {
  std::string name, task, objectFile;
};

std::vector<EvalRow> taskList(const QString& arg) {
  const auto& all = sim::simulatedTasks();
  std::vector<EvalRow> out;
  if (arg == "all") {
    for (const auto& t : all) out.push_back({t, t, {}});
    return out;
  }
  for (const QString& t : arg.split(',', Qt::SkipEmptyParts)) {
    const std::string name = t.trimmed().toStdString();
    if (std::find(all.begin(), all.end(), name) == all.end()) {
      std::string known;
      for (const auto& a : all) known += (known.empty() ? "" : ", ") + a;
      throw Error("config", "--tasks: '" + name + "' is not a simulated task (" + known + ")");
    }
    out.push_back({name, name, {}});
  }
  if (out.empty()) throw Error("config", "--tasks names no task");
  return out;
}

/// The rows of --object FILE or --objects DIR.
std::vector<EvalRow> objectRows(const QString& file, const QString& dir) {
  QStringList files;
  if (!file.isEmpty()) {
    if (!QFileInfo(file).isFile()) throw Error("config", "--object " + file.toStdString() + " is not a file");
    files << QFileInfo(file).absoluteFilePath();
  } else {
    files = objectFilesIn(dir);
  }
  std::vector<EvalRow> out;
  for (const QString& f : files) out.push_back({objectRowName(f), {}, f.toStdString()});
  return out;
}

} // namespace

int runPerceptionEval(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Mask IoU of a grounder and segmenter against the simulator's target-part masks.");
  p.addOptions(
      {{"tasks", "all, or a comma-separated list of tasks.", "T", "all"},
       {"object", "Evaluate this object file (docs/objects.md) instead of the built-in tasks.", "FILE"},
       {"objects", "Evaluate every object file in this folder (DIR/*/adarpg.json, DIR/*.json), one row each.", "DIR"},
       {"scenes", "Scenes (seeds) per task.", "N", "30"},
       {"first-seed", "First seed; held-out scenes start at 1000.", "S", "1000"},
       {"grounder", "embedded, oracle, torchscript or http.", "G", "embedded"},
       {"threads", "Worker threads for OpenCV and libtorch.", "N",
        QString::number(std::max(1u, std::thread::hardware_concurrency()))},
       {"prompt",
        "A part description to use instead of the offline reasoner's (the IoU is still taken against the task's first "
        "functional part).",
        "TEXT"},
       {"dump",
        "Write an overlay PNG of every scene into this folder (and, for the embedded backend, its part proposals).",
        "DIR"},
       {"json", "Print one JSON object on stdout."}});
  addGrounderServerOptions(p);
  addTorchScriptOptions(p);
  if (auto done = parseCommand(p, args)) return *done;
  bool ok1 = false, ok2 = false, ok3 = false;
  const int scenes = p.value("scenes").toInt(&ok1);
  const int firstSeed = p.value("first-seed").toInt(&ok2);
  const int threads = p.value("threads").toInt(&ok3);
  if (!ok1 || scenes < 1) return usageError("--scenes must be a positive integer");
  if (!ok2 || firstSeed < 0) return usageError("--first-seed must be a non-negative integer");
  if (!ok3 || threads < 1) return usageError("--threads must be a positive integer");
  try {
    if ((p.isSet("object") || p.isSet("objects")) && (p.isSet("tasks") || (p.isSet("object") && p.isSet("objects"))))
      return usageError("--tasks, --object and --objects exclude one another");
    const std::vector<EvalRow> rows = p.isSet("object") || p.isSet("objects")
                                          ? objectRows(p.value("object"), p.value("objects"))
                                          : taskList(p.value("tasks"));
    cv::setNumThreads(threads);
    BackendChoice choice;
    choice.grounder = p.value("grounder").toStdString();
    if (auto bad = readGrounderServerOptions(p, choice.server)) return usageError(*bad);
    if (auto bad = readTorchScriptOptions(p, choice.torchscript)) return usageError(*bad);
    if (choice.torchscript.threads == 0) choice.torchscript.threads = threads;
    const PerceptionBackends backends = makePerception(choice);
    const QString dump = p.value("dump");
    if (!dump.isEmpty() && !QDir().mkpath(dump)) throw Error("eval", "cannot create " + dump.toStdString());
    OfflineReasoner reasoner;
    nlohmann::json perTask = nlohmann::json::object();
    std::vector<double> totals;
    double groundSum = 0, segmentSum = 0, liftSum = 0;
    for (const EvalRow& row : rows) {
      const std::string& task = row.name;
      double iouSum = 0, genericSum = 0, minIou = 1, onPartSum = 0;
      nlohmann::json below = nlohmann::json::array();
      // The parts after the first (the microwave's button, the safe's knob), grounded from the
      // text the policy code passes to grasp_part / touch_part ("the button"), in the same view.
      std::map<std::string, LaterPart> later; // by link
      for (int s = firstSeed; s < firstSeed + scenes; ++s) {
        sim::SceneOptions options;
        options.objectFile = row.objectFile;
        sim::SimScene scene(row.task, std::uint64_t(s), options);
        const Frame f = scene.camera().capture();
        const auto parts = scene.object().parts();
        const std::vector<DeclaredPart> declared = scene.declaredParts();
        reasoner.setScene(scene.task(), declared);
        backends.grounder->setDeclaredParts(declared);
        if (parts.empty() || declared.empty()) throw Error("eval", "'" + task + "' declares no functional part");
        // A task's truth is its first part; an object file's the part its instruction names
        // (the one the reasoner describes), or that part's region when it declares one.
        const DeclaredPart& target = row.objectFile.empty()
                                         ? declared.front()
                                         : declared[std::size_t(
                                               std::max(0, OfflineReasoner::namedPart(scene.instruction(), declared)))];
        const Mask truth = truthMask(f, partLabel(target.link, target.region));
        if (truth.count() == 0)
          throw Error("eval", task + " seed " + std::to_string(s) + ": the target part is not visible");
        const std::string text = p.isSet("prompt") ? p.value("prompt").toStdString()
                                                   : reasoner.describePart(f, scene.instruction()).text;
        const Outcome described = perceive(backends, f, text);
        const Outcome generic = perceive(backends, f, kGenericPrompt);
        const double iou = maskIou(described.mask, truth), giou = maskIou(generic.mask, truth);
        iouSum += iou, genericSum += giou, minIou = std::min(minIou, iou);
        Mask wholePart = truthMask(f, target.link); // the link with its region, if it declares one
        if (!target.region.empty())
          for (std::size_t i = 0; i < truth.data.size(); ++i) wholePart.data[i] |= truth.data[i];
        onPartSum += shareOn(described.mask, wholePart);
        if (iou < 0.85) below.push_back(s);
        const double total = described.groundMs + described.segmentMs + described.liftMs;
        totals.push_back(total);
        groundSum += described.groundMs, segmentSum += described.segmentMs, liftSum += described.liftMs;
        if (!dump.isEmpty()) {
          dumpOverlay(dump, task + "_" + std::to_string(s), f, truth, described.mask);
          if (choice.grounder == "embedded") dumpRegions(dump, task + "_" + std::to_string(s), f, text);
        }
        const std::string policy = reasoner.writePolicy(scene.instruction(), {text, {}}).code;
        for (std::size_t k = 1; row.objectFile.empty() && k < parts.size(); ++k) {
          const std::string laterText = policyPartText(parts[k]);
          // Only the parts the policy code grounds by that text (not the pot's fixed handles).
          if (policy.find('"' + laterText + '"') == std::string::npos) continue;
          const Mask laterTruth = truthMask(f, parts[k].link);
          if (laterTruth.count() == 0) continue; // hidden in this view: the policy looks again later
          const Mask laterMask = perceive(backends, f, laterText).mask;
          LaterPart& l = later[parts[k].link];
          l.text = laterText;
          l.add(maskIou(laterMask, laterTruth), s);
          if (!dump.isEmpty()) {
            const std::string name = task + "_" + std::to_string(s) + "_" + parts[k].link;
            dumpOverlay(dump, name, f, laterTruth, laterMask);
            if (choice.grounder == "embedded") dumpRegions(dump, name, f, laterText);
          }
        }
        if (!p.isSet("json"))
          std::cerr << "\r" << task << " seed " << s << ": IoU " << iou << " (generic " << giou << ")      "
                    << std::flush;
      }
      perTask[task] = {{"iou", iouSum / scenes},
                       {"generic_prompt_iou", genericSum / scenes},
                       {"scenes", scenes},
                       {"min_iou", minIou},
                       {"on_part", onPartSum / scenes},
                       {"seeds_below_0_85", below}};
      if (!later.empty()) {
        nlohmann::json out = nlohmann::json::object();
        for (const auto& [link, l] : later) out[link] = l.json();
        perTask[task]["later_parts"] = out;
      }
    }
    std::sort(totals.begin(), totals.end());
    const double n = double(totals.size());
    nlohmann::json timing = {{"threads", threads},
                             {"width", 640},
                             {"height", 480},
                             {"ground_ms_mean", groundSum / n},
                             {"segment_ms_mean", segmentSum / n},
                             {"lift_ms_mean", liftSum / n},
                             {"total_ms_median", totals[totals.size() / 2]},
                             {"total_ms_max", totals.back()}};
    nlohmann::json out = {{"grounder", backends.grounder->name()},
                          {"segmenter", backends.segmenter->name()},
                          {"first_seed", firstSeed},
                          {"tasks", perTask},
                          {"timing", timing}};
    if (p.isSet("json")) {
      std::cout << out.dump() << std::endl;
    } else {
      std::cerr << "\n";
      std::cout << "grounder " << out["grounder"].get<std::string>() << ", seeds " << firstSeed << ".."
                << firstSeed + scenes - 1 << "\n";
      for (const auto& [task, r] : perTask.items()) {
        std::cout << "  " << task << ": IoU " << r["iou"].get<double>() << ", generic prompt "
                  << r["generic_prompt_iou"].get<double>() << ", min " << r["min_iou"].get<double>() << ", on the part "
                  << r["on_part"].get<double>() << "\n";
        if (r.contains("later_parts"))
          for (const auto& [link, l] : r["later_parts"].items())
            std::cout << "    then " << link << " (\"" << l["text"].get<std::string>() << "\"): IoU "
                      << l["iou"].get<double>() << ", min " << l["min_iou"].get<double>() << "\n";
      }
      std::cout << "  ground+segment+lift: median " << timing["total_ms_median"].get<double>() << " ms, max "
                << timing["total_ms_max"].get<double>() << " ms (" << threads << " threads)\n";
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
