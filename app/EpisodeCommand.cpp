#include "EpisodeCommand.h"

#include "SimScene.h"
#include "common/Error.h"
#include "episode/BackendFactory.h"
#include "episode/EpisodeJson.h"

#include <QCommandLineParser>
#include <QFile>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace adarpg::cli {
namespace {

int usageError(const QString& message) {
  std::cerr << "adarpg: " << message.toStdString() << "\n";
  return 2;
}

std::string readText(const QString& path, const char* what) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly))
    throw Error("config", std::string("cannot read ") + what + " " + path.toStdString() + ": " +
                              f.errorString().toStdString());
  return f.readAll().toStdString();
}

void printHuman(const EpisodeRecord& r) {
  std::cout << "task " << r.task << ", seed " << r.seed << ", variant " << toString(r.variant) << "\n";
  for (const auto& [stage, name] : r.backends) std::cout << "  " << stage << ": " << name << "\n";
  for (const auto& t : r.timings) std::printf("  stage %-9s %8.1f ms\n", toString(t.stage), t.ms);
  for (const auto& e : r.skillEvents)
    std::cout << "  line " << e.call.line << " " << e.call.name << (e.call.name == "rotate_part" ? (e.call.flag ? "(cw)" : "(ccw)") : "")
              << " -> " << (e.result ? "True" : "False") << "  [" << e.note << "]\n";
  if (!r.error.empty()) std::cout << "  error in " << r.errorStage << ": " << r.error << "\n";
  if (r.verdict)
    std::cout << "result (judged by the simulator): " << (r.verdict->success ? "SUCCESS" : "FAILURE") << ", "
              << r.verdict->quantity << " = " << r.verdict->progress << " (needs > " << r.verdict->threshold << ")\n"
              << "  hidden mechanism: " << r.verdict->mechanism << "\n";
}

} // namespace

int runEpisode(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Run one episode headless and print its record.");
  p.addOptions({{"task", "Task name.", "T", "bottle"},
                {"seed", "Seed of the scene.", "S", "0"},
                {"variant", "full, no-prompt or no-affordance.", "V", "no-affordance"},
                {"reasoner", "offline or openai.", "R", "offline"},
                {"grounder", "embedded, oracle, torchscript or http.", "G", "oracle"},
                {"policy-file", "Run this Python policy instead of generating one.", "F"},
                {"out", "Write the episode record folder here.", "DIR"},
                {"python", "Interpreter for the policy sandbox.", "PATH"},
                {"json", "Print one JSON object on stdout."}});
  p.addHelpOption();
  if (!p.parse(args)) return usageError(p.errorText());
  if (p.isSet("help")) {
    std::cout << p.helpText().toStdString();
    return 0;
  }
  try {
    bool okSeed = false;
    const qulonglong seed = p.value("seed").toULongLong(&okSeed);
    if (!okSeed) return usageError("--seed must be a non-negative integer");
    BackendChoice choice;
    choice.reasoner = p.value("reasoner").toStdString();
    choice.grounder = p.value("grounder").toStdString();
    choice.variant = parseVariant(p.value("variant").toStdString());
    choice.python = p.value("python").toStdString();
    EpisodeConfig cfg;
    cfg.seed = seed;
    cfg.variant = choice.variant;
    if (p.isSet("policy-file")) cfg.policyCode = readText(p.value("policy-file"), "policy file");
    Backends backends = makeBackends(choice);
    sim::SimScene scene(p.value("task").toStdString(), seed);
    Episode episode(scene, backends, cfg);
    episode.runToEnd();
    const EpisodeRecord& rec = episode.record();
    if (p.isSet("out")) writeEpisodeFolder(rec, p.value("out").toStdString());
    if (p.isSet("json")) std::cout << episodeJson(rec) << std::endl;
    else printHuman(rec);
    if (rec.infrastructureFailure) {
      std::cerr << "adarpg: the episode could not run: " << rec.errorStage << ": " << rec.error << "\n";
      return 3;
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

int runPolicyCheck(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Check a policy file against the sandbox's allow-lists.");
  p.addPositionalArgument("file", "Python policy file.");
  p.addOptions({{"json", "Print one JSON object on stdout."}, {"python", "Interpreter.", "PATH"}});
  if (!p.parse(args)) return usageError(p.errorText());
  if (p.positionalArguments().size() != 1) return usageError("policy check needs one FILE");
  try {
    const std::string code = readText(p.positionalArguments().front(), "policy file");
    PolicyRunner runner(p.value("python").toStdString());
    const auto issues = runner.check(code);
    if (p.isSet("json")) {
      nlohmann::json j = {{"ok", issues.empty()}, {"errors", nlohmann::json::array()}};
      for (const auto& i : issues) j["errors"].push_back({{"line", i.line}, {"message", i.message}});
      std::cout << j.dump() << std::endl;
    } else {
      for (const auto& i : issues) std::cout << "line " << i.line << ": " << i.message << "\n";
      std::cout << (issues.empty() ? "ok\n" : "rejected\n");
    }
    return issues.empty() ? 0 : 1;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.what() << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
