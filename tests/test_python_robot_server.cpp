// The robot-side reference server (robot-server/serve.py) with its labelled stand-in driver,
// driven by the C++ client the episode uses: hello, capture, state, a motion, an emergency stop
// on the control channel mid-motion, and the heartbeat timeout.
#include "core/common/Error.h"
#include "core/robot/RobotBridgeEnvironment.h"
#include "core/robot/RobotProbe.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QtTest>

#include <chrono>
#include <memory>
#include <thread>

using namespace adarpg;

namespace {

/// serve.py --driver stand-in on a free loopback port, stopped with SIGTERM.
struct PythonServer {
  QProcess process;
  std::string endpoint, control;
  explicit PythonServer(const QStringList& extra = {}) {
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(qEnvironmentVariable("ADARPG_PYTHON_ZMQ"),
                  QStringList{QStringLiteral(ADARPG_SOURCE_TREE "/robot-server/serve.py"), "--driver", "stand-in",
                              "--bind", "tcp://127.0.0.1:0", "--json"} +
                      extra);
    if (!process.waitForStarted(10000)) return;
    while (!process.canReadLine() && process.state() == QProcess::Running) process.waitForReadyRead(30000);
    const QJsonObject j = QJsonDocument::fromJson(process.readLine()).object();
    endpoint = j["endpoint"].toString().toStdString();
    control = j["control"].toString().toStdString();
  }
  ~PythonServer() {
    process.terminate();
    if (!process.waitForFinished(5000)) process.kill();
    process.waitForFinished(2000);
  }
};

} // namespace

