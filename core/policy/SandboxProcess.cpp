#include "core/policy/SandboxProcess.h"
#include "core/common/StaleFolders.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QThread>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <mutex>
#include <sys/prctl.h>
#include <unistd.h>

namespace adarpg::sandbox {
namespace {

// Enough for a stack dump of 100 frames (faulthandler's most), innermost first; messages quote
// only the last kStderrQuoted bytes.
constexpr qsizetype kStderrTail = 16 * 1024;
constexpr qsizetype kStderrQuoted = 2000;
constexpr std::size_t kChunk = 64 * 1024;

int remainingMs(const QDeadlineTimer& d) {
  const qint64 ms = d.remainingTime();
  if (ms < 0) return kPollMs; // forever
  return static_cast<int>(std::min<qint64>(ms, kPollMs));
}

// The working folders are named after the host's process id; those of hosts that were killed
// (SIGKILL runs no destructor) are removed the first time a host of this user starts a sandbox.
QString workFolderTemplate() {
  static std::once_flag cleaned;
  std::call_once(cleaned, [] { removeStaleFolders(QDir::tempPath(), QStringLiteral("adarpg-sandbox-")); });
  return ownedPrefix(QDir::tempPath() + QStringLiteral("/adarpg-sandbox-")) + QStringLiteral("XXXXXX");
}

} // namespace

QDeadlineTimer deadlineIn(double seconds) {
  if (!(seconds > 0) || seconds > 1e7) return QDeadlineTimer(QDeadlineTimer::Forever);
  return QDeadlineTimer(static_cast<qint64>(std::ceil(seconds * 1000.0)));
}

QDeadlineTimer earlier(const QDeadlineTimer& a, const QDeadlineTimer& b) {
  return a.deadlineNSecs() <= b.deadlineNSecs() ? a : b;
}

SandboxProcess::SandboxProcess(std::size_t lineCap)
    : workDir_(workFolderTemplate()), lineCap_(lineCap), chunk_(kChunk) {}

SandboxProcess::~SandboxProcess() { stop(); }

bool SandboxProcess::start(const QString& python, const QString& script, std::string* error) {
  if (!workDir_.isValid()) {
    *error = "cannot create a working folder for the sandbox: " + workDir_.errorString().toStdString();
    return false;
  }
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
  proc_.setWorkingDirectory(workDir_.path());
  proc_.setProcessChannelMode(QProcess::SeparateChannels);
  proc_.setProgram(python);
  proc_.setArguments({QStringLiteral("-I"), QStringLiteral("-S"), QStringLiteral("-c"), script});
  // The child dies with the thread that started it: a host killed outright (SIGKILL, a bench
  // worker's timeout) must not leave a busy policy running until its CPU limit. Should the
  // host have died between fork and prctl, the child sees a new parent and leaves at once.
  const pid_t host = ::getpid();
  proc_.setChildProcessModifier([host] {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != host) ::_exit(125);
  });
  proc_.start(QIODevice::ReadWrite);
  if (!proc_.waitForStarted(kStartupMs)) {
    *error = "could not start " + python.toStdString() + ": " + proc_.errorString().toStdString();
    return false;
  }
  return true;
}

bool SandboxProcess::send(const std::string& data, const QDeadlineTimer& deadline) {
  if (proc_.write(data.data(), static_cast<qint64>(data.size())) != static_cast<qint64>(data.size())) return false;
  while (proc_.bytesToWrite() > 0) {
    if (proc_.state() == QProcess::NotRunning || deadline.hasExpired()) return false;
    proc_.waitForBytesWritten(remainingMs(deadline));
    drainStderr();
  }
  return true;
}

SandboxProcess::Read SandboxProcess::readLine(const QDeadlineTimer& deadline, const std::function<bool()>& cancelled,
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
    if (!proc_.waitForReadyRead(remainingMs(deadline)) && waited.elapsed() < 1 && proc_.state() != QProcess::NotRunning)
      QThread::msleep(kPollMs / 5);
  }
}

