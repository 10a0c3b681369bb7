#include "app/RobotServerCommand.h"
#include "app/CommandLine.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/robot/RobotBridgeServer.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <nlohmann/json.hpp>

#include <csignal>
#include <iostream>

namespace adarpg::cli {
namespace {

volatile std::sig_atomic_t quitSignal = 0;
void onSignal(int) { quitSignal = 1; }

QString ownExecutable() {
  const QString self = QStringLiteral("/proc/self/exe"); // this very build, even if rebuilt meanwhile
  return QFileInfo::exists(self) ? self : QCoreApplication::applicationFilePath();
}

} // namespace

int runRobotServer(const QStringList& args) {
  QCommandLineParser p;
  p.setApplicationDescription("Serve a simulated scene over the robot bridge protocol until SIGINT, SIGTERM or a "
                              "shutdown message.");
  p.addOptions({{"task", "Task name.", "T", "bottle"},
                {"seed", "Seed of the scene.", "S", "0"},
                {"object", "Object file on disk to build instead of the task's own.", "FILE"},
                {"bind", "Command endpoint (port 0: a free port; the control channel takes the next port).", "URL",
                 "tcp://127.0.0.1:5555"},
                {"control", "Control endpoint for heartbeats and stop (default: beside --bind).", "URL"},
                {"heartbeat-timeout", "Seconds of client silence after which the arm is stopped.", "S", "1"},
                {"max-speed", "Cartesian speed cap, m/s: faster requests are clamped.", "V", "0.25"},
                {"max-force", "Force cap, N: higher requests are clamped.", "F", "60"},
                {"declare-real",
                 "Say in hello that this server drives a real arm (it does not: for trying the client's real-arm "
                 "guards, step mode and motion confirmation, against the simulator)."},
                {"json", "Print the bound endpoints as one JSON line on stdout."}});
  if (auto done = parseCommand(p, args)) return *done;
  try {
    std::uint64_t seed = 0;
    if (!readSeed(p, seed)) return usageError("--seed must be a non-negative integer");
    RobotBridgeServerOptions o;
    bool ok[3] = {false, false, false};
    o.heartbeatTimeoutS = p.value("heartbeat-timeout").toDouble(&ok[0]);
    o.caps.maxSpeed = p.value("max-speed").toDouble(&ok[1]);
    o.caps.maxForce = p.value("max-force").toDouble(&ok[2]);
    if (!ok[0] || !ok[1] || !ok[2] || !(o.heartbeatTimeoutS > 0) || !(o.caps.maxSpeed > 0) || !(o.caps.maxForce > 0))
      return usageError("--heartbeat-timeout, --max-speed and --max-force take positive numbers");
    o.bind = p.value("bind").toStdString();
    o.control = p.value("control").toStdString();
    std::string task = p.value("task").toStdString();
    if (auto bad = readObjectTask(p, "task", task)) return usageError(*bad);
    sim::SceneOptions sceneOptions;
    sceneOptions.objectFile = p.value("object").toStdString();
    sim::SimScene scene(task, seed, sceneOptions);
    o.name = "adarpg-sim " + scene.task() + " seed " + std::to_string(seed);
    if (p.isSet("declare-real")) {
      o.hardware = bridge::kHardwareReal;
      o.name += " (declared a real arm)";
    }
    RobotBridgeServer server(scene, o);
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    if (p.isSet("json"))
      std::cout << nlohmann::json({{"endpoint", server.endpoint()},
                                   {"control", server.controlEndpoint()},
                                   {"task", scene.task()},
                                   {"seed", seed}})
                       .dump()
                << std::endl;
    else
      std::cerr << "adarpg robot-server: " << scene.task() << " seed " << seed << " on " << server.endpoint()
                << " (control " << server.controlEndpoint() << ")\n";
    server.run([] { return quitSignal != 0; });
    return 0;
  } catch (const Error& e) {
    std::cerr << "adarpg: " << e.stage() << ": " << e.what() << "\n";
    return 2;
  }
}

SpawnedRobotServer::SpawnedRobotServer(const std::string& task, std::uint64_t seed, const QString& objectFile)
    : process_(std::make_unique<QProcess>()) {
  QStringList args = {"robot-server",        "--task", QString::fromStdString(task), "--seed",
                      QString::number(seed), "--bind", "tcp://127.0.0.1:0",          "--json"};
  if (!objectFile.isEmpty()) args << "--object" << QFileInfo(objectFile).absoluteFilePath();
  process_->setProcessChannelMode(QProcess::SeparateChannels);
  process_->start(ownExecutable(), args);
  if (!process_->waitForStarted(10000))
    throw Error("robot", "the robot server did not start: " + process_->errorString().toStdString());
  // Building the scene takes a moment; the endpoint line comes once it listens.
  while (!process_->canReadLine() && process_->state() == QProcess::Running)
    if (!process_->waitForReadyRead(60000)) break;
  const QByteArray line = process_->readLine();
  const auto j = nlohmann::json::parse(line.toStdString(), nullptr, false);
  if (j.is_discarded() || !j.contains("endpoint") || !j["endpoint"].is_string()) {
    process_->waitForFinished(2000);
    const QString err = QString::fromUtf8(process_->readAllStandardError()).trimmed();
    process_->kill();
    process_->waitForFinished(2000);
    throw Error("robot",
                "the robot server did not come up" + (err.isEmpty() ? std::string() : ": " + err.toStdString()));
  }
  endpoint_ = j["endpoint"].get<std::string>();
}

SpawnedRobotServer::~SpawnedRobotServer() {
  if (process_->state() == QProcess::NotRunning) return;
  process_->terminate(); // SIGTERM: the server leaves its loop within a poll tick
  if (!process_->waitForFinished(5000)) {
    process_->kill();
    process_->waitForFinished(2000);
  }
}

} // namespace adarpg::cli
