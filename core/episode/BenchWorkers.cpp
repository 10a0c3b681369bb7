#include "core/episode/BenchWorkers.h"
#include "core/common/JsonRead.h"

#include <QElapsedTimer>
#include <QEventLoop>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTimer>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <memory>
#include <sys/resource.h>
#include <unistd.h>

namespace adarpg {
namespace {

/// The last non-empty line a worker wrote on stderr, without the "adarpg: " prefix.
std::string lastErrorLine(const QByteArray& err) {
  const QList<QByteArray> lines = err.trimmed().split('\n');
  QByteArray line = lines.isEmpty() ? QByteArray() : lines.back().trimmed();
  if (line.startsWith("adarpg: ")) line = line.mid(8);
  // Through QString: bytes that are not UTF-8 become U+FFFD and the cut falls between
  // characters, so the reason is valid text in the result's JSON.
  return QString::fromUtf8(line).left(300).toStdString();
}

struct Running {
  std::unique_ptr<QProcess> process;
  std::size_t job = 0;
  QElapsedTimer clock;
  bool timedOut = false;
  bool cancelled = false; ///< killed because the whole run was cancelled: no outcome
};

double seconds(const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) / 1e6; }

} // namespace

std::string failureReason(const std::string& text, bool* success, bool* parsed,
                          std::map<std::string, std::string>* backends) {
  *success = false;
  *parsed = false;
  nlohmann::json j;
  try {
    j = parseJson(text);
  } catch (const nlohmann::json::exception&) {
    return "garbled worker output (not JSON)";
  }
  if (!j.is_object() || !j.contains("success") || !j.at("success").is_boolean() || !j.contains("task"))
    return "garbled worker output (not an episode record)";
  *parsed = true;
  if (backends && j.contains("backends") && j.at("backends").is_object())
    for (const auto& [k, v] : j.at("backends").items())
      if (v.is_string()) (*backends)[k] = v.get<std::string>();
  if (j.contains("error") && j.at("error").is_string()) {
    std::string stage = j.value("error_stage", nlohmann::json()).is_string() ? j.at("error_stage").get<std::string>()
                                                                             : "";
    if (stage.empty()) stage = j.at("error").get<std::string>().substr(0, j.at("error").get<std::string>().find(':'));
    return "error in " + stage;
  }
  *success = j.at("success").get<bool>();
  if (*success) return {};
  if (!j.contains("verdict") || !j.at("verdict").is_object()) return "not judged";
  const auto& v = j.at("verdict");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v.value("threshold", 0.0));
  return v.value("quantity", std::string("progress")) + " not above " + buf;
}

std::string policyName(const std::string& episodeJson) {
  try {
    const auto j = nlohmann::json::parse(episodeJson);
    if (j.is_object() && j.contains("policy_name") && j.at("policy_name").is_string())
      return j.at("policy_name").get<std::string>();
  } catch (const nlohmann::json::exception&) {}
  return {};
}

