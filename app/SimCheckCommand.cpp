#include "app/SimCheckCommand.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"

#include <QCommandLineParser>
#include <QFile>
#include <nlohmann/json.hpp>

#include <iostream>

namespace adarpg::cli {
namespace {

/// The policy code of `kind` for `task`: "oracle" is the adaptive policy of the embedded
/// reasoner, "naive" one fixed strategy that ignores feedback.
std::string policyFor(const std::string& task, const std::string& kind) {
  const QString path = kind == "oracle" ? QString(":/policies/%1.py").arg(QString::fromStdString(task))
                                        : QString(":/sim_policies/%1_naive.py").arg(QString::fromStdString(task));
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("config", "no " + kind + " policy for task '" + task + "' (" + path.toStdString() + ")");
  return f.readAll().toStdString();
}

} // namespace

int runSimCheck(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Success rate of the oracle or the naive policy with oracle perception.");
  p.addOptions(
      {{"task", "Task name.", "T", "bottle"},
       {"policy", "oracle (adaptive, reads feedback) or naive (fixed, ignores it).", "P", "oracle"},
       {"episodes", "Seeds 0..N-1.", "N", "40"},
       {"object", "Object file on disk to build instead of the task's own (its task picks the policy).", "FILE"},
       {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  bool ok = false;
  const int episodes = p.value("episodes").toInt(&ok);
  std::string task = p.value("task").toStdString();
  const std::string kind = p.value("policy").toStdString();
  sim::SceneOptions sceneOptions;
  sceneOptions.objectFile = p.value("object").toStdString();
  if (!ok || episodes < 1) return usageError("--episodes must be a positive integer");
  if (kind != "oracle" && kind != "naive") return usageError("--policy must be oracle or naive");
  try {
    if (auto bad = readObjectTask(p, "task", task)) return usageError(*bad);
    BackendChoice choice; // oracle grounding, uniform affordance: perception is not under test
    choice.grounder = "oracle";
    choice.variant = Variant::NoAffordance;
    Backends backends = makeBackends(choice);
    EpisodeConfig cfg;
    cfg.variant = choice.variant;
    cfg.policyCode = policyFor(task, kind);
    cfg.policyCodeSource = "sim-check " + kind;
    int successes = 0;
    nlohmann::json failures = nlohmann::json::object();
    for (int s = 0; s < episodes; ++s) {
      sim::SimScene scene(task, std::uint64_t(s), sceneOptions);
      cfg.seed = std::uint64_t(s);
      Episode ep(scene, backends, cfg);
      ep.runToEnd();
      const EpisodeRecord& r = ep.record();
      if (r.infrastructureFailure) throw Error(r.errorStage, r.error);
      if (r.success())
        ++successes;
      else
        failures[std::to_string(s)] = r.error.empty() ? r.verdict->mechanism : r.errorStage + ": " + r.error;
      if (!p.isSet("json"))
        std::cerr << "\rseed " << s + 1 << "/" << episodes << ": " << successes << " opened" << std::flush;
    }
    const double rate = double(successes) / episodes;
    if (p.isSet("json")) {
      std::cout << nlohmann::json{{"task", task},
                                  {"policy", kind},
                                  {"episodes", episodes},
                                  {"successes", successes},
                                  {"rate", rate},
                                  {"perception", "oracle"},
                                  {"object", sceneOptions.objectFile.empty() ? ":/objects/" + task + ".json"
                                                                             : sceneOptions.objectFile},
                                  {"failures", failures}}
                       .dump()
                << std::endl;
    } else {
      std::cerr << "\n";
      std::cout << task << ", " << kind << " policy, oracle perception: " << successes << "/" << episodes
                << " opened (rate " << rate << ", judged by the simulator)\n";
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
