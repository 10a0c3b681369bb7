#pragma once
/// `adarpg robot-server` ($ADARPG_BIN) as a child of a test on free loopback ports, and
/// `adarpg episode --json` runs against it, for the robot bridge suites.
#include "tests/AdarpgRun.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <nlohmann/json.hpp>

#include <string>

namespace adarpg::testfix {

/// `adarpg robot-server --task T --seed S --json EXTRA...`; killed when this goes. `endpoint`
/// stays empty when it did not come up.
struct RobotServerChild {
  QProcess p;
  std::string endpoint, control;
  explicit RobotServerChild(const QString& task = "bottle", int seed = 0, const QStringList& extra = {}) {
    p.start(qEnvironmentVariable("ADARPG_BIN"),
            QStringList{"robot-server", "--task", task, "--seed", QString::number(seed), "--bind", "tcp://127.0.0.1:0",
                        "--json"} +
                extra);
    if (!p.waitForStarted(10000)) return;
    while (!p.canReadLine() && p.state() == QProcess::Running)
      if (!p.waitForReadyRead(60000)) break;
    const auto j = nlohmann::json::parse(p.readLine().toStdString(), nullptr, false);
    if (j.is_object() && j.contains("endpoint") && j.contains("control")) {
      endpoint = j["endpoint"].get<std::string>();
      control = j["control"].get<std::string>();
    }
  }
  ~RobotServerChild() {
    if (p.state() == QProcess::NotRunning) return;
    p.kill();
    p.waitForFinished(5000);
  }
};

struct EpisodeRun {
  int status = -1;
  QJsonObject record; ///< the record `--json` printed; empty when none was
  QByteArray err;
};

/// `adarpg episode --json ARGS...`.
inline EpisodeRun runEpisode(const QStringList& args) {
  const Run r = runAdarpg(QStringList{"episode", "--json"} + args);
  return {r.status, QJsonDocument::fromJson(r.out.trimmed()).object(), r.err};
}

} // namespace adarpg::testfix