WorkerPoolResult runWorkerPool(const std::vector<BenchJob>& jobs, const WorkerPoolOptions& o) {
  WorkerPoolResult result;
  result.outcomes.resize(jobs.size());
  rusage before{};
  getrusage(RUSAGE_CHILDREN, &before);

  QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
  // One worker a core: each worker computes on one thread, so K workers use K cores.
  env.insert("OPENBLAS_NUM_THREADS", "1");
  env.insert("OMP_NUM_THREADS", "1");

  std::vector<std::unique_ptr<Running>> running;
  std::size_t next = 0;
  int done = 0;
  std::vector<bool> finished(jobs.size(), false);
  bool stopping = false;
  QEventLoop loop;

  auto finish = [&](Running& r, bool started) {
    if (r.cancelled) return; // an episode cut short by a cancel has no outcome
    finished[r.job] = true;
    const BenchJob& job = jobs[r.job];
    BenchOutcome& out = result.outcomes[r.job];
    out.task = job.task;
    out.seed = job.seed;
    out.index = job.index;
    out.wallS = double(r.clock.nsecsElapsed()) / 1e9;
    QProcess& p = *r.process;
    const QByteArray stdoutText = started ? p.readAllStandardOutput() : QByteArray();
    const QByteArray stderrText = started ? p.readAllStandardError() : QByteArray();
    if (!started) {
      out.reason = "worker did not start: " + p.errorString().toStdString();
    } else if (r.timedOut) {
      out.reason = "timeout after " + std::to_string(int(o.timeoutS)) + " s (worker killed)";
    } else if (p.exitStatus() == QProcess::CrashExit) {
      out.reason = "worker crashed";
    } else if (p.exitCode() != 0) {
      const std::string msg = lastErrorLine(stderrText);
      out.reason = msg.empty() ? "worker exited with status " + std::to_string(p.exitCode()) : msg;
      out.configError = p.exitCode() == 2;
    } else {
      bool success = false, parsed = false;
      out.reason = failureReason(stdoutText.toStdString(), &success, &parsed,
                                 result.backends.empty() ? &result.backends : nullptr);
      out.success = success;
      out.policy = policyName(stdoutText.toStdString());
    }
    ++done;
    if (o.progress) o.progress(out, done, int(jobs.size()));
  };

  std::function<void()> fill = [&]() {
    while (!stopping && next < jobs.size() && int(running.size()) < std::max(1, o.workers)) {
      auto r = std::make_unique<Running>();
      r->job = next++;
      r->process = std::make_unique<QProcess>();
      QProcess* p = r->process.get();
      p->setProcessEnvironment(env);
      // Its own process group, so a kill on timeout takes the policy sandbox with it.
      p->setChildProcessModifier([] { ::setpgid(0, 0); });
      QStringList args = {
          "episode", "--task", QString::fromStdString(jobs[r->job].task), "--seed", QString::number(jobs[r->job].seed),
          "--json"};
      args += o.extraArgs;
      for (const auto& a : jobs[r->job].args) args << QString::fromStdString(a);
      Running* raw = r.get();
      QObject::connect(p, &QProcess::finished, &loop, [&, raw]() {
        finish(*raw, true);
        QTimer::singleShot(0, &loop, [&, raw]() { // delete outside the signal
          running.erase(std::remove_if(running.begin(), running.end(), [raw](const auto& x) { return x.get() == raw; }),
                        running.end());
          fill();
          if (running.empty() && (stopping || next >= jobs.size())) loop.quit();
        });
      });
      QObject::connect(p, &QProcess::errorOccurred, &loop, [&, raw](QProcess::ProcessError e) {
        if (e != QProcess::FailedToStart) return; // others end in finished()
        finish(*raw, false);
        QTimer::singleShot(0, &loop, [&, raw]() {
          running.erase(std::remove_if(running.begin(), running.end(), [raw](const auto& x) { return x.get() == raw; }),
                        running.end());
          fill();
          if (running.empty() && (stopping || next >= jobs.size())) loop.quit();
        });
      });
      r->clock.start();
      running.push_back(std::move(r));
      p->start(o.program, args);
    }
  };

  QTimer watchdog;
  QObject::connect(&watchdog, &QTimer::timeout, &loop, [&]() {
    if (!stopping && o.cancelled && o.cancelled()) {
      stopping = true;
      result.cancelled = true;
      for (auto& r : running) {
        if (r->process->state() == QProcess::NotRunning) continue;
        r->cancelled = true;
        const qint64 pid = r->process->processId();
        if (pid > 0) ::kill(-pid_t(pid), SIGKILL); // the whole group: the sandbox too
        r->process->kill();
      }
      if (running.empty()) loop.quit();
      return;
    }
    for (auto& r : running)
      if (!r->timedOut && r->process->state() != QProcess::NotRunning &&
          double(r->clock.elapsed()) / 1000.0 > o.timeoutS) {
        r->timedOut = true;
        const qint64 pid = r->process->processId();
        if (pid > 0) ::kill(-pid_t(pid), SIGKILL); // the whole group
        r->process->kill();
      }
  });
  watchdog.start(100);
  if (!jobs.empty()) {
    QTimer::singleShot(0, &loop, fill);
    loop.exec();
  }
  watchdog.stop();
  if (result.cancelled) { // keep the finished episodes only, still in job order
    std::vector<BenchOutcome> kept;
    for (std::size_t i = 0; i < jobs.size(); ++i)
      if (finished[i]) kept.push_back(std::move(result.outcomes[i]));
    result.outcomes = std::move(kept);
  }

  rusage after{};
  getrusage(RUSAGE_CHILDREN, &after);
  result.cpuS = seconds(after.ru_utime) + seconds(after.ru_stime) - seconds(before.ru_utime) - seconds(before.ru_stime);
  result.peakRssMb = double(after.ru_maxrss) / 1024.0; // kilobytes on Linux; the largest reaped child
  return result;
}

} // namespace adarpg
