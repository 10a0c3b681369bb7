// `adarpg affordance eval`: part F1 of the part model against the whole-object baseline on
#include "core/common/FileRead.h"
// the simulator's objects of the seven evaluation tasks (held out from training: the part
// library never sees them).
#include "app/AffordanceCommand.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/Annotation.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartPieces.h"
#include "core/affordance/PartSetEvaluation.h"
#include "core/affordance/PointNet2.h"
#include "core/affordance/PointNetAffordance.h"
#include "core/common/Error.h"
#include "core/geometry/PartCloud.h"
#include "sim/objects/ArticulatedObject.h"

#include <QCryptographicHash>
#include <QFile>
#include <QSaveFile>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <iostream>

namespace adarpg::cli {
namespace {

const std::vector<std::string> kEvaluationTasks{"bottle", "pen", "pressure_cooker", "coffee_machine", "window",
                                                "door",   "lamp"};

std::string describeWeights(const std::string& path) {
  QByteArray bytes;
  try {
    bytes = QByteArray::fromStdString(readRegularFile(path, kMaxWeightsFileBytes, "a weights file", "affordance"));
  } catch (const Error&) {
    return path; // the load that follows names the problem
  }
  return path + " sha256:" + QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex().left(16).toStdString();
}

Mask maskOf(const Frame& f, const std::vector<std::int32_t>& ids) {
  Mask m;
  m.width = f.width;
  m.height = f.height;
  m.data.assign(std::size_t(f.width) * f.height, 0);
  for (std::size_t i = 0; i < m.data.size(); ++i)
    m.data[i] = std::find(ids.begin(), ids.end(), f.linkIds[i]) != ids.end();
  return m;
}

/// A test part: the part cloud cropped with its ground-truth mask (one per piece of a link
/// in several pieces), labelled by the annotation algorithm from the object's declared
/// surface; and the whole-object cloud (the part's points first, then the rest of the
/// object) for the baseline.
struct TestPart {
  LabelledPart part;
  PartCloud whole;
  std::vector<std::uint8_t> wholeMask;
};

std::vector<TestPart> testParts(const std::string& task, std::uint64_t seed) {
  sim::SimScene scene(task, seed);
  const Frame f = scene.camera().capture();
  std::vector<TestPart> out;
  for (const auto& fp : scene.object().parts()) {
    const std::int32_t id = f.linkIdOf("/" + fp.link);
    if (id < 0) continue;
    std::string prefix;
    for (const auto& l : f.labels)
      if (l.id == id) prefix = l.name.substr(0, l.name.find('/') + 1);
    std::vector<std::int32_t> body;
    for (const auto& l : f.labels)
      if (l.id != id && !prefix.empty() && l.name.rfind(prefix, 0) == 0) body.push_back(l.id);
    const Mask pm = maskOf(f, {id});
    if (pm.count() < 20) continue; // declared but (nearly) hidden from this camera
    LabelledPart link;
    try {
      link.cloud = backProject(f, pm);
    } catch (const Error&) {
      continue; // no depth on the part
    }
    const sim::PartGeometry g = scene.object().partGeometry(fp.link);
    link.category = task;
    link.kind = fp.kind;
    link.source = "sim:" + task + ":seed=" + std::to_string(seed) + ":" + fp.link;
    link.box.pose = g.T_world_link.cast<float>();
    link.box.local = g.localBox.cast<float>();
    link.surface.normal = g.worldNormal().cast<float>();
    link.surface.offset = float(g.worldOffset());
    PartCloud bodyCloud;
    const Mask bm = maskOf(f, body);
    if (bm.count() > 0) {
      try {
        bodyCloud = backProject(f, bm);
      } catch (const Error&) {
        // no depth on the body: the baseline sees the part alone
      }
    }
    // A link of several disjoint pieces (a pot's two fixed handles) is one test part per
    // piece; for the baseline the other pieces belong to the object around it. Only pieces
    // of at least a fifth of the points count: a strip of a knob's top seen past its own
    // fin is occlusion, not a second part; nor is a piece off the affordance surface (a
    // knob's back plate seen apart from it), which stays with its part (splitIntoPieces).
    std::vector<int> pieceOf;
    std::vector<LabelledPart> pieces = splitIntoPieces(link, 0.01f, std::max<std::size_t>(20, link.cloud.size() / 5),
                                                       &pieceOf);
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      TestPart t;
      t.part = std::move(pieces[k]);
      annotateInPlace(t.part);
      t.whole = t.part.cloud;
      t.wholeMask.assign(t.part.cloud.size(), 1);
      if (pieces.size() > 1)
        for (std::size_t i = 0; i < link.cloud.size(); ++i)
          if (pieceOf[i] != int(k)) {
            t.whole.points.push_back(link.cloud.points[i]);
            t.whole.normals.push_back(link.cloud.normals[i]);
          }
      t.whole.points.insert(t.whole.points.end(), bodyCloud.points.begin(), bodyCloud.points.end());
      t.whole.normals.insert(t.whole.normals.end(), bodyCloud.normals.begin(), bodyCloud.normals.end());
      t.wholeMask.resize(t.whole.size(), 0);
      out.push_back(std::move(t));
    }
  }
  return out;
}

/// Writes the per-part scores of a dump atomically.
void writeScores(const std::string& path, const nlohmann::json& scores) {
  const std::string text = scores.dump();
  QSaveFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::WriteOnly) || f.write(text.data(), qint64(text.size())) != qint64(text.size()) || !f.commit())
    throw Error("eval", "cannot write '" + path + "'");
}