class TestPythonRobotServer : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void helloCaptureStateAndMotion() {
    PythonServer server;
    QVERIFY2(!server.endpoint.empty(), "serve.py printed no endpoint");
    RobotBridgeEnvironment env(server.endpoint);
    QVERIFY2(QString::fromStdString(env.serverName()).contains("stand-in"), env.serverName().c_str());
    QCOMPARE(env.task(), std::string("stand-in"));
    const RobotProbe probe = probeRobot(server.endpoint, 5); // who is there, without a session
    QVERIFY2(probe.ok, probe.error.c_str());
    QCOMPARE(probe.control, server.control);
    const Frame f = env.camera().capture();
    QCOMPARE(f.width, 64);
    QCOMPARE(f.height, 48);
    QCOMPARE(f.rgb.size(), std::size_t(64 * 48 * 3));
    QCOMPARE(f.depth.at(0), 1.0f);
    QVERIFY(f.K.fx > 0);
    QCOMPARE(f.T_world_cam.translation().z(), 1.0);
    Pose target = env.arm().endEffector();
    QVERIFY(std::abs(target.position.x() - 0.4) < 1e-9);
    target.position.y() += 0.02;
    const MotionResult r = env.arm().moveTo(target, 5);
    QVERIFY2(r.reached, r.note.c_str());
    QVERIFY((env.arm().endEffector().position - target.position).norm() < 1e-9);
    QVERIFY(env.safetyEvents().empty());
    // Slower than the stand-in arm can go: refused by the server, recorded as a safety event.
    RobotBridgeOptions slow;
    slow.limits.maxSpeed = 0.05;
    RobotBridgeEnvironment slowEnv(server.endpoint, slow);
    const MotionResult refused = slowEnv.arm().moveTo(target, 5);
    QVERIFY(!refused.reached);
    QVERIFY2(QString::fromStdString(refused.note).startsWith("refused: the arm moves at 0.2 m/s"), refused.note.c_str());
    QVERIFY(!slowEnv.safetyEvents().empty());
  }

  void emergencyStopEndsAMotionAtOnce() {
    PythonServer server;
    RobotBridgeEnvironment env(server.endpoint);
    Pose target = env.arm().endEffector();
    target.position.z() += 0.4; // two seconds at the stand-in's 0.2 m/s
    MotionResult result;
    std::thread mover([&] { result = env.arm().moveTo(target, 20); });
    // A motion under way says so in the control channel's heartbeat replies: stop once it does.
    bool moving = false;
    for (int i = 0; i < 2000 && !moving; ++i) moving = controlHeartbeat(server.control, 5).moving;
    const bool stopped = env.emergencyStop("test");
    mover.join();
    QVERIFY(moving);
    QVERIFY(stopped);
    QVERIFY(!result.reached);
    QVERIFY2(QString::fromStdString(result.note).startsWith("stopped: emergency stop: test"), result.note.c_str());
    const auto events = env.safetyEvents();
    QVERIFY(std::any_of(events.begin(), events.end(),
                        [](const std::string& e) { return e.find("emergency stop") != std::string::npos; }));
    QVERIFY(QString::fromStdString(env.arm().moveTo(target, 5).note).startsWith("refused"));
    env.recover();
    QVERIFY2(env.arm().moveTo(env.arm().endEffector(), 2).reached, "a recovered arm takes motions again");
  }

  void heartbeatTimeoutStopsTheArm() {
    PythonServer server({"--heartbeat-timeout", "0.3"});
    RobotBridgeOptions o;
    o.heartbeatPeriodS = 3600; // this client goes silent after its hello
    o.serverSilentS = 7200;
    RobotBridgeEnvironment env(server.endpoint, o);
    Pose target = env.arm().endEffector();
    target.position.y() += 0.6; // three seconds: the watch fires during it
    const MotionResult r = env.arm().moveTo(target, 20);
    QVERIFY(!r.reached);
    QVERIFY2(QString::fromStdString(r.note).contains("no heartbeat from the client"), r.note.c_str());
  }

  void judgeIsRefusedAndTheServerGoesOn() {
    PythonServer server;
    QVERIFY(!server.endpoint.empty());
    RobotBridgeEnvironment env(server.endpoint);
    QVERIFY_THROWS_EXCEPTION(Error, env.judge()); // judge is for simulation only
    QCOMPARE(env.camera().capture().width, 64);
  }

  void helloSaysStandInUnlessDeclaredReal() {
    PythonServer standIn;
    QVERIFY(!standIn.endpoint.empty());
    RobotBridgeEnvironment env(standIn.endpoint);
    QCOMPARE(QString::fromStdString(env.hardware()), QString("stand-in"));
    QVERIFY(!env.drivesRealArm());
    QCOMPARE(QString::fromStdString(probeRobot(standIn.endpoint, 5).hardware), QString("stand-in"));
    PythonServer declared({"--declare-real"});
    QVERIFY(!declared.endpoint.empty());
    RobotBridgeEnvironment arm(declared.endpoint);
    QVERIFY(arm.drivesRealArm());
    QCOMPARE(QString::fromStdString(probeRobot(declared.endpoint, 5).hardware), QString("real"));
  }

  void framesWithoutJointsGetNoSelfMaskAndTheRecordSaysWhy() {
    // The stand-in's frames come without a self-mask and its state without joint angles.
    struct Everything : SelfMask {
      int drawn = 0;
      std::string name() const override { return "test mask"; }
      std::vector<std::uint8_t> draw(const Frame& f, const JointState&) override {
        ++drawn;
        return std::vector<std::uint8_t>(std::size_t(f.width) * f.height, 1);
      }
    };
    PythonServer server;
    auto mask = std::make_shared<Everything>();
    RobotBridgeOptions o;
    o.selfMask = mask;
    RobotBridgeEnvironment env(server.endpoint, o);
    QVERIFY(env.camera().capture().selfMask.empty());
    env.camera().capture();
    QCOMPARE(mask->drawn, 0);
    const auto events = env.safetyEvents();
    QCOMPARE(int(events.size()), 1); // said once, not at every capture
    QVERIFY2(QString::fromStdString(events[0]).contains("no self-mask drawn (test mask): the robot reports no joint"),
             events[0].c_str());
    o.selfMaskMode = SelfMaskMode::Draw; // a mask that must be drawn: the capture fails, saying why
    RobotBridgeEnvironment strict(server.endpoint, o);
    QVERIFY_THROWS_EXCEPTION(Error, strict.camera().capture());
  }
};

QTEST_GUILESS_MAIN(TestPythonRobotServer)
#include "test_python_robot_server.moc"
