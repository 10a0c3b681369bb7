#include "app/BenchCommand.h"
#include "app/BenchObjects.h"
#include "core/common/FileRead.h"
#include "app/BenchReport.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/common/PrintableText.h"
#include "core/episode/BenchTable.h"
#include "core/episode/BenchWorkers.h"
#include "core/episode/ContentHashes.h"
#include "core/episode/Episode.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QThread>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>

namespace adarpg::cli {
namespace {

// The running executable itself. Linux's /proc/self/exe names the file this process was
// started from even after a rebuild replaced (unlinked and rewrote) the file at its path; a
// worker forked from here and started through it is the same build. Elsewhere, the path.
QString ownExecutable() {
  const QString self = QStringLiteral("/proc/self/exe");
  return QFileInfo::exists(self) ? self : QCoreApplication::applicationFilePath();
}

QByteArray readFile(const QString& path, const char* what, std::uint64_t maxBytes) {
  return QByteArray::fromStdString(readRegularFile(path.toStdString(), maxBytes, std::string("a ") + what, "config"));
}

std::vector<std::string> parseTasks(const QString& arg) {
  const auto& simulated = sim::simulatedTasks();
  if (arg == "all") return simulated;
  std::vector<std::string> tasks;
  for (const QString& t : arg.split(',', Qt::SkipEmptyParts)) {
    const std::string name = t.trimmed().toStdString();
    if (std::find(simulated.begin(), simulated.end(), name) == simulated.end()) {
      std::string list;
      for (const auto& s : simulated) list += (list.empty() ? "" : ", ") + s;
      throw Error("config", "task '" + name + "' is not simulated in this build (simulated: " + list + ")");
    }
    if (std::find(tasks.begin(), tasks.end(), name) == tasks.end()) tasks.push_back(name);
  }
  return tasks;
}

void saveText(const QString& path, const std::string& text) {
  QSaveFile f(path);
  const QByteArray bytes = QByteArray::fromStdString(text + "\n");
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit())
    throw Error("bench", "cannot write " + path.toStdString() + ": " + f.errorString().toStdString());
}

/// Prints the result, then writes --out and --report. Shared by a run and a merge. The table
/// goes out first: a file that cannot be written must not cost a benchmark's hours.
int emit(const BenchResult& r, const QCommandLineParser& p) {
  const std::string json = benchResultJson(r);
  if (p.isSet("json")) {
    std::cout << json << std::endl;
  } else {
    for (const auto& [task, s] : summarize(r)) {
      std::printf("%-16s %3d episodes  rate %.3f  std %.3f  median %.1f s\n", printable(task).c_str(), s.episodes,
                  s.rate, s.std, s.medianWallS);
      for (const auto& [reason, n] : s.failures) std::printf("    %3d x %s\n", n, printable(reason).c_str());
    }
    std::printf("%d workers, %.1f s wall, %.1f s cpu, peak %.0f MB per worker\n", r.workers, r.wallS, r.cpuS,
                r.peakRssMbPerWorker);
  }
  std::fflush(stdout);
  if (p.isSet("out")) saveText(p.value("out"), benchResultJson(r, 2));
  if (p.isSet("report")) writeBenchReport(r, p.value("report"));
  return 0;
}

/// --out's folder must exist before hours of episodes, not after.
std::optional<QString> unwritableOut(const QCommandLineParser& p) {
  if (!p.isSet("out")) return std::nullopt;
  if (QFileInfo(p.value("out")).isDir() || p.value("out").endsWith('/'))
    return "--out " + p.value("out") + " is a folder; it names the result file";
  const QFileInfo dir(QFileInfo(p.value("out")).absolutePath());
  if (!dir.isDir() || !dir.isWritable())
    return "--out " + p.value("out") + ": the folder " + dir.filePath() + " does not exist or cannot be written";
  return std::nullopt;
}

int runMerge(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Merge the partial results of `adarpg bench --shard i/n` into one table.");
  p.addPositionalArgument("FILE", "Shard results (bench --shard i/n --out FILE).", "FILE...");
  p.addOptions({{"out", "Also write the merged result to this file.", "FILE"},
                {"report", "Write bench.md and bench.png to this folder.", "DIR"},
                {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  if (p.positionalArguments().isEmpty()) return usageError("bench merge needs shard files");
  try {
    std::vector<BenchResult> shards;
    for (const QString& f : p.positionalArguments())
      shards.push_back(
          benchResultFromJson(readFile(f, "shard result", kMaxJsonFileBytes).toStdString(), f.toStdString()));
    return emit(mergeBenchResults(shards), p);
  } catch (const Error& e) {
    std::cerr << "adarpg: " << printable(e.stage()) << ": " << printable(e.what()) << "\n";
    return 2;
  }
}

} // namespace

int runBench(const QStringList& argsIn) {
  QStringList args = argsIn;
  if (args.size() >= 2 && args.at(1) == "merge") {
    args.removeAt(1);
    return runMerge(args);
  }
  QCommandLineParser p;
  p.setApplicationDescription("Seeded episodes in parallel worker processes; success rate per task.");
  const int cores = std::max(1, QThread::idealThreadCount());
  p.addOptions(
      {{"tasks", "all (every simulated task) or T1,T2,...", "LIST", "all"},
       {"episodes", "Episodes per task: seeds 0..N-1.", "N", "20"},
       {"workers", "Worker processes at a time (default: the core count).", "K", QString::number(cores)},
       {"variant", "full, no-prompt or no-affordance.", "V", "full"},
       {"reasoner", "offline or openai (passed to every worker).", "R", "offline"},
       {"grounder", "embedded, oracle, torchscript or http.", "G", "embedded"},
       {"policy-file", "Every worker runs this policy instead of generating one.", "F"},
       {"object", "Object file on disk every worker builds instead of the task's own; its task is the only one run.",
        "FILE"},
       {"objects",
        "Run every object file in this folder (DIR/*/adarpg.json, DIR/*.json), one row each, "
        "variants full and no-affordance side by side (or --variant's only).",
        "DIR"},
       {"affordance-weights", "Part affordance weights every worker loads (default: the embedded ones).", "F"},
       {"robot",
        "Run every episode through the robot bridge: 'spawn' (each worker starts its own robot-server "
        "for its task and seed) or tcp://HOST:PORT (one server; a single episode only).",
        "URL"},
       {"confirm-motion", "With --robot tcp://: let the episode move a real arm (its worker has no terminal to ask "
                          "on)."},
       {"self-mask", "With --robot: the episodes' self-mask, auto, draw or off (adarpg episode --self-mask).", "MODE"},
       {"repeats", "Split the seeds into R groups; std is over their rates.", "R", "1"},
       {"shard", "Run only shard i of n (episodes whose index mod n is i).", "i/n"},
       {"timeout", "Seconds an episode may take before its worker is killed.", "S", "300"},
       {"out", "Write the result (with every episode's outcome) to this file.", "FILE"},
       {"report", "Write bench.md and bench.png to this folder.", "DIR"},
       {"json", "Print one JSON object on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  try {
    BenchSettings s;
    bool ok[4] = {false, false, false, false};
    s.episodes = p.value("episodes").toInt(&ok[0]);
    const int workers = p.value("workers").toInt(&ok[1]);
    s.repeats = p.value("repeats").toInt(&ok[2]);
    s.timeoutS = p.value("timeout").toDouble(&ok[3]);
    if (!ok[0] || !ok[1] || !ok[2] || !ok[3] || workers < 1 || !(s.timeoutS > 0))
      return usageError("--episodes, --workers, --repeats and --timeout take positive numbers");
    if (auto bad = unwritableOut(p)) return usageError(*bad);
    if (p.isSet("objects")) {
      if (p.isSet("object") || p.isSet("tasks") || p.isSet("shard") || p.isSet("report") || p.isSet("repeats"))
        return usageError(
            "--objects runs a folder of objects; leave out --object, --tasks, --shard, --repeats and --report");
      ObjectBenchOptions ob;
      ob.dir = p.value("objects");
      ob.episodes = s.episodes;
      if (p.isSet("variant")) ob.variants = {toString(parseVariant(p.value("variant").toStdString()))};
      ob.reasoner = p.value("reasoner").toStdString();
      ob.grounder = p.value("grounder").toStdString();
      ob.json = p.isSet("json");
      ob.out = p.value("out");
      ob.pool.program = qEnvironmentVariableIsSet("ADARPG_BENCH_WORKER") ? qEnvironmentVariable("ADARPG_BENCH_WORKER")
                                                                         : ownExecutable();
      ob.pool.extraArgs = {"--reasoner", p.value("reasoner"), "--grounder", p.value("grounder")};
      for (const auto& [option, maxBytes] :
           {std::pair{"policy-file", kMaxPolicyFileBytes}, std::pair{"affordance-weights", kMaxWeightsFileBytes}})
        if (p.isSet(option)) {
          readFile(p.value(option), option, maxBytes); // a missing file is named before any episode
          ob.pool.extraArgs << QString("--") + option << QFileInfo(p.value(option)).absoluteFilePath();
        }
      ob.pool.workers = workers;
      ob.pool.timeoutS = s.timeoutS;
      ob.pool.progress = [](const BenchOutcome& e, int done, int total) {
        std::fprintf(stderr, "[%d/%d] %s seed %llu: %s (%.1f s)\n", done, total, e.task.c_str(),
                     static_cast<unsigned long long>(e.seed), e.success ? "success" : ("failed: " + e.reason).c_str(),
                     e.wallS);
      };
      return runObjectBench(ob);
    }
    std::string objectTask; // --object: one task, the object file's own
    if (auto bad = readObjectTask(p, "tasks", objectTask)) return usageError(*bad);
    s.tasks = objectTask.empty() ? parseTasks(p.value("tasks")) : std::vector<std::string>{objectTask};
    s.variant = toString(parseVariant(p.value("variant").toStdString()));
    s.reasoner = p.value("reasoner").toStdString();
    s.grounder = p.value("grounder").toStdString();
    if (p.isSet("shard")) {
      const QStringList parts = p.value("shard").split('/');
      bool oi = false, on = false;
      if (parts.size() == 2) {
        s.shardIndex = parts[0].toInt(&oi);
        s.shardCount = parts[1].toInt(&on);
      }
      if (!oi || !on) return usageError("--shard takes i/n, e.g. 0/4");
    }
    QStringList extra = {"--variant",  QString::fromStdString(s.variant),
                         "--reasoner", QString::fromStdString(s.reasoner),
                         "--grounder", QString::fromStdString(s.grounder)};
    // A file option every worker gets by its absolute path; its hash goes into the table.
    const auto passFile = [&](const QString& option, const char* what, std::uint64_t maxBytes) -> std::string {
      if (!p.isSet(option)) return {};
      const QByteArray content = readFile(p.value(option), what, maxBytes);
      extra << "--" + option << QFileInfo(p.value(option)).absoluteFilePath();
      return QCryptographicHash::hash(content, QCryptographicHash::Sha256).toHex().toStdString();
    };
    s.policyFileSha256 = passFile("policy-file", "policy file", kMaxPolicyFileBytes);
    // Of --affordance-weights, which then stands for the embedded weights.
    const std::string weightsSha256 = passFile("affordance-weights", "affordance weights file", kMaxWeightsFileBytes);
    const std::string objectSha256 = passFile("object", "object file", kMaxJsonFileBytes);
    const std::vector<BenchJob> jobs = benchJobs(s);
    if (p.isSet("robot")) {
      // One server holds one scene: a shared one serves one episode; otherwise every worker its own.
      if (p.value("robot") != "spawn" && jobs.size() != 1)
        return usageError(
            "--robot tcp://HOST:PORT serves a single episode (one task, --episodes 1); use --robot spawn");
      extra << "--robot" << p.value("robot");
      if (p.isSet("confirm-motion")) extra << "--confirm-motion";
      if (p.isSet("self-mask")) extra << "--self-mask" << p.value("self-mask");
    } else if (p.isSet("confirm-motion") || p.isSet("self-mask")) {
      return usageError("--confirm-motion and --self-mask apply to a bench with --robot");
    }

    WorkerPoolOptions o;
    // ADARPG_BENCH_WORKER replaces the worker binary (a wrapper, a container entry point).
    // Otherwise every worker runs this very executable, not whatever file its path names
    // later: a rebuild during the benchmark must neither fail the workers' starts nor mix
    // two builds into one table.
    o.program = qEnvironmentVariableIsSet("ADARPG_BENCH_WORKER") ? qEnvironmentVariable("ADARPG_BENCH_WORKER")
                                                                 : ownExecutable();
    o.extraArgs = extra;
    o.workers = workers;
    o.timeoutS = s.timeoutS;
    o.progress = [](const BenchOutcome& e, int done, int total) {
      std::fprintf(stderr, "[%d/%d] %s seed %llu: %s (%.1f s)\n", done, total, printable(e.task).c_str(),
                   static_cast<unsigned long long>(e.seed),
                   e.success ? "success" : printable("failed: " + e.reason).c_str(), e.wallS);
    };
    std::fprintf(stderr, "adarpg bench: %zu episodes on %d workers (variant %s)\n", jobs.size(), workers,
                 s.variant.c_str());
    QElapsedTimer clock;
    clock.start();
    WorkerPoolResult pool = runWorkerPool(jobs, o);

    BenchResult r;
    r.settings = s;
    r.outcomes = std::move(pool.outcomes);
    r.backends = std::move(pool.backends);
    addContentHashes(r.backends);
    if (!weightsSha256.empty()) r.backends["weights_sha256"] = weightsSha256;
    if (!objectSha256.empty()) {
      r.backends["object"] = QFileInfo(p.value("object")).absoluteFilePath().toStdString();
      r.backends["object_sha256"] = objectSha256;
    }
    r.workers = workers;
    r.wallS = double(clock.nsecsElapsed()) / 1e9;
    r.cpuS = pool.cpuS;
    r.peakRssMbPerWorker = pool.peakRssMb;

    // A configuration every worker refused is the user's error, not a 0% success rate.
    const bool allSame = !r.outcomes.empty() &&
                         std::all_of(r.outcomes.begin(), r.outcomes.end(), [&](const BenchOutcome& e) {
                           return !e.success && e.reason == r.outcomes.front().reason;
                         });
    const bool refused = std::all_of(r.outcomes.begin(), r.outcomes.end(), [](const BenchOutcome& e) {
      return e.configError || e.reason.rfind("worker did not start", 0) == 0;
    });
    if (allSame && refused) {
      std::cerr << "adarpg: bench: every episode failed the same way: " << printable(r.outcomes.front().reason) << "\n";
      return 2;
    }
    return emit(r, p);
  } catch (const Error& e) {
    std::cerr << "adarpg: " << printable(e.stage()) << ": " << printable(e.what()) << "\n";
    return 2;
  }
}

} // namespace adarpg::cli