nlohmann::json categoriesJson(const PartSetF1& r) {
  nlohmann::json cats = nlohmann::json::object();
  for (const auto& [c, f] : r.categories)
    cats[c] = {
        {"f1", f.counts.f1()}, {"samples", f.samples}, {"tp", f.counts.tp}, {"fp", f.counts.fp}, {"fn", f.counts.fn}};
  return cats;
}

/// `eval --data DIR --weights A --weights B ...`: every model on the same part set, per category
/// side by side (whole-object parts, if any, scored by the baseline for all of them alike).
int compareOnPartSet(const QCommandLineParser& p, const std::vector<LabelledPart>& set, const QStringList& weights,
                     PointNetAffordance& wholeModel) {
  std::vector<PartSetF1> results;
  nlohmann::json models = nlohmann::json::array();
  for (const QString& w : weights) {
    PointNetAffordance model(w.toStdString());
    results.push_back(evaluatePartSet(set, model, &wholeModel));
    models.push_back({{"weights", describeWeights(model.weightsFile())},
                      {"f1", results.back().all.f1()},
                      {"samples", results.back().samples},
                      {"categories", categoriesJson(results.back())}});
  }
  if (p.isSet("json")) {
    const nlohmann::json out{{"data", p.value("data").toStdString()}, {"threshold", 0.5}, {"models", models}};
    std::cout << out.dump() << std::endl;
    return 0;
  }
  for (int k = 0; k < weights.size(); ++k)
    std::cout << "model " << k + 1 << ": " << models[std::size_t(k)]["weights"].get<std::string>() << "\n";
  std::printf("%-20s %6s", "category", "parts");
  for (int k = 0; k < weights.size(); ++k) std::printf(" %8s", ("F1 " + std::to_string(k + 1)).c_str());
  std::printf("\n");
  const auto row = [&](const std::string& name, int samples, const std::function<double(const PartSetF1&)>& f1) {
    std::printf("%-20s %6d", name.c_str(), samples);
    for (const PartSetF1& r : results) std::printf(" %8.3f", f1(r));
    std::printf("\n");
  };
  for (const auto& [c, f] : results.front().categories)
    row(c, f.samples, [&c = c](const PartSetF1& r) { return r.categories.at(c).counts.f1(); });
  row("all", results.front().samples, [](const PartSetF1& r) { return r.all.f1(); });
  return 0;
}

} // namespace