void SandboxProcess::finish(int graceMs) {
  if (proc_.state() != QProcess::NotRunning) proc_.waitForFinished(graceMs);
  stop();
}

void SandboxProcess::stop() {
  if (proc_.state() != QProcess::NotRunning) {
    proc_.kill();
    proc_.waitForFinished(kReapMs);
  }
  drainStderr();
}

int SandboxProcess::policyLineIn(const QByteArray& text) {
  // The last dump or traceback is the one that ended the child; a faulthandler dump lists the
  // innermost frame first, a Python traceback last.
  static const QRegularExpression where(QStringLiteral("File \"<policy>\", line (\\d+)"));
  const QString s = QString::fromUtf8(text);
  const qsizetype dump = s.lastIndexOf(QStringLiteral("(most recent call first)"));
  const qsizetype traceback = s.lastIndexOf(QStringLiteral("(most recent call last)"));
  if (traceback > dump) {
    int at = 0;
    for (auto it = where.globalMatch(s, traceback); it.hasNext();) at = it.next().captured(1).toInt();
    return at;
  }
  const QRegularExpressionMatch m = where.match(s, std::max<qsizetype>(dump, 0));
  return m.hasMatch() ? m.captured(1).toInt() : 0;
}

int SandboxProcess::stopAt(int waitMs) {
  int at = 0;
  if (proc_.state() == QProcess::Running && proc_.processId() > 0) {
    drainStderr();
    const QByteArray before = stderr_;
    stderr_.clear();
    if (::kill(static_cast<pid_t>(proc_.processId()), SIGUSR1) == 0) {
      static const QRegularExpression complete(QStringLiteral("File \"<policy>\", line \\d+ in "));
      QElapsedTimer waited;
      waited.start();
      while (waited.elapsed() < waitMs && proc_.state() == QProcess::Running) {
        proc_.waitForReadyRead(10); // stdout stays pending; stderr is read meanwhile
        drainStderr();
        if (complete.match(QString::fromUtf8(stderr_)).hasMatch()) break;
      }
      at = policyLineIn(stderr_);
    }
    stderr_ = before + stderr_;
    if (stderr_.size() > kStderrTail) stderr_ = stderr_.right(kStderrTail);
  }
  stop();
  return at;
}

double SandboxProcess::cpuSeconds() const {
  if (proc_.state() != QProcess::Running || proc_.processId() <= 0) return -1;
  QFile f(QStringLiteral("/proc/%1/stat").arg(proc_.processId()));
  if (!f.open(QIODevice::ReadOnly)) return -1;
  const QByteArray stat = f.read(4096);
  // Fields after the command name (which is in parentheses and may hold spaces): state is
  // field 3, utime and stime are fields 14 and 15.
  const qsizetype close = stat.lastIndexOf(')');
  if (close < 0) return -1;
  const QList<QByteArray> fields = stat.mid(close + 2).split(' ');
  if (fields.size() < 13) return -1;
  static const long ticks = ::sysconf(_SC_CLK_TCK);
  return double(fields[11].toLongLong() + fields[12].toLongLong()) / double(ticks > 0 ? ticks : 100);
}

std::string SandboxProcess::describeExit(int* line) {
  stop();
  const QString tail = QString::fromUtf8(stderr_.right(kStderrQuoted)).trimmed();
  const int at = policyLineIn(stderr_);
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

int SandboxProcess::exitSignal() const { return proc_.exitStatus() == QProcess::CrashExit ? proc_.exitCode() : 0; }

void SandboxProcess::drainStderr() {
  if (!proc_.isOpen()) return; // never started
  const QByteArray e = proc_.readAllStandardError();
  if (e.isEmpty()) return;
  stderr_.append(e);
  if (stderr_.size() > kStderrTail) stderr_ = stderr_.right(kStderrTail);
}

} // namespace adarpg::sandbox
