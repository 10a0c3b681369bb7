#pragma once
/// Runs generated Python control code in a separate, contained `python3 -I` process. Every
/// skill call of the policy is a request to the host, answered with the skill's feedback.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

class StepGate;

/// One call of the skill API made by the policy (docs/skill-api.md; the skills and what they
/// take are the table of skills/SkillApi.h).
struct SkillCall {
  std::string name; ///< a skill of the table, e.g. grasp_part
  std::string part; ///< the `part` text argument of a skill that takes one; empty when not given
  bool flag = true; ///< the skill's boolean flag (rotate_part(clockwise=...)), else true
  int line = 0;     ///< line of the policy source that made the call
};

/// The host side of the skill API.
class SkillHandler {
public:
  virtual ~SkillHandler() = default;
  /// Executes one skill and returns its success flag.
  virtual bool invoke(const SkillCall& call) = 0;
  /// A `log(message)` (or `print`) line from the policy.
  virtual void log(const std::string& message, int line) = 0;
  /// Polled between calls; true stops the policy with status Cancelled.
  virtual bool cancelled() const { return false; }
};

struct PolicyLimits {
  double wallSeconds = 600;   ///< whole run, skill time included
  double computeSeconds = 10; ///< longest the policy may compute between two calls
  int cpuSeconds = 20;        ///< RLIMIT_CPU of the child
  int memoryMiB = 256;        ///< RLIMIT_AS of the child
  int maxSkillCalls = 400;
  std::size_t maxOutputBytes = 64 * 1024; ///< log/print output kept; more stops the policy
  std::size_t maxCodeBytes = 256 * 1024;  ///< larger code is rejected unread
  std::uint64_t seed = 0;                 ///< seeds the policy's random(), for reproducible episodes
};

/// A problem found in the code, with its 1-based line (0 when not tied to a line).
struct PolicyIssue {
  int line = 0;
  std::string message;
};

struct PolicyResult {
  /// Crashed means the sandbox itself failed (it could not start, or broke the protocol);
  /// a policy that brings its interpreter down is a RuntimeError (or a Timeout, for the hard
  /// CPU limit), with the policy line when the interpreter's traceback names one.
  enum class Status { Finished, Rejected, RuntimeError, Timeout, CallLimit, OutputLimit, Cancelled, Crashed };
  Status status = Status::Crashed;
  std::vector<PolicyIssue> issues; ///< why it was rejected or failed
  int skillCalls = 0;
  std::string output; ///< log/print lines, capped
  bool ok() const { return status == Status::Finished; }
  /// One-line human summary, e.g. "rejected: line 3: import is not allowed".
  std::string summary() const;
};

const char* toString(PolicyResult::Status s);

class PolicyRunner {
public:
  /// `python` is the interpreter; empty means `python3` found on PATH.
  explicit PolicyRunner(std::string python = {});
  /// The interpreter that will run (resolved absolute path), for reporting.
  std::string interpreter() const;
  /// Static check only: the allow-list of syntax and names. Empty when the code may run.
  std::vector<PolicyIssue> check(const std::string& code) const;
  /// Checks, then runs `code` to completion, feeding every skill call to `skills`. The child
  /// runs in an empty temporary folder, removed afterwards.
  PolicyResult run(const std::string& code, SkillHandler& skills, const PolicyLimits& limits = {}) const;

  /// Step mode: every skill call of later runs passes `gate` first (nullptr: none). Time
  /// spent waiting for the operator does not count against the wall-clock limit.
  void setStepGate(std::shared_ptr<StepGate> gate) { gate_ = std::move(gate); }
  const std::shared_ptr<StepGate>& stepGate() const { return gate_; }

private:
  std::string python_;
  std::shared_ptr<StepGate> gate_;
};

} // namespace adarpg
