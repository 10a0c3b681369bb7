#include "policy/PolicyRunner.h"
#include "common/JsonRead.h"
#include "policy/StepGate.h"

#include <QByteArray>
#include <QDir>
#include <QDeadlineTimer>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>
#include <QThread>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <map>
#include <mutex>

namespace adarpg {
namespace {

using json = nlohmann::json;
using Status = PolicyResult::Status;

constexpr int kStartupMs = 15000;       // interpreter start-up and static check
constexpr int kPollMs = 50;             // how often cancelled() is polled while waiting
constexpr int kExitGraceMs = 2000;      // a finished child gets this long to exit by itself
constexpr int kReapMs = 5000;
constexpr qsizetype kStderrTail = 2000;
constexpr std::size_t kChunk = 64 * 1024;

const char* const kSkillNames[] = {"grasp_part", "touch_part", "release_part", "push_part",
                                   "pull_part", "rotate_part", "move_part"};

QString runnerScript() {
  QFile f(QStringLiteral(":/policy/sandbox_runner.py"));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

// Strings from generated code may be invalid UTF-8; replace rather than throw.
std::string dumpLine(const json& j) {
  return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

QDeadlineTimer deadlineIn(double seconds) {
  if (!(seconds > 0) || seconds > 1e7) return QDeadlineTimer(QDeadlineTimer::Forever);
  return QDeadlineTimer(static_cast<qint64>(std::ceil(seconds * 1000.0)));
}

QDeadlineTimer earlier(const QDeadlineTimer& a, const QDeadlineTimer& b) {
  return a.deadlineNSecs() <= b.deadlineNSecs() ? a : b;
}

int remainingMs(const QDeadlineTimer& d) {
  const qint64 ms = d.remainingTime();
  if (ms < 0) return kPollMs; // forever
  return static_cast<int>(std::min<qint64>(ms, kPollMs));
}

/// The child process and its line channel. Reads are bounded: a line longer than the cap
/// (or a flood of them) never makes the host hold more than about cap + one chunk.
class SandboxProcess {
public:
  enum class Read { Line, Timeout, Ended, TooLong, Cancelled };

  explicit SandboxProcess(std::size_t lineCap) : lineCap_(lineCap) {}
  ~SandboxProcess() { stop(); }

  bool start(const QString& python, const QString& script, const QString& workDir, QString* error) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    // Nothing in the child should be able to see credentials, even indirectly.
    for (const QString& key : env.keys()) {
      const QString up = key.toUpper();
      for (const char* word : {"KEY", "TOKEN", "SECRET", "PASS", "AUTH", "CREDENTIAL", "OPENAI", "COOKIE"})
        if (up.contains(QLatin1String(word))) {
          env.remove(key);
          break;
        }
    }
    proc_.setProcessEnvironment(env);
    if (!workDir.isEmpty()) proc_.setWorkingDirectory(workDir);
    proc_.setProcessChannelMode(QProcess::SeparateChannels);
    proc_.setProgram(python);
    proc_.setArguments({QStringLiteral("-I"), QStringLiteral("-S"), QStringLiteral("-c"), script});
    proc_.start(QIODevice::ReadWrite);
    if (!proc_.waitForStarted(kStartupMs)) {
      *error = proc_.errorString();
      return false;
    }
    return true;
  }

  bool send(const json& message, const QDeadlineTimer& deadline) {
    const std::string data = dumpLine(message);
    if (proc_.write(data.data(), static_cast<qint64>(data.size())) != static_cast<qint64>(data.size()))
      return false;
    while (proc_.bytesToWrite() > 0) {
      if (proc_.state() == QProcess::NotRunning || deadline.hasExpired()) return false;
      proc_.waitForBytesWritten(remainingMs(deadline));
      drainStderr();
    }
    return true;
  }

  Read readLine(const QDeadlineTimer& deadline, const std::function<bool()>& cancelled,
                std::string* line) {
    for (;;) {
      const std::size_t nl = pending_.find('\n', scanned_);
      if (nl != std::string::npos) {
        line->assign(pending_, 0, nl);
        pending_.erase(0, nl + 1);
        scanned_ = 0;
        return Read::Line;
      }
      scanned_ = pending_.size();
      if (pending_.size() > lineCap_) return Read::TooLong;
      drainStderr();
      if (proc_.bytesAvailable() > 0) {
        const qint64 n = proc_.read(chunk_.data(), static_cast<qint64>(chunk_.size()));
        if (n > 0) pending_.append(chunk_.data(), static_cast<std::size_t>(n));
        continue;
      }
      if (proc_.state() == QProcess::NotRunning) return Read::Ended;
      if (cancelled && cancelled()) return Read::Cancelled;
      if (deadline.hasExpired()) return Read::Timeout;
      QElapsedTimer waited;
      waited.start();
      // Should the channel be closed while the child lives on, this returns at once:
      // sleep instead of spinning until the deadline.
      if (!proc_.waitForReadyRead(remainingMs(deadline)) && waited.elapsed() < 1 &&
          proc_.state() != QProcess::NotRunning)
        QThread::msleep(kPollMs / 5);
    }
  }

  /// Waits a little for a voluntary exit, then kills; always reaps.
  void finish(int graceMs) {
    if (proc_.state() != QProcess::NotRunning) proc_.waitForFinished(graceMs);
    stop();
  }

  void stop() {
    if (proc_.state() != QProcess::NotRunning) {
      proc_.kill();
      proc_.waitForFinished(kReapMs);
    }
    drainStderr();
  }

  /// Why the child ended by itself. `line` gets the policy line named by the interpreter's
  /// fatal-error traceback (the runner enables faulthandler), 0 when there is none.
  std::string describeExit(int* line = nullptr) {
    stop();
    const QString tail = QString::fromUtf8(stderr_).trimmed();
    static const QRegularExpression where(QStringLiteral("File \"<policy>\", line (\\d+)"));
    const QRegularExpressionMatch m = where.match(tail);
    const int at = m.hasMatch() ? m.captured(1).toInt() : 0;
    if (line) *line = at;
    std::string s;
    if (proc_.exitStatus() == QProcess::CrashExit) {
      const int sig = proc_.exitCode(); // the signal number for a crash on Unix
      if (sig == SIGSEGV || sig == SIGBUS) {
        s = "the policy crashed the interpreter (signal " + std::to_string(sig) +
            ", a stack overflow: hashing, comparing or printing a deeply nested value does this)";
        if (at > 0) return s; // the traceback said where; the rest of it is noise
      } else {
        s = "the sandbox was killed by signal " + std::to_string(sig);
        if (sig == SIGKILL || sig == SIGXCPU) s += " (CPU or memory limit)";
      }
    } else {
      s = "the sandbox exited unexpectedly with code " + std::to_string(proc_.exitCode());
    }
    if (!tail.isEmpty()) s += ": " + tail.toStdString();
    return s;
  }

  /// The signal that ended the child, 0 when it exited.
  int exitSignal() const { return proc_.exitStatus() == QProcess::CrashExit ? proc_.exitCode() : 0; }

private:
  void drainStderr() {
    if (!proc_.isOpen()) return; // never started
    const QByteArray e = proc_.readAllStandardError();
    if (e.isEmpty()) return;
    stderr_.append(e);
    if (stderr_.size() > kStderrTail) stderr_ = stderr_.right(kStderrTail);
  }

  QProcess proc_;
  std::size_t lineCap_;
  std::string pending_;
  std::size_t scanned_ = 0;
  std::vector<char> chunk_ = std::vector<char>(kChunk);
  QByteArray stderr_;
};

/// One run (or check) of one policy.
class Session {
public:
  Session(const PolicyLimits& limits, SkillHandler* skills, StepGate* gate = nullptr)
      : limits_(limits), skills_(skills), gate_(gate),
        // A log line is JSON-escaped (up to 6 bytes a byte for control characters).
        process_(6 * limits.maxOutputBytes + 64 * 1024),
        wall_(deadlineIn(limits.wallSeconds)) {}

  PolicyResult check(const QString& python, const std::string& code) {
    if (!startWith(python, code, "check")) return take();
    json msg;
    if (!next(QDeadlineTimer(kStartupMs), &msg)) return take();
    if (!msg.contains("issues") || !msg["issues"].is_array()) {
      fail(Status::Crashed, 0, "unexpected reply from the sandbox: " + msg.dump());
      return take();
    }
    readIssues(msg["issues"]);
    result_.status = result_.issues.empty() ? Status::Finished : Status::Rejected;
    process_.finish(kExitGraceMs);
    return take();
  }

  PolicyResult run(const QString& python, const std::string& code) {
    if (!startWith(python, code, "run")) return take();
    json msg;
    if (!next(earlier(QDeadlineTimer(kStartupMs), wall_), &msg)) return take();
    if (msg.contains("issues") && msg["issues"].is_array()) {
      readIssues(msg["issues"]);
      if (result_.issues.empty()) result_.issues.push_back({0, "rejected by the sandbox"});
      result_.status = Status::Rejected;
      process_.finish(kExitGraceMs);
      return take();
    }
    if (!flag(msg, "ready")) {
      fail(Status::Crashed, 0, "unexpected reply from the sandbox: " + msg.dump());
      return take();
    }
    started_ = true;

    for (;;) {
      if (!next(earlier(deadlineIn(limits_.computeSeconds), wall_), &msg)) return take();
      if (msg.contains("call")) {
        if (!handleCall(msg)) return take();
      } else if (msg.contains("log")) {
        if (!handleLog(msg)) return take();
      } else if (flag(msg, "done")) {
        result_.status = Status::Finished;
        process_.finish(kExitGraceMs);
        return take();
      } else if (msg.contains("error")) {
        const bool cpu = msg.contains("kind") && msg["kind"] == "CpuLimit";
        fail(cpu ? Status::Timeout : Status::RuntimeError, lineOf(msg), text(msg["error"]));
        return take();
      } else if (msg.contains("fatal")) {
        fail(Status::Crashed, 0, "sandbox failure: " + text(msg["fatal"]));
        return take();
      } else {
        fail(Status::Crashed, 0, "unexpected message from the sandbox");
        return take();
      }
    }
  }

private:
  bool startWith(const QString& python, const std::string& code, const char* mode) {
    if (code.size() > limits_.maxCodeBytes) {
      fail(Status::Rejected, 0, "the code is larger than " + std::to_string(limits_.maxCodeBytes / 1024) +
                                    " KiB; policies are short programs");
      return false;
    }
    const QString script = runnerScript();
    if (script.isEmpty()) {
      fail(Status::Crashed, 0, "the sandbox runner resource :/policy/sandbox_runner.py is missing");
      return false;
    }
    QString error;
    if (!workDir_.isValid()) {
      fail(Status::Crashed, 0, "cannot create a working folder for the sandbox: " + workDir_.errorString().toStdString());
      return false;
    }
    if (!process_.start(python, script, workDir_.path(), &error)) {
      fail(Status::Crashed, 0, "could not start " + python.toStdString() + ": " + error.toStdString());
      return false;
    }
    json first = {{"mode", mode},
                  {"code", code},
                  {"seed", limits_.seed},
                  {"limits", {{"cpu", std::max(0, limits_.cpuSeconds)},
                              {"memory_mib", std::max(0, limits_.memoryMiB)}}}};
    if (!process_.send(first, earlier(QDeadlineTimer(kStartupMs), wall_))) {
      fail(Status::Crashed, 0, process_.describeExit());
      return false;
    }
    return true;
  }

  // Reads and parses the next message; on failure the result is set and the child stopped.
  bool next(const QDeadlineTimer& deadline, json* msg) {
    std::string line;
    const auto cancelled = [this] { return skills_ && skills_->cancelled(); };
    switch (process_.readLine(deadline, cancelled, &line)) {
      case SandboxProcess::Read::Line: break;
      case SandboxProcess::Read::Timeout:
        if (!started_)
          fail(Status::Crashed, 0, "the sandbox did not answer within " + seconds(kStartupMs / 1000.0));
        else if (wall_.hasExpired())
          fail(Status::Timeout, 0, "the policy ran longer than the wall-clock limit of " +
                                       seconds(limits_.wallSeconds));
        else
          fail(Status::Timeout, 0, "the policy computed for more than " +
                                       seconds(limits_.computeSeconds) + " without calling a skill");
        return false;
      case SandboxProcess::Read::TooLong:
        fail(Status::OutputLimit, 0, "the policy wrote a line longer than the output limit");
        return false;
      case SandboxProcess::Read::Cancelled:
        cancelChild(Status::Cancelled, "cancelled by the operator");
        return false;
      case SandboxProcess::Read::Ended:
        childEnded(0);
        return false;
    }
    *msg = parseJsonOrDiscarded(line);
    if (msg->is_discarded() || !msg->is_object()) {
      fail(Status::Crashed, 0, "unreadable message from the sandbox");
      return false;
    }
    return true;
  }

  bool handleCall(const json& msg) {
    SkillCall call;
    call.name = text(msg["call"]);
    call.line = lineOf(msg);
    const bool known = std::any_of(std::begin(kSkillNames), std::end(kSkillNames),
                                   [&](const char* n) { return call.name == n; });
    if (!known) {
      fail(Status::Crashed, call.line, "unknown skill from the sandbox: " + call.name);
      return false;
    }
    if (msg.contains("args") && msg["args"].is_object()) {
      const json& args = msg["args"];
      if (args.contains("part") && args["part"].is_string()) call.part = args["part"].get<std::string>();
      for (const char* key : {"clockwise", "positive"})
        if (args.contains(key) && args[key].is_boolean()) call.flag = args[key].get<bool>();
    }
    if (skills_ && skills_->cancelled()) {
      cancelChild(Status::Cancelled, "cancelled by the operator");
      return false;
    }
    if (result_.skillCalls >= limits_.maxSkillCalls) {
      result_.issues.push_back({call.line, "more than " + std::to_string(limits_.maxSkillCalls) +
                                               " skill calls"});
      cancelChild(Status::CallLimit, {});
      return false;
    }
    if (gate_) {
      QElapsedTimer waited;
      waited.start();
      const auto handlerCancelled = [this] { return skills_ && skills_->cancelled(); };
      const StepGate::Decision d = gate_->pass(call, handlerCancelled);
      if (!wall_.isForever()) wall_ += waited.elapsed(); // the operator's time is not the policy's
      if (d == StepGate::Decision::Cancel) {
        cancelChild(Status::Cancelled, "cancelled by the operator at line " + std::to_string(call.line));
        return false;
      }
    }
    ++result_.skillCalls;
    const bool ok = skills_ ? skills_->invoke(call) : false;
    if (skills_ && skills_->cancelled()) {
      cancelChild(Status::Cancelled, "cancelled by the operator");
      return false;
    }
    if (wall_.hasExpired()) {
      fail(Status::Timeout, call.line, "the policy ran longer than the wall-clock limit of " +
                                           seconds(limits_.wallSeconds));
      return false;
    }
    if (!process_.send(json{{"result", ok}}, earlier(QDeadlineTimer(kStartupMs), wall_))) {
      childEnded(call.line);
      return false;
    }
    return true;
  }

  bool handleLog(const json& msg) {
    const std::string line = text(msg["log"]);
    const int at = lineOf(msg);
    const std::size_t cost = line.size() + 1; // empty lines count too, or they could flood
    if (outputBytes_ + cost > limits_.maxOutputBytes) {
      std::size_t room = limits_.maxOutputBytes - std::min(outputBytes_, limits_.maxOutputBytes);
      // Cut on a character boundary so the kept output stays valid UTF-8.
      while (room > 0 && room < line.size() && (static_cast<unsigned char>(line[room]) & 0xC0) == 0x80)
        --room;
      appendOutput(line.substr(0, room));
      fail(Status::OutputLimit, at,
           "the policy wrote more than " + std::to_string(limits_.maxOutputBytes) + " bytes of output");
      return false;
    }
    outputBytes_ += cost;
    appendOutput(line);
    if (skills_) skills_->log(line, at);
    return true;
  }

  void appendOutput(const std::string& line) {
    if (!result_.output.empty()) result_.output += '\n';
    result_.output += line;
  }

  void readIssues(const json& issues) {
    for (const json& i : issues) {
      if (!i.is_object()) continue;
      result_.issues.push_back({lineOf(i), text(i.value("message", json("problem")))});
    }
  }

  // Asks the child to stop at its pending call, then kills it anyway after a short grace.
  void cancelChild(Status status, const std::string& why) {
    process_.send(json{{"cancel", true}}, QDeadlineTimer(500));
    process_.finish(500);
    result_.status = status;
    if (!why.empty()) result_.issues.push_back({0, why});
  }

  // The child died by itself. Once the policy runs, that is the policy's doing (a crash of
  // the interpreter, the hard CPU limit), not a failure of the sandbox.
  void childEnded(int line) {
    int at = 0;
    const std::string why = process_.describeExit(&at);
    Status status = Status::Crashed;
    if (started_) {
      const int sig = process_.exitSignal();
      status = (sig == SIGKILL || sig == SIGXCPU) ? Status::Timeout : Status::RuntimeError;
    }
    fail(status, at > 0 ? at : line, why);
  }

  // Records why the run stopped and makes sure the child is gone.
  void fail(Status status, int line, const std::string& message) {
    process_.stop();
    result_.status = status;
    result_.issues.push_back({line, message});
  }

  PolicyResult take() { return std::move(result_); }

  static bool flag(const json& j, const char* key) {
    const auto it = j.find(key);
    return it != j.end() && it->is_boolean() && it->get<bool>();
  }
  static int lineOf(const json& j) {
    const auto it = j.find("line");
    return it != j.end() && it->is_number_integer() ? it->get<int>() : 0;
  }
  static std::string text(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }
  static std::string seconds(double s) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g s", s);
    return buf;
  }

  PolicyLimits limits_;
  SkillHandler* skills_;
  StepGate* gate_;
  // The child's working folder: empty, private, and removed with whatever is in it.
  QTemporaryDir workDir_{QDir::tempPath() + QStringLiteral("/adarpg-sandbox-XXXXXX")};
  SandboxProcess process_;
  QDeadlineTimer wall_;
  std::size_t outputBytes_ = 0;
  bool started_ = false; // the policy itself is running (past start-up and the check)
  PolicyResult result_;
};

// A launcher such as a pyenv shim costs ~0.5 s per start; the interpreter it selects is
// asked for its own path once per process and then started directly.
std::string behindLauncher(const QString& found) {
  static std::mutex mutex;
  static std::map<QString, std::string> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto hit = cache.find(found);
  if (hit != cache.end()) return hit->second;
  std::string real = found.toStdString();
  QProcess probe;
  probe.start(found, {QStringLiteral("-I"), QStringLiteral("-S"), QStringLiteral("-c"),
                      QStringLiteral("import sys; sys.stdout.write(sys.executable)")});
  if (probe.waitForStarted(kStartupMs) && probe.waitForFinished(kStartupMs) &&
      probe.exitStatus() == QProcess::NormalExit && probe.exitCode() == 0) {
    const QFileInfo info(QString::fromUtf8(probe.readAllStandardOutput()).trimmed());
    if (info.isAbsolute() && info.isFile() && info.isExecutable()) real = info.filePath().toStdString();
  }
  if (probe.state() != QProcess::NotRunning) {
    probe.kill();
    probe.waitForFinished(kReapMs);
  }
  cache.emplace(found, real);
  return real;
}

PolicyResult missingInterpreter(const std::string& requested) {
  PolicyResult r;
  r.status = Status::Crashed;
  r.issues.push_back({0, "no python3 interpreter was found (looked for '" + requested +
                             "'; set ADARPG_PYTHON or put python3 on PATH)"});
  return r;
}

} // namespace

const char* toString(PolicyResult::Status s) {
  switch (s) {
    case Status::Finished: return "finished";
    case Status::Rejected: return "rejected";
    case Status::RuntimeError: return "runtime error";
    case Status::Timeout: return "timeout";
    case Status::CallLimit: return "call limit";
    case Status::OutputLimit: return "output limit";
    case Status::Cancelled: return "cancelled";
    case Status::Crashed: return "crashed";
  }
  return "unknown";
}

std::string PolicyResult::summary() const {
  std::string s = toString(status);
  if (status == Status::Finished) {
    s += ": " + std::to_string(skillCalls) + " skill call" + (skillCalls == 1 ? "" : "s");
    return s;
  }
  if (issues.empty()) return s;
  s += ": ";
  if (issues.front().line > 0) s += "line " + std::to_string(issues.front().line) + ": ";
  s += issues.front().message;
  if (issues.size() > 1) s += " (and " + std::to_string(issues.size() - 1) + " more)";
  return s;
}

PolicyRunner::PolicyRunner(std::string python) : python_(std::move(python)) {
  if (python_.empty()) python_ = qEnvironmentVariable("ADARPG_PYTHON").toStdString();
  if (python_.empty()) python_ = "python3";
}

std::string PolicyRunner::interpreter() const {
  const QString spec = QString::fromStdString(python_);
  // A bare name is looked up on PATH; anything with a slash is taken as a path.
  QString found;
  if (!spec.contains(QLatin1Char('/'))) {
    found = QStandardPaths::findExecutable(spec);
  } else {
    const QFileInfo info(spec);
    if (info.isFile() && info.isExecutable()) found = info.absoluteFilePath();
  }
  return found.isEmpty() ? std::string() : behindLauncher(found);
}

std::vector<PolicyIssue> PolicyRunner::check(const std::string& code) const {
  const std::string python = interpreter();
  if (python.empty()) return missingInterpreter(python_).issues;
  PolicyLimits limits;
  limits.wallSeconds = kStartupMs / 1000.0 + 5;
  Session session(limits, nullptr);
  PolicyResult r = session.check(QString::fromStdString(python), code);
  if (r.status == Status::Finished) return {};
  if (r.status != Status::Rejected) {
    // The code could not be checked at all: say so rather than let it pass.
    for (PolicyIssue& i : r.issues) i.message = "cannot check the code: " + i.message;
  }
  return r.issues;
}

PolicyResult PolicyRunner::run(const std::string& code, SkillHandler& skills,
                               const PolicyLimits& limits) const {
  const std::string python = interpreter();
  if (python.empty()) return missingInterpreter(python_);
  Session session(limits, &skills, gate_.get());
  return session.run(QString::fromStdString(python), code);
}

} // namespace adarpg
