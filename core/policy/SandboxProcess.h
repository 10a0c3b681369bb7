#pragma once
/// The policy sandbox's child process, seen from the host: a `python3 -I -S` interpreter
/// started with no credentials in its environment, in an empty private working folder that
/// is removed with it, and a line channel to it over its pipes whose reads are bounded.
/// Only the policy runner's own files include this.
#include <QByteArray>
#include <QDeadlineTimer>
#include <QProcess>
#include <QString>
#include <QTemporaryDir>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace adarpg::sandbox {

constexpr int kStartupMs = 15000;  // interpreter start-up and static check
constexpr int kPollMs = 50;        // how often cancelled() is polled while waiting
constexpr int kExitGraceMs = 2000; // a finished child gets this long to exit by itself
constexpr int kReapMs = 5000;

/// A deadline `seconds` from now; not positive (or absurdly far) means none.
QDeadlineTimer deadlineIn(double seconds);
/// The sooner of two deadlines.
QDeadlineTimer earlier(const QDeadlineTimer& a, const QDeadlineTimer& b);

/// The child process and its line channel. Reads are bounded: a line longer than the cap
/// (or a flood of them) never makes the host hold more than about cap + one chunk.
class SandboxProcess {
public:
  enum class Read { Line, Timeout, Ended, TooLong, Cancelled };

  explicit SandboxProcess(std::size_t lineCap);
  ~SandboxProcess();
  SandboxProcess(const SandboxProcess&) = delete;
  SandboxProcess& operator=(const SandboxProcess&) = delete;

  /// Starts `python` on the runner `script` in a fresh working folder. On failure `error`
  /// says why (no folder, or the interpreter did not start).
  bool start(const QString& python, const QString& script, std::string* error);
  /// Writes one line (which ends in '\n') before `deadline`; false when the child is gone.
  bool send(const std::string& line, const QDeadlineTimer& deadline);
  /// The next line from the child, without its '\n'.
  Read readLine(const QDeadlineTimer& deadline, const std::function<bool()>& cancelled, std::string* line);

  /// Waits a little for a voluntary exit, then kills; always reaps.
  void finish(int graceMs);
  /// Kills the child if it runs, and reaps it.
  void stop();
  /// Stops a child that is running policy code: first asks its interpreter where it is
  /// (SIGUSR1, on which the runner's faulthandler writes the stack to stderr, even inside a
  /// long C call), waits up to `waitMs` for that, then kills and reaps it. Returns the policy
  /// line it was executing, 0 when it did not say.
  int stopAt(int waitMs);
  /// CPU seconds the child has used so far (user and system); negative when unknown.
  double cpuSeconds() const;

  /// Why the child ended by itself. `line` gets the policy line named by the interpreter's
  /// fatal-error traceback (the runner enables faulthandler), 0 when there is none.
  std::string describeExit(int* line = nullptr);
  /// The signal that ended the child, 0 when it exited.
  int exitSignal() const;

private:
  void drainStderr();
  /// The policy line of the innermost policy frame in the last stack dump or traceback
  /// in `text`, 0 when none names one.
  static int policyLineIn(const QByteArray& text);

  // The child's working folder: empty, private, and removed with whatever is in it.
  QTemporaryDir workDir_;
  QProcess proc_;
  std::size_t lineCap_;
  std::string pending_;
  std::size_t scanned_ = 0;
  std::vector<char> chunk_;
  QByteArray stderr_;
};

} // namespace adarpg::sandbox
