#include "app/PerceiveCommand.h"
#include "app/CommandLine.h"

#include "core/common/Error.h"
#include "core/episode/EpisodeFolder.h"
#include "core/episode/EpisodeJson.h"
#include "core/episode/FramePerception.h"
#include "core/geometry/FrameFolder.h"

#include <QCommandLineParser>
#include <QFileInfo>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numeric>

namespace adarpg::cli {
namespace {

void printHuman(const EpisodeRecord& r) {
  for (const auto& [stage, name] : r.backends) std::cout << "  " << stage << ": " << name << "\n";
  for (const auto& t : r.timings) std::printf("  stage %-9s %8.1f ms\n", toString(t.stage), t.ms);
  std::cout << "description: " << r.description.text << "\n";
  if (!r.boxes.empty()) {
    const Box& b = r.boxes.front();
    std::printf("best box: (%.0f, %.0f)-(%.0f, %.0f), score %.3f, of %zu\n", b.x0, b.y0, b.x1, b.y1, b.score,
                r.boxes.size());
  }
  if (r.mask.width > 0) std::printf("mask: %zu pixels\n", r.mask.count());
  if (r.cloud.size() > 0) std::printf("part cloud: %zu points\n", r.cloud.size());
  if (!r.scores.empty()) {
    const float mean = std::accumulate(r.scores.begin(), r.scores.end(), 0.0f) / float(r.scores.size());
    std::printf("affordance: mean %.3f, max %.3f\n", mean, *std::max_element(r.scores.begin(), r.scores.end()));
  }
  if (!r.error.empty()) std::cout << "error in " << r.errorStage << ": " << r.error << "\n";
}

} // namespace

int runPerceive(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Describe, ground, segment, lift and afford on a captured frame folder.");
  p.addOptions({{"frame", "Frame folder (rgb.png, depth.png, camera.json; or a TUM / Open3D folder).", "DIR"},
                {"description", "Part description to ground (skips the describe stage).", "TEXT"},
                {"instruction", "Instruction the reasoner describes the part for, e.g. 'open the bottle'.", "TEXT"},
                {"reasoner", "offline or openai (describes the part when no --description is given).", "R", "offline"},
                {"grounder", "embedded, oracle, torchscript or http.", "G", "embedded"},
                {"variant", "full, no-prompt or no-affordance.", "V", "full"},
                {"affordance-weights", "Part affordance weights (default: the embedded ones).", "FILE"},
                {"llm-base-url", "OpenAI-compatible server (default $OPENAI_BASE_URL).", "URL"},
                {"llm-model", "Model name.", "NAME", "gpt-4o"},
                {"out", "Write the record folder (overlay, part cloud, scores) here.", "DIR"},
                {"json", "Print one JSON object on stdout."}});
  addGrounderServerOptions(p);
  addTorchScriptOptions(p);
  if (auto done = parseCommand(p, args)) return *done;
  if (!p.isSet("frame")) return usageError("perceive needs --frame DIR");
  if (!p.isSet("description") && !p.isSet("instruction"))
    return usageError("perceive needs --description TEXT, or --instruction TEXT for the reasoner to describe the part");
  if (p.isSet("description") && p.value("description").trimmed().isEmpty()) return usageError("--description is empty");
  try {
    BackendChoice choice;
    choice.reasoner = p.value("reasoner").toStdString();
    choice.grounder = p.value("grounder").toStdString();
    if (auto bad = readGrounderServerOptions(p, choice.server)) return usageError(*bad);
    if (auto bad = readTorchScriptOptions(p, choice.torchscript)) return usageError(*bad);
    choice.variant = parseVariant(p.value("variant").toStdString());
    choice.affordanceWeights = p.value("affordance-weights").toStdString();
    choice.llm.baseUrl = p.value("llm-base-url").toStdString();
    choice.llm.model = p.value("llm-model").toStdString();
    // The frame first: a broken folder is named before any backend is loaded.
    const std::string dir = p.value("frame").toStdString();
    Frame frame = readFrameFolder(dir);
    EpisodeConfig cfg;
    cfg.variant = choice.variant;
    if (p.isSet("description")) {
      cfg.description = PartDescription{p.value("description").toStdString(), {}};
      cfg.givenBy["describe"] = "operator";
    }
    const Backends backends = makeBackends(choice);
    FrameEnvironment env(std::move(frame), p.value("instruction").toStdString(),
                         "frame-folder:" + QFileInfo(p.value("frame")).absoluteFilePath().toStdString());
    EpisodeRecord rec = perceiveFrame(env, backends, cfg);
    rec.configuration = {{"reasoner", choice.reasoner},
                         {"grounder", choice.grounder},
                         {"variant", toString(choice.variant)},
                         {"frame", QFileInfo(p.value("frame")).absoluteFilePath().toStdString()}};
    if (p.isSet("out")) writeEpisodeFolder(rec, p.value("out").toStdString());
    if (p.isSet("json"))
      std::cout << episodeJson(rec) << std::endl;
    else
      printHuman(rec);
    if (rec.error.empty()) return 0;
    std::cerr << "adarpg: perceive: " << rec.errorStage << ": " << rec.error << "\n";
    return rec.infrastructureFailure ? 3 : 1;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
