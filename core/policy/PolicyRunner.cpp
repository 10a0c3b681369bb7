#include "core/policy/PolicyRunner.h"
#include "core/policy/PolicySession.h"
#include "core/policy/SandboxProcess.h"

#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QString>

#include <map>
#include <mutex>

namespace adarpg {
namespace {

using Status = PolicyResult::Status;
using sandbox::kReapMs;
using sandbox::kStartupMs;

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
  PolicyResult r = sandbox::checkInSandbox(QString::fromStdString(python), code, limits);
  if (r.status == Status::Finished) return {};
  if (r.status != Status::Rejected) {
    // The code could not be checked at all: say so rather than let it pass.
    for (PolicyIssue& i : r.issues) i.message = "cannot check the code: " + i.message;
  }
  return r.issues;
}

PolicyResult PolicyRunner::run(const std::string& code, SkillHandler& skills, const PolicyLimits& limits) const {
  const std::string python = interpreter();
  if (python.empty()) return missingInterpreter(python_);
  return sandbox::runInSandbox(QString::fromStdString(python), code, limits, skills, gate_.get());
}

} // namespace adarpg
