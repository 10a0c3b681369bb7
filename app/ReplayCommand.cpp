#include "app/ReplayCommand.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/common/PrintableText.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeFolder.h"
#include "core/episode/EpisodeJson.h"
#include "core/episode/EpisodeRerun.h"

#include <QCommandLineParser>
#include <QDir>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace adarpg::cli {
namespace {

/// The backends the record was made with. Records written by `adarpg episode` name them in
/// "configuration"; older ones only by the implementation names in "backends".
BackendChoice choiceOf(const EpisodeRecord& rec) {
  BackendChoice c;
  c.variant = rec.variant;
  auto pick = [&](const char* key, const std::string& fallback) {
    const auto it = rec.configuration.find(key);
    if (it != rec.configuration.end()) return it->second;
    const auto b = rec.backends.find(key);
    return b != rec.backends.end() ? b->second : fallback;
  };
  c.grounder = pick("grounder", "oracle");
  // The recorded description and code are replayed as given, so no language model is asked:
  // the offline reasoner only stands by in case the record has no description at all.
  c.reasoner = "offline";
  return c;
}

double maskIou(const Mask& a, const Mask& b) {
  if (a.data.size() != b.data.size() || a.data.empty()) return 0;
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) {
    inter += a.data[i] && b.data[i];
    uni += a.data[i] || b.data[i];
  }
  return uni ? double(inter) / double(uni) : 1.0;
}

double samePixels(const Frame& a, const Frame& b) {
  if (a.rgb.size() != b.rgb.size() || a.rgb.empty()) return 0;
  std::size_t same = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size(); i += 3)
    same += a.rgb[i] == b.rgb[i] && a.rgb[i + 1] == b.rgb[i + 1] && a.rgb[i + 2] == b.rgb[i + 2];
  return double(same) / double(a.rgb.size() / 3);
}

nlohmann::json verdictJson(const EpisodeRecord& r) {
  if (!r.verdict) return nullptr;
  return {{"success", r.verdict->success}, {"quantity", r.verdict->quantity}, {"value", r.verdict->progress}};
}

} // namespace

int runReplay(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Re-run a recorded episode (task, seed, backends, recorded description and code) "
                              "in a fresh simulated scene and compare its verdict with the recorded one.");
  p.addPositionalArgument("DIR", "Episode record folder (written by adarpg episode --out).");
  p.addOptions({{"out", "Write the re-run's record folder (with its re-rendered images) here.", "DIR2"},
                {"python", "Interpreter for the policy sandbox.", "PATH"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  if (p.positionalArguments().size() != 1) return usageError("replay needs one record folder DIR");
  const QString dir = p.positionalArguments().front();
  try {
    const EpisodeRecord recorded = readEpisodeFolder(dir.toStdString());
    BackendChoice choice = choiceOf(recorded);
    choice.python = p.value("python").toStdString();
    const EpisodeConfig cfg = rerunConfig(recorded, {});
    sim::SceneOptions sceneOptions; // a record of an object file's episode names that file
    if (const auto it = recorded.configuration.find("object"); it != recorded.configuration.end())
      sceneOptions.objectFile = it->second;
    sim::SimScene scene(recorded.task, recorded.seed, sceneOptions);
    Episode episode(scene, makeBackends(choice), cfg);
    episode.runToEnd();
    EpisodeRecord rec = episode.record();
    rec.configuration = recorded.configuration;
    rec.configuration["replay_of"] = QDir(dir).absolutePath().toStdString();
    if (p.isSet("out")) writeEpisodeFolder(rec, p.value("out").toStdString());

    // Judged both times with the same outcome, or (an episode that ended before judging) ended
    // both times at the same stage.
    const bool matches = recorded.verdict && rec.verdict
                             ? recorded.verdict->success == rec.verdict->success
                             : !recorded.verdict && !rec.verdict && recorded.errorStage == rec.errorStage;
    const nlohmann::json j = {
        {"record", dir.toStdString()},
        {"task", rec.task},
        {"seed", rec.seed},
        {"variant", toString(rec.variant)},
        {"backends", rec.backends},
        {"recorded", verdictJson(recorded)},
        {"replayed", verdictJson(rec)},
        {"verdict_matches", matches},
        // null where the record has no image or mask to compare with
        {"same_image_pixels",
         recorded.frame.rgb.empty() ? nlohmann::json(nullptr) : nlohmann::json(samePixels(recorded.frame, rec.frame))},
        {"mask_iou",
         recorded.mask.data.empty() ? nlohmann::json(nullptr) : nlohmann::json(maskIou(recorded.mask, rec.mask))},
        {"skill_calls", {{"recorded", recorded.skillEvents.size()}, {"replayed", rec.skillEvents.size()}}},
        {"error", rec.error.empty() ? nlohmann::json(nullptr) : nlohmann::json(rec.errorStage + ": " + rec.error)},
        {"out", p.isSet("out") ? nlohmann::json(p.value("out").toStdString()) : nlohmann::json(nullptr)}};
    if (p.isSet("json")) {
      std::cout << j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) << std::endl;
    } else {
      std::cout << "replayed " << printable(rec.task) << " seed " << rec.seed << " from "
                << printable(dir.toStdString()) << "\n"
                << "  recorded: "
                << printable(j["recorded"].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace))
                << "\n  replayed: "
                << printable(j["replayed"].dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) << "\n";
      const auto measure = [](const nlohmann::json& v) {
        return v.is_null() ? std::string("none recorded") : std::to_string(v.get<double>());
      };
      std::printf("  identical image pixels %s, mask IoU %s, skill calls %zu -> %zu\n",
                  measure(j["same_image_pixels"]).c_str(), measure(j["mask_iou"]).c_str(), recorded.skillEvents.size(),
                  rec.skillEvents.size());
      std::cout << (matches ? "verdict matches\n" : "VERDICT DIFFERS\n");
    }
    if (rec.infrastructureFailure) {
      std::cerr << "adarpg: the replay could not run: " << printable(rec.errorStage) << ": " << printable(rec.error)
                << "\n";
      return 3;
    }
    return matches ? 0 : 1;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << printable(e.stage()) << ": " << printable(e.what()) << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
