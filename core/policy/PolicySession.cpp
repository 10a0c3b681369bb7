#include "core/policy/PolicySession.h"
#include "core/common/JsonRead.h"
#include "core/policy/SandboxProcess.h"
#include "core/policy/StepGate.h"
#include "core/skills/SkillApi.h"

#include <QElapsedTimer>
#include <QFile>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <csignal>
#include <cstdio>

namespace adarpg::sandbox {
namespace {

using json = nlohmann::json;
using Status = PolicyResult::Status;

// How long a policy being stopped gets to say where it is.
constexpr int kLocateMs = 1000;

QString runnerScript() {
  QFile f(QStringLiteral(":/policy/sandbox_runner.py"));
  if (!f.open(QIODevice::ReadOnly)) return {};
  return QString::fromUtf8(f.readAll());
}

// Strings from generated code may be invalid UTF-8; replace rather than throw.
std::string dumpLine(const json& j) { return j.dump(-1, ' ', false, json::error_handler_t::replace) + "\n"; }

// The skill table, as the runner makes its skill functions from it.
json skillTable() {
  json table = json::array();
  for (const SkillSpec& s : skillSpecs())
    table.push_back({{"name", s.name},
                     {"part", s.takesPart},
                     {"flag", s.flagName ? json(s.flagName) : json(nullptr)},
                     {"default", s.flagDefault}});
  return table;
}

/// One run (or check) of one policy.
class Session {
public:
  Session(const PolicyLimits& limits, SkillHandler* skills, StepGate* gate = nullptr)
      : limits_(limits), skills_(skills), gate_(gate),
        // A log line is JSON-escaped (up to 6 bytes a byte for control characters).
        process_(6 * limits.maxOutputBytes + 64 * 1024), wall_(deadlineIn(limits.wallSeconds)) {}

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
      if (!next(earlier(deadlineIn(limits_.computeSeconds), wall_), &msg, true)) return take();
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
      fail(Status::Rejected, 0,
           "the code is larger than " + std::to_string(limits_.maxCodeBytes / 1024) +
               " KiB; policies are short programs");
      return false;
    }
    const QString script = runnerScript();
    if (script.isEmpty()) {
      fail(Status::Crashed, 0, "the sandbox runner resource :/policy/sandbox_runner.py is missing");
      return false;
    }
    std::string error;
    if (!process_.start(python, script, &error)) {
      fail(Status::Crashed, 0, error);
      return false;
    }
    json first = {{"mode", mode},
                  {"code", code},
                  {"seed", limits_.seed},
                  {"limits", {{"cpu", std::max(0, limits_.cpuSeconds)}, {"memory_mib", std::max(0, limits_.memoryMiB)}}},
                  {"skills", skillTable()}};
    if (!process_.send(dumpLine(first), earlier(QDeadlineTimer(kStartupMs), wall_))) {
      fail(Status::Crashed, 0, process_.describeExit());
      return false;
    }
    return true;
  }

  // Reads and parses the next message; on failure the result is set and the child stopped.
  // `computing`: the policy runs between two messages, so the compute limit applies.
  bool next(QDeadlineTimer deadline, json* msg, bool computing = false) {
    std::string line;
    const auto cancelled = [this] { return skills_ && skills_->cancelled(); };
    for (bool read = false; !read;) {
      switch (process_.readLine(deadline, cancelled, &line)) {
      case SandboxProcess::Read::Line: read = true; break;
      case SandboxProcess::Read::Timeout:
        if (!started_) {
          fail(Status::Crashed, 0, "the sandbox did not answer within " + seconds(kStartupMs / 1000.0));
        } else if (wall_.hasExpired()) {
          fail(Status::Timeout, process_.stopAt(kLocateMs),
               "the policy ran longer than the wall-clock limit of " + seconds(limits_.wallSeconds));
        } else {
          // The compute limit counts the child's CPU time: on a loaded machine a policy that
          // was given little of it has not computed for long, however long it waited.
          const double now = process_.cpuSeconds();
          if (computing && now >= 0 && cpuMark_ >= 0 && now - cpuMark_ < limits_.computeSeconds) {
            deadline = earlier(deadlineIn(std::max(0.05, limits_.computeSeconds - (now - cpuMark_))), wall_);
            continue;
          }
          fail(Status::Timeout, process_.stopAt(kLocateMs),
               "the policy computed for more than " + seconds(limits_.computeSeconds) + " without calling a skill");
        }
        return false;
      case SandboxProcess::Read::TooLong:
        fail(Status::OutputLimit, started_ ? process_.stopAt(kLocateMs) : 0,
             "the policy wrote a line longer than the output limit");
        return false;
      case SandboxProcess::Read::Cancelled:
        cancelChild(Status::Cancelled, "cancelled by the operator", started_ ? process_.stopAt(kLocateMs) : 0);
        return false;
      case SandboxProcess::Read::Ended: childEnded(0); return false;
      }
    }
    cpuMark_ = process_.cpuSeconds(); // the policy computes afresh from here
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
    const SkillSpec* spec = findSkill(call.name);
    if (!spec) {
      fail(Status::Crashed, call.line, "unknown skill from the sandbox: " + call.name);
      return false;
    }
    // Only the arguments the table gives the skill are read.
    if (spec->flagName) call.flag = spec->flagDefault;
    if (msg.contains("args") && msg["args"].is_object()) {
      const json& args = msg["args"];
      if (spec->takesPart && args.contains("part") && args["part"].is_string())
        call.part = args["part"].get<std::string>();
      if (spec->flagName && args.contains(spec->flagName) && args[spec->flagName].is_boolean())
        call.flag = args[spec->flagName].get<bool>();
    }
    if (skills_ && skills_->cancelled()) {
      cancelChild(Status::Cancelled, "cancelled by the operator", call.line);
      return false;
    }
    if (result_.skillCalls >= limits_.maxSkillCalls) {
      result_.issues.push_back({call.line, "more than " + std::to_string(limits_.maxSkillCalls) + " skill calls"});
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
      cancelChild(Status::Cancelled, "cancelled by the operator", call.line);
      return false;
    }
    if (wall_.hasExpired()) {
      fail(Status::Timeout, call.line,
           "the policy ran longer than the wall-clock limit of " + seconds(limits_.wallSeconds));
      return false;
    }
    if (!process_.send(dumpLine(json{{"result", ok}}), earlier(QDeadlineTimer(kStartupMs), wall_))) {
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
      while (room > 0 && room < line.size() && (static_cast<unsigned char>(line[room]) & 0xC0) == 0x80) --room;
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
  void cancelChild(Status status, const std::string& why, int line = 0) {
    process_.send(dumpLine(json{{"cancel", true}}), QDeadlineTimer(500));
    process_.finish(500);
    result_.status = status;
    if (!why.empty()) result_.issues.push_back({line, why});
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
  SandboxProcess process_;
  QDeadlineTimer wall_;
  std::size_t outputBytes_ = 0;
  double cpuMark_ = -1;  // the child's CPU seconds when it last sent a message
  bool started_ = false; // the policy itself is running (past start-up and the check)
  PolicyResult result_;
};

} // namespace

PolicyResult checkInSandbox(const QString& python, const std::string& code, const PolicyLimits& limits) {
  Session session(limits, nullptr);
  return session.check(python, code);
}

PolicyResult runInSandbox(const QString& python, const std::string& code, const PolicyLimits& limits,
                          SkillHandler& skills, StepGate* gate) {
  Session session(limits, &skills, gate);
  return session.run(python, code);
}

} // namespace adarpg::sandbox
