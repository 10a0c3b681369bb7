#include "app/AffordanceCommand.h"
#include "app/CommandLine.h"
#include "app/LossPlot.h"

#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartLibrary.h"
#include "core/affordance/PointNet2.h"
#include "core/common/Error.h"

#include <QFileInfo>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

namespace adarpg::cli {
namespace {

std::string summary(const std::vector<LabelledPart>& parts) {
  std::map<std::string, int> per;
  std::size_t points = 0, positives = 0;
  for (const auto& p : parts) {
    ++per[p.category];
    points += p.cloud.size();
    for (auto l : p.labels) positives += l;
  }
  char share[32];
  std::snprintf(share, sizeof share, "%.1f", points ? 100.0 * double(positives) / double(points) : 0.0);
  std::string s = std::to_string(parts.size()) + " samples, " + std::to_string(points) + " points (" + share +
                  "% positive):";
  for (const auto& [c, n] : per) s += " " + c + " " + std::to_string(n);
  return s;
}

} // namespace

int runAffordanceGenerate(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Writes the part library (PLY clouds + JSON annotations) reproducibly from a seed.");
  p.addOptions({{"out", "Output folder.", "DIR"},
                {"seed", "Seed of shapes, poses, views and noise.", "S", "1"},
                {"views", "Single depth-camera views per part.", "N", "4"},
                {"full", "Full-surface samples per part.", "N", "1"},
                {"whole-object", "The baseline's data: each part on its object body."},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  std::uint64_t seed = 0;
  bool ok1 = false, ok2 = false;
  PartLibraryOptions o;
  o.viewsPerPart = p.value("views").toInt(&ok1);
  o.fullPerPart = p.value("full").toInt(&ok2);
  o.wholeObject = p.isSet("whole-object");
  if (!p.isSet("out")) return usageError("--out DIR is required");
  if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
  if (!ok1 || !ok2 || o.viewsPerPart < 0 || o.fullPerPart < 0 || o.viewsPerPart + o.fullPerPart == 0)
    return usageError("--views and --full must be non-negative and not both 0");
  o.seed = seed;
  try {
    const auto parts = generatePartLibrary(o);
    const std::string out = p.value("out").toStdString();
    const std::string note = "adarpg affordance generate --seed " + std::to_string(seed) + " --views " +
                             std::to_string(o.viewsPerPart) + " --full " + std::to_string(o.fullPerPart) +
                             (o.wholeObject ? " --whole-object" : "");
    saveDataset(out, parts, note);
    if (p.isSet("json")) {
      std::size_t points = 0;
      for (const auto& x : parts) points += x.cloud.size();
      std::cout << nlohmann::json{{"out", out},
                                  {"seed", seed},
                                  {"parts", partLibrarySize()},
                                  {"samples", parts.size()},
                                  {"points", points},
                                  {"whole_object", o.wholeObject}}
                       .dump()
                << std::endl;
    } else {
      std::cout << out << ": " << summary(parts) << "\n";
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

int runAffordanceTrain(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Trains the PointNet++ part affordance model (BCE) on the part library.");
  p.addOptions(
      {{"out", "Weights file (checkpointed atomically every epoch).", "FILE", "part_affordance.pt"},
       {"epochs", "Passes over the data.", "N", "8"},
       {"seed", "Seed of the data, the initial weights, shuffling and resampling.", "S", "1"},
       {"data", "Train on a part set written by 'affordance generate' instead of generating one.", "DIR"},
       {"whole-object", "Train the whole-object baseline (parts on their object bodies)."},
       {"views", "Single depth-camera views per part when generating.", "N", "4"},
       {"batch", "Clouds per optimiser step.", "N", "8"},
       {"points", "Points per cloud per step.", "N", "2048"},
       {"lr", "Adam learning rate.", "LR", "0.005"},
       {"pos-weight",
        "Weight of the positive points in the BCE loss: 'balanced' (sqrt(negatives/positives) of the "
        "training set, the same rule for the part model and the baseline) or a number (1: plain BCE).",
        "W", "balanced"},
       {"threads", "Compute threads (libtorch and OpenBLAS); 1 makes runs repeat bit for bit.", "N", "1"},
       {"width", "Layer width multiplier (1: the narrow default; 2: 128-d per-point features as where2act).", "W", "1"},
       {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  std::uint64_t seed = 0;
  bool ok[7] = {};
  TrainingOptions o;
  o.epochs = p.value("epochs").toInt(&ok[0]);
  o.batch = p.value("batch").toInt(&ok[1]);
  o.points = p.value("points").toInt(&ok[2]);
  o.learningRate = p.value("lr").toFloat(&ok[3]);
  const int threads = p.value("threads").toInt(&ok[4]);
  const int views = p.value("views").toInt(&ok[5]);
  PointNet2Config netConfig;
  netConfig.width = p.value("width").toInt(&ok[6]);
  if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
  for (bool b : ok)
    if (!b) return usageError("--epochs, --batch, --points, --lr, --threads, --views and --width must be numbers");
  if (o.epochs < 1 || o.batch < 1 || threads < 1 || views < 0 || !(o.learningRate > 0))
    return usageError("--epochs, --batch, --threads must be positive, --lr > 0");
  if (netConfig.width < 1 || netConfig.width > PointNet2Config::kMaxWidth)
    return usageError(QStringLiteral("--width must be 1 to %1").arg(PointNet2Config::kMaxWidth));
  if (p.value("pos-weight") != "balanced") {
    bool okw = false;
    o.positiveWeight = p.value("pos-weight").toFloat(&okw);
    if (!okw || !(o.positiveWeight > 0) || !std::isfinite(o.positiveWeight))
      return usageError("--pos-weight must be 'balanced' or a positive number");
  }
  o.seed = seed;
  o.checkpoint = p.value("out").toStdString();
  const QFileInfo outInfo(QString::fromStdString(o.checkpoint));
  const QString stem = outInfo.absolutePath() + "/" + outInfo.completeBaseName();
  o.lossCsv = (stem + "_loss.csv").toStdString();
  const QString png = stem + "_loss.png";
  o.progress = [](const std::string& line) { std::cerr << line << std::endl; };
  try {
    const std::string threadLine = setComputeThreads(threads);
    std::cerr << threadLine << "\n";
    std::vector<LabelledPart> parts;
    std::string dataNote;
    if (p.isSet("data")) {
      parts = loadDataset(p.value("data").toStdString());
      dataNote = "data=" + p.value("data").toStdString();
    } else {
      PartLibraryOptions lo;
      lo.seed = seed;
      lo.viewsPerPart = views;
      lo.wholeObject = p.isSet("whole-object");
      parts = generatePartLibrary(lo);
      dataNote = "generated seed=" + std::to_string(seed) + " views=" + std::to_string(views) +
                 (lo.wholeObject ? " whole-object" : " part-only");
    }
    std::cerr << summary(parts) << "\n";
    PointNet2 net(netConfig, seed);
    o.note = "adarpg affordance train: " + dataNote + " width=" + std::to_string(netConfig.width) +
             " batch=" + std::to_string(o.batch) + " points=" + std::to_string(o.points) +
             " lr=" + p.value("lr").toStdString() + " pos-weight=" + p.value("pos-weight").toStdString() +
             " seed=" + std::to_string(seed);
    const TrainingResult r = trainAffordance(net, parts, o);
    writeLossPlot(png, r.stepLoss, r.epochLoss,
                  QString("BCE loss, %1 (%2 epochs)")
                      .arg(p.isSet("whole-object") ? "whole-object baseline" : "part model")
                      .arg(o.epochs));
    if (p.isSet("json")) {
      std::cout << nlohmann::json{{"weights", o.checkpoint},
                                  {"parameters", net.parameterCount()},
                                  {"samples", parts.size()},
                                  {"epochs", o.epochs},
                                  {"positive_weight", r.positiveWeight},
                                  {"steps", r.stepLoss.size()},
                                  {"final_epoch_loss", r.epochLoss.back()},
                                  {"seconds", r.seconds},
                                  {"loss_csv", o.lossCsv},
                                  {"loss_png", png.toStdString()},
                                  {"threads", threadLine}}
                       .dump()
                << std::endl;
    } else {
      std::cout << o.checkpoint << ": " << o.epochs << " epochs, final mean loss " << r.epochLoss.back() << ", "
                << int(r.seconds) << " s\n";
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli

namespace adarpg::cli {

int runAffordanceBench(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription(
      "Inference and training-step time of the PointNet++ affordance network on a synthetic part cloud.");
  p.addOptions({{"points", "Points of the cloud.", "N", "2048"},
                {"threads", "Compute threads (libtorch and OpenBLAS).", "N", "2"},
                {"runs", "Timed runs (after one warm-up).", "N", "10"},
                {"batch", "Clouds per training step.", "N", "8"},
                {"train-steps", "Timed training steps (after one warm-up); 0 times inference only.", "N", "3"},
                {"width", "Layer width multiplier of the network timed (as 'train --width').", "W", "1"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  bool ok1 = false, ok2 = false, ok3 = false, ok4 = false, ok5 = false, ok6 = false;
  const int points = p.value("points").toInt(&ok1), threads = p.value("threads").toInt(&ok2),
            runs = p.value("runs").toInt(&ok3), batch = p.value("batch").toInt(&ok4),
            trainSteps = p.value("train-steps").toInt(&ok5);
  PointNet2Config netConfig;
  netConfig.width = p.value("width").toInt(&ok6);
  if (!ok6 || netConfig.width < 1 || netConfig.width > PointNet2Config::kMaxWidth)
    return usageError(QStringLiteral("--width must be 1 to %1").arg(PointNet2Config::kMaxWidth));
  if (!ok1 || !ok2 || !ok3 || !ok4 || points < 1 || threads < 1 || runs < 1 || batch < 1)
    return usageError("--points, --threads, --runs and --batch must be positive integers");
  if (!ok5 || trainSteps < 0) return usageError("--train-steps must be a non-negative integer");
  try {
    const std::string threadLine = setComputeThreads(threads);
    PartLibraryOptions lo;
    lo.viewsPerPart = 0;
    const auto lib = generatePartLibrary(lo); // full-surface samples
    const LabelledPart& part = lib.front();
    const auto idx = resampleIndices(part.cloud.size(), std::size_t(points), 3);
    const PartCloud cloud = pickPoints(part.cloud, idx);
    std::vector<std::uint8_t> labels;
    for (auto i : idx) labels.push_back(part.labels[std::size_t(i)]);
    PointNet2 net(netConfig);
    using clock = std::chrono::steady_clock;
    auto ms = [](clock::time_point t0) { return std::chrono::duration<double, std::milli>(clock::now() - t0).count(); };
    net.predict({cloud});
    std::vector<double> infer, geometry, network;
    for (int r = 0; r < runs; ++r) {
      const auto t0 = clock::now();
      net.predict({cloud});
      infer.push_back(ms(t0));
      geometry.push_back(net.lastPredictTimings().geometryMs);
      network.push_back(net.lastPredictTimings().networkMs);
    }
    const std::vector<PartCloud> bc(std::size_t(batch), cloud);
    const std::vector<std::vector<std::uint8_t>> bl(std::size_t(batch), labels);
    std::vector<double> train;
    if (trainSteps > 0) net.trainStep(bc, bl, 1e-4f);
    for (int r = 0; r < trainSteps; ++r) {
      const auto t0 = clock::now();
      net.trainStep(bc, bl, 1e-4f);
      train.push_back(ms(t0));
    }
    std::sort(infer.begin(), infer.end());
    std::sort(geometry.begin(), geometry.end());
    std::sort(network.begin(), network.end());
    std::sort(train.begin(), train.end());
    const double inferMs = infer[infer.size() / 2];
    nlohmann::json out{{"points", points},
                       {"threads", threadLine},
                       {"parameters", net.parameterCount()},
                       {"inference_ms_median", inferMs},
                       {"inference_ms_min", infer.front()},
                       {"runs", runs},
                       // the two parts of an inference: sampling and grouping, then the layers
                       {"geometry_ms_median", geometry[geometry.size() / 2]},
                       {"network_ms_median", network[network.size() / 2]}};
    if (!train.empty()) {
      const double stepMs = train[train.size() / 2];
      out["train_step_ms_median"] = stepMs;
      out["train_steps"] = trainSteps;
      out["batch"] = batch;
      out["train_clouds_per_s"] = 1000.0 * batch / stepMs;
    }
    if (p.isSet("json"))
      std::cout << out.dump() << std::endl;
    else
      std::cout << out.dump(2) << "\n";
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