int runAffordanceEval(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "Per-task point F1 (threshold 0.5) of the part model and the whole-object baseline on the simulator's objects.");
  p.addOptions({{"weights", "Part model weights; with --data, give it more than once to compare models side by side.",
                 "FILE", kPartWeightsResource},
                {"baseline-weights", "Whole-object baseline weights.", "FILE", kWholeObjectWeightsResource},
                {"scenes", "Scenes (seeds) per task.", "N", "10"},
                {"first-seed", "First seed.", "S", "1000"},
                {"threads", "Compute threads.", "N", "2"},
                {"dump",
                 "Also write the test parts (DIR/TASK: the dataset format, plus scores.json with both models' "
                 "per-point scores) to DIR; "
                 "with --data, the set and its scores to DIR.",
                 "DIR"},
                {"data",
                 "Instead: per-category F1 on a part set written by 'affordance generate' (the part model on part-only "
                 "sets, the baseline on whole-object sets, scored on the part's points).",
                 "DIR"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  bool ok1 = false, ok2 = false, ok3 = false;
  const int scenes = p.value("scenes").toInt(&ok1), firstSeed = p.value("first-seed").toInt(&ok2),
            threads = p.value("threads").toInt(&ok3);
  if (!ok1 || scenes < 1) return usageError("--scenes must be a positive integer");
  if (!ok2 || firstSeed < 0) return usageError("--first-seed must be a non-negative integer");
  if (!ok3 || threads < 1) return usageError("--threads must be a positive integer");
  const QStringList weights = p.values("weights");
  if (weights.size() > 1 && !p.isSet("data"))
    return usageError("several --weights are compared on a part set: give --data DIR");
  if (weights.size() > 1 && p.isSet("dump")) return usageError("--dump writes the scores of one --weights");
  try {
    const std::string threadLine = setComputeThreads(threads);
    PointNetAffordance partModel(weights.front().toStdString());
    PointNetAffordance wholeModel(p.value("baseline-weights").toStdString());
    if (p.isSet("data")) {
      const std::vector<LabelledPart> set = loadDataset(p.value("data").toStdString());
      if (weights.size() > 1) return compareOnPartSet(p, set, weights, wholeModel);
      std::vector<std::vector<float>> scores;
      const PartSetF1 r = evaluatePartSet(set, partModel, &wholeModel, 0.5f, p.isSet("dump") ? &scores : nullptr);
      bool wholeSet = false;
      for (const auto& lp : set) wholeSet = wholeSet || !lp.partMask.empty();
      if (p.isSet("dump")) {
        const std::string dir = p.value("dump").toStdString();
        nlohmann::json dumpedScores = nlohmann::json::array();
        for (std::size_t k = 0; k < set.size(); ++k)
          dumpedScores.push_back({{"source", set[k].source}, {"scores", scores[k]}});
        saveDataset(dir, set, "adarpg affordance eval of " + p.value("data").toStdString());
        writeScores(dir + "/scores.json", dumpedScores);
      }
      const nlohmann::json out{{"data", p.value("data").toStdString()},
                               {"categories", categoriesJson(r)},
                               {"weights", describeWeights((wholeSet ? wholeModel : partModel).weightsFile())},
                               {"threshold", 0.5}};
      if (p.isSet("json"))
        std::cout << out.dump() << std::endl;
      else
        std::cout << out.dump(2) << "\n";
      return 0;
    }
    nlohmann::json tasks = nlohmann::json::object(), missing = nlohmann::json::array();
    const auto& simulated = sim::simulatedTasks();
    double scoreMs = 0;
    int scored = 0;
    for (const auto& task : kEvaluationTasks) {
      if (std::find(simulated.begin(), simulated.end(), task) == simulated.end()) {
        missing.push_back(task);
        continue;
      }
      std::vector<LabelledPart> dumped;
      nlohmann::json dumpedScores = nlohmann::json::array();
      F1Counts part, whole;
      std::size_t points = 0, positives = 0;
      int parts = 0;
      for (int s = 0; s < scenes; ++s) {
        for (const TestPart& t : testParts(task, std::uint64_t(firstSeed + s))) {
          const auto t0 = std::chrono::steady_clock::now();
          const std::vector<float> scores = partModel.score(t.part.cloud);
          part.add(scores, t.part.labels);
          scoreMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
          ++scored;
          std::vector<std::uint8_t> wholeLabels(t.whole.size(), 0);
          std::copy(t.part.labels.begin(), t.part.labels.end(), wholeLabels.begin());
          const std::vector<float> wholeScores = wholeModel.score(t.whole);
          whole.add(wholeScores, wholeLabels, 0.5f, &t.wholeMask);
          if (p.isSet("dump")) {
            dumped.push_back(t.part);
            dumpedScores.push_back(
                {{"source", t.part.source},
                 {"part", scores},
                 {"whole_object",
                  std::vector<float>(wholeScores.begin(), wholeScores.begin() + std::ptrdiff_t(t.part.cloud.size()))}});
          }
          points += t.part.cloud.size();
          positives += std::size_t(std::count(t.part.labels.begin(), t.part.labels.end(), std::uint8_t(1)));
          ++parts;
        }
        std::cerr << "\r" << task << ": scene " << s + 1 << "/" << scenes << std::flush;
      }
      std::cerr << "\n";
      if (p.isSet("dump")) {
        const std::string dir = p.value("dump").toStdString() + "/" + task;
        saveDataset(dir, dumped, "adarpg affordance eval test parts of " + task);
        writeScores(dir + "/scores.json", dumpedScores);
      }
      tasks[task] = {{"part_f1", part.f1()},
                     {"whole_object_f1", whole.f1()},
                     {"points", points},
                     {"positives", positives},
                     {"parts", parts}};
    }
    const nlohmann::json out{{"tasks", tasks},
                             {"missing_tasks", missing},
                             {"weights", describeWeights(partModel.weightsFile())},
                             {"baseline_weights", describeWeights(wholeModel.weightsFile())},
                             {"threshold", 0.5},
                             {"scenes_per_task", scenes},
                             {"first_seed", firstSeed},
                             {"mean_score_ms", scored ? scoreMs / scored : 0.0},
                             {"threads", threadLine}};
    if (p.isSet("json")) {
      std::cout << out.dump() << std::endl;
    } else {
      for (const auto& [task, v] : tasks.items())
        std::cout << task << ": part F1 " << v["part_f1"].get<double>() << ", whole-object F1 "
                  << v["whole_object_f1"].get<double>() << " (" << v["points"].get<std::size_t>() << " points)\n";
      for (const auto& m : missing) std::cout << m.get<std::string>() << ": not simulated yet\n";
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
