#pragma once
/// The real `adarpg` binary ($ADARPG_BIN) run as a child of a test, as a user runs it.
#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace adarpg::testfix {

struct Run {
  int status = -1; ///< the exit status; -1 when it was killed by a signal or did not finish
  QByteArray out, err;
};

/// Runs `adarpg args...`; one that does not finish within `timeoutMs` is killed.
inline Run runAdarpg(const QStringList& args, int timeoutMs = 300000) {
  QProcess p;
  p.start(qEnvironmentVariable("ADARPG_BIN"), args);
  Run r;
  if (!p.waitForFinished(timeoutMs)) {
    p.kill();
    p.waitForFinished();
    return r;
  }
  r.status = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  r.out = p.readAllStandardOutput();
  r.err = p.readAllStandardError();
  return r;
}

} // namespace adarpg::testfix
