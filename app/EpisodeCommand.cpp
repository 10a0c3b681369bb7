#include "app/EpisodeCommand.h"
#include "core/common/FileRead.h"
#include "app/CommandLine.h"
#include "app/RobotOptions.h"
#include "app/RobotServerCommand.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/common/FileRead.h"
#include "core/common/PrintableText.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeJson.h"
#include "core/policy/PolicyBench.h"
#include "core/robot/RobotBridgeEnvironment.h"
#include "core/policy/PolicySource.h"

#include <QCommandLineParser>
#include <QFile>
#include <QFileInfo>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>

namespace adarpg::cli {
namespace {

// A policy is a short program: a bigger file, or anything but a regular file (a FIFO, a
// device such as /dev/zero, which never ends), is refused unread; its bytes are decoded once,
// here, as Python would read the file.
std::string readPolicyFile(const QString& path) {
  const std::string name = path.toStdString();
  return decodePolicySource(readRegularFile(name, kMaxPolicyFileBytes, "a policy file", "config"),
                            "policy file " + name);
}

// Everything below but the numbers comes from the policy, a model, a backend or a file:
// printed through printable(), so a control sequence in it is shown, never obeyed.
void printHuman(const EpisodeRecord& r) {
  std::cout << "task " << printable(r.task) << ", seed " << r.seed << ", variant " << toString(r.variant) << "\n";
  for (const auto& [stage, name] : r.backends) std::cout << "  " << printable(stage) << ": " << printable(name) << "\n";
  for (const auto& t : r.timings) std::printf("  stage %-9s %8.1f ms\n", toString(t.stage), t.ms);
  std::cout << std::flush;
  for (const auto& e : r.skillEvents)
    std::cout << "  line " << e.call.line << " " << printable(e.call.name)
              << (e.call.name == "rotate_part" ? (e.call.flag ? "(cw)" : "(ccw)") : "") << " -> "
              << (e.result ? "True" : "False") << "  [" << printable(e.note) << "]\n";
  if (!r.error.empty()) std::cout << "  error in " << printable(r.errorStage) << ": " << printable(r.error) << "\n";
  if (r.verdict)
    std::cout << "result (judged by the simulator): " << (r.verdict->success ? "SUCCESS" : "FAILURE") << ", "
              << printable(r.verdict->quantity) << " = " << r.verdict->progress << " (needs > " << r.verdict->threshold
              << ")\n"
              << "  hidden mechanism: " << printable(r.verdict->mechanism) << "\n";
}

} // namespace

int runEpisode(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Run one episode headless and print its record.");
  p.addOptions(
      {{"task", "Task name.", "T", "bottle"},
       {"seed", "Seed of the scene.", "S", "0"},
       {"variant", "full, no-prompt or no-affordance.", "V", "full"},
       {"affordance-weights", "Part affordance weights for full and no-prompt (default: the embedded ones).", "FILE"},
       {"reasoner", "offline or openai.", "R", "offline"},
       {"grounder", "embedded, oracle, torchscript or http.", "G", "embedded"},
       {"policy-file", "Run this Python policy instead of generating one.", "F"},
       {"object", "Object file on disk to build instead of the task's own (its task names the episode).", "FILE"},
       {"out", "Write the episode record folder here.", "DIR"},
       {"robot",
        "Run the episode through a robot bridge server at tcp://HOST:PORT (its scene and task), "
        "or 'spawn': start a robot-server child for --task and --seed.",
        "URL"},
       {"python", "Interpreter for the policy sandbox.", "PATH"},
       {"llm-base-url", "OpenAI-compatible server (default $OPENAI_BASE_URL or https://api.openai.com/v1).", "URL"},
       {"llm-model", "Model name.", "NAME", "gpt-4o"},
       {"llm-mode", "live, record (save every reply to --llm-store) or replay (answer from it, no network).", "MODE",
        "live"},
       {"llm-store", "Response store folder for record and replay.", "DIR"},
       {"llm-prompts", "Folder with edited part_description.txt and code_generation.txt.", "DIR"},
       {"llm-timeout", "Seconds per request attempt.", "S", "120"},
       {"llm-retries", "Retries after a rate limit, server error, timeout or lost connection.", "N", "2"},
       {"llm-max-tokens", "Longest reply, in tokens.", "N", "2048"},
       {"json", "Print one JSON object on stdout."}});
  addRobotOptions(p);
  addGrounderServerOptions(p);
  addTorchScriptOptions(p);
  if (auto done = parseCommand(p, args)) return *done;
  try {
    std::uint64_t seed = 0;
    if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
    BackendChoice choice;
    choice.reasoner = p.value("reasoner").toStdString();
    choice.grounder = p.value("grounder").toStdString();
    if (auto bad = readGrounderServerOptions(p, choice.server)) return usageError(*bad);
    if (auto bad = readTorchScriptOptions(p, choice.torchscript)) return usageError(*bad);
    choice.variant = parseVariant(p.value("variant").toStdString());
    choice.affordanceWeights = p.value("affordance-weights").toStdString();
    choice.python = p.value("python").toStdString();
    bool okNumbers[3] = {false, false, false};
    choice.llm.baseUrl = p.value("llm-base-url").toStdString();
    choice.llm.model = p.value("llm-model").toStdString();
    choice.llm.mode = p.value("llm-mode").toStdString();
    choice.llm.storeDir = p.value("llm-store").toStdString();
    choice.llm.promptDir = p.value("llm-prompts").toStdString();
    choice.llm.timeoutS = p.value("llm-timeout").toDouble(&okNumbers[0]);
    choice.llm.maxRetries = p.value("llm-retries").toInt(&okNumbers[1]);
    choice.llm.maxTokens = p.value("llm-max-tokens").toInt(&okNumbers[2]);
    if (!okNumbers[0] || !okNumbers[1] || !okNumbers[2])
      return usageError("--llm-timeout, --llm-retries and --llm-max-tokens take numbers");
    const bool llmFlags = p.isSet("llm-base-url") || p.isSet("llm-model") || p.isSet("llm-mode") ||
                          p.isSet("llm-store") || p.isSet("llm-prompts");
    if (llmFlags && choice.reasoner != "openai") return usageError("the --llm-* options apply to --reasoner openai");
    EpisodeConfig cfg;
    cfg.seed = seed;
    cfg.variant = choice.variant;
    if (p.isSet("policy-file")) cfg.policyCode = readPolicyFile(p.value("policy-file"));
    Backends backends = makeBackends(choice);
    std::string task = p.value("task").toStdString();
    if (auto bad = readObjectTask(p, "task", task)) return usageError(*bad);
    // The scene: simulated here, or behind the robot bridge (a server of its own or a spawned child).
    std::unique_ptr<SpawnedRobotServer> spawned;
    std::unique_ptr<Environment> scene, gate;
    std::string confirmedBy;
    const std::string robot = p.value("robot").toStdString();
    if (!p.isSet("robot") && (p.isSet("confirm-motion") || p.isSet("self-mask") || p.isSet("self-mask-urdf")))
      return usageError("--confirm-motion, --self-mask and --self-mask-urdf apply to an episode with --robot");
    if (p.isSet("robot")) {
      if (robot != "spawn" && p.isSet("object"))
        return usageError("--object builds the scene here; a robot server at --robot builds its own");
      RobotBridgeOptions bridgeOptions;
      if (auto bad = readSelfMaskOptions(p, bridgeOptions)) return usageError(*bad);
      std::string url = robot;
      if (robot == "spawn") {
        spawned = std::make_unique<SpawnedRobotServer>(task, seed, p.value("object"));
        url = spawned->endpoint();
      }
      auto bridge = std::make_unique<RobotBridgeEnvironment>(url, bridgeOptions);
      if (p.isSet("task") && bridge->task() != task)
        return usageError(QString::fromStdString("the robot at " + url + " serves task '" + bridge->task() +
                                                 "', not '" + task + "'"));
      const std::string refusal = guardRealArm(*bridge, p.isSet("confirm-motion"), gate, confirmedBy);
      if (!refusal.empty()) return usageError(QString::fromStdString(refusal));
      scene = std::move(bridge);
    } else {
      sim::SceneOptions sceneOptions;
      sceneOptions.objectFile = p.value("object").toStdString();
      scene = std::make_unique<sim::SimScene>(task, seed, sceneOptions);
    }
    Episode episode(gate ? *gate : *scene, backends, cfg);
    episode.runToEnd();
    EpisodeRecord rec = episode.record();
    // How the episode was asked for, so `adarpg replay` can rebuild the same backends.
    rec.configuration = {
        {"reasoner", choice.reasoner}, {"grounder", choice.grounder}, {"variant", toString(choice.variant)}};
    if (choice.reasoner == "openai") rec.configuration["llm_model"] = choice.llm.model;
    if (p.isSet("object")) rec.configuration["object"] = QFileInfo(p.value("object")).absoluteFilePath().toStdString();
    if (p.isSet("robot")) rec.configuration["robot"] = robot;
    if (!confirmedBy.empty()) rec.configuration["motion_confirmed_by"] = confirmedBy;
    if (p.isSet("out")) writeEpisodeFolder(rec, p.value("out").toStdString());
    if (p.isSet("json"))
      std::cout << episodeJson(rec) << std::endl;
    else
      printHuman(rec);
    if (rec.infrastructureFailure) {
      std::cerr << "adarpg: the episode could not run: " << printable(rec.errorStage) << ": " << printable(rec.error)
                << "\n";
      return 3;
    }
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << printable(e.stage()) << ": " << printable(e.what()) << "\n";
    return e.stage() == "robot" ? 3 : 2; // no robot to talk to: the episode could not run
  }
}

int runPolicyCheck(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Check a policy file against the sandbox's allow-lists.");
  p.addPositionalArgument("file", "Python policy file.");
  p.addOptions({{"json", "Print one JSON object on stdout."}, {"python", "Interpreter.", "PATH"}});
  if (auto done = parseCommand(p, args)) return *done;
  if (p.positionalArguments().size() != 1) return usageError("policy check needs one FILE");
  try {
    const std::string code = readPolicyFile(p.positionalArguments().front());
    PolicyRunner runner(p.value("python").toStdString());
    const auto issues = runner.check(code);
    if (p.isSet("json")) {
      nlohmann::json j = {{"ok", issues.empty()}, {"errors", nlohmann::json::array()}};
      for (const auto& i : issues) j["errors"].push_back({{"line", i.line}, {"message", i.message}});
      std::cout << j.dump() << std::endl;
    } else {
      for (const auto& i : issues) std::cout << "line " << i.line << ": " << printable(i.message) << "\n";
      std::cout << (issues.empty() ? "ok\n" : "rejected\n");
    }
    return issues.empty() ? 0 : 1;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << printable(e.what()) << "\n";
    return 2;
  }
}

int runPolicyBench(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Measure the policy sandbox: start-up and the skill call round trip.");
  p.addOptions({{"calls", "Skill calls in each timed run.", "N", "1000"},
                {"runs", "Timed runs; best and median are reported.", "N", "5"},
                {"python", "Interpreter.", "PATH"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  bool okCalls = false, okRuns = false;
  const int calls = p.value("calls").toInt(&okCalls);
  const int runs = p.value("runs").toInt(&okRuns);
  if (!okCalls || !okRuns || calls < 1 || runs < 1) return usageError("--calls and --runs take positive numbers");
  PolicyRunner runner(p.value("python").toStdString());
  if (runner.interpreter().empty()) {
    std::cerr << "adarpg: no python3 interpreter was found\n";
    return 3;
  }
  const SandboxBenchResult r = benchSandbox(runner, calls, runs);
  if (!r.error.empty()) {
    std::cerr << "adarpg: the sandbox benchmark failed: " << printable(r.error) << "\n";
    return 3;
  }
  if (p.isSet("json")) {
    const nlohmann::json j = {{"interpreter", r.interpreter},
                              {"calls", r.calls},
                              {"runs", r.runs},
                              {"startup_ms", {{"best", r.startupMsBest}, {"median", r.startupMsMedian}}},
                              {"per_call_us", {{"best", r.callUsBest}, {"median", r.callUsMedian}}}};
    std::cout << j.dump() << std::endl;
  } else {
    std::printf("interpreter %s\n", r.interpreter.c_str());
    std::printf("sandbox start-up (empty policy, start to reaped child): best %.1f ms, median %.1f ms\n",
                r.startupMsBest, r.startupMsMedian);
    std::printf("skill call round trip (%d calls, %d runs): best %.1f us, median %.1f us\n", r.calls, r.runs,
                r.callUsBest, r.callUsMedian);
  }
  return 0;
}

} // namespace adarpg::cli
