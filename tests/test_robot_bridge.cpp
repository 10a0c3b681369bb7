// The robot bridge against the real `adarpg robot-server` (started here on free loopback
// ports) and against test doubles: same verdicts as in process, and every failure of the link
// or the safety layer ends in a clear error or a recorded refusal, never a hang.
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/Episode.h"
#include "core/robot/RobotBridgeEnvironment.h"
#include "tests/RobotServerChild.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QtTest>
#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <csignal>
#include <memory>
#include <thread>

using namespace adarpg;
using nlohmann::json;
using testfix::EpisodeRun;
using Server = testfix::RobotServerChild;

namespace {

QString bin() { return qEnvironmentVariable("ADARPG_BIN"); }

/// A raw REQ socket: the test speaks the protocol itself, malformed on purpose where it says so.
struct Raw {
  zmq::context_t ctx{1};
  zmq::socket_t s{ctx, zmq::socket_type::req};
  explicit Raw(const std::string& url) {
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::rcvtimeo, 30000); // bounded: a server that never answers fails the test
    s.connect(url);
  }
  json ask(const std::string& text) {
    s.send(zmq::buffer(text), zmq::send_flags::none);
    return read();
  }
  json ask(const json& j) { return ask(j.dump()); }
  json read() {
    zmq::message_t m;
    if (!s.recv(m)) return json();
    json j = json::parse(m.to_string(), nullptr, false);
    while (m.more()) (void)s.recv(m);
    return j;
  }
};

json hello(double heartbeatS = 1) {
  return {{"op", "hello"}, {"protocol", bridge::kProtocolVersion}, {"heartbeat_s", heartbeatS}};
}

/// A free loopback port nobody listens on.
std::string closedEndpoint() {
  zmq::context_t ctx{1};
  zmq::socket_t s{ctx, zmq::socket_type::rep};
  s.bind("tcp://127.0.0.1:*");
  const std::string e = s.get(zmq::sockopt::last_endpoint);
  s.close();
  return e;
}

} // namespace

class TestRobotBridge : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void sameSeedSameVerdictInProcessAndThroughTheBridge() {
    for (const char* task : {"bottle", "door", "microwave"})
      for (int seed : {0, 1}) {
        const QString t = task, s = QString::number(seed);
        const EpisodeRun local = testfix::runEpisode({"--task", t, "--seed", s});
        Server server(t, seed);
        QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
        const EpisodeRun remote = testfix::runEpisode({"--seed", s, "--robot", QString::fromStdString(server.endpoint)});
        QCOMPARE(local.status, 0);
        QVERIFY2(remote.status == 0, remote.err.constData());
        const QString what = t + " seed " + s;
        QVERIFY2(remote.record["task"].toString() == t, qPrintable(what));
        QVERIFY2(local.record["success"] == remote.record["success"], qPrintable(what));
        QVERIFY2(local.record["verdict"] == remote.record["verdict"], qPrintable(what));
        QVERIFY2(local.record["primitive_calls"].toArray().size() == remote.record["primitive_calls"].toArray().size(),
                 qPrintable(what));
        QVERIFY(remote.record["backends"].toObject()["arm"].toString().startsWith("robot-bridge:"));
      }
  }

  void spawnStartsItsOwnServer() {
    const EpisodeRun local = testfix::runEpisode({"--task", "bottle", "--seed", "2"});
    const EpisodeRun spawned = testfix::runEpisode({"--task", "bottle", "--seed", "2", "--robot", "spawn"});
    QVERIFY2(spawned.status == 0, spawned.err.constData());
    QCOMPARE(spawned.record["verdict"], local.record["verdict"]);
  }

  void serverNotThereIsAClearError() {
    const std::string url = closedEndpoint();
    RobotBridgeOptions o;
    o.helloTimeoutS = 0.5;
    try {
      RobotBridgeEnvironment env(url, o);
      QFAIL("a server that is not there was accepted");
    } catch (const Error& e) {
      QCOMPARE(QString::fromStdString(e.stage()), QString("robot"));
      QVERIFY2(QString(e.what()).contains(QString::fromStdString(url)), e.what());
      QVERIFY2(QString(e.what()).contains("hello"), e.what());
    }
    // The CLI: the episode could not run (status 3), and says where it looked.
    const EpisodeRun r = testfix::runEpisode({"--robot", QString::fromStdString(url)});
    QCOMPARE(r.status, 3);
    QVERIFY2(r.err.contains(QByteArray::fromStdString(url)), r.err.constData());
    QVERIFY(!testfix::runEpisode({"--robot", "http://127.0.0.1:1"}).err.isEmpty());
  }

  void lateAnswerTimesOutAndTheSocketIsReset() {
    // A test double that answers hello, then answers the next request only after the client gave up.
    zmq::context_t ctx{1};
    zmq::socket_t rep{ctx, zmq::socket_type::rep};
    rep.set(zmq::sockopt::linger, 0);
    rep.bind("tcp://127.0.0.1:*");
    const std::string url = rep.get(zmq::sockopt::last_endpoint);
    std::thread slow([&rep] {
      zmq::message_t m;
      rep.set(zmq::sockopt::rcvtimeo, 20000);
      if (!rep.recv(m)) return;
      rep.send(zmq::buffer(json({{"ok", true}, {"protocol", bridge::kProtocolVersion}, {"task", "bottle"}}).dump()),
               zmq::send_flags::none);
      if (!rep.recv(m)) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(800));
      rep.send(zmq::buffer(json({{"ok", true}}).dump()), zmq::send_flags::none);
    });
    RobotBridgeOptions o;
    o.requestTimeoutS = 0.3;
    {
      RobotBridgeEnvironment env(url, o);
      QCOMPARE(QString::fromStdString(env.task()), QString("bottle"));
      try {
        env.arm().endEffector();
        QFAIL("a late answer was waited for");
      } catch (const Error& e) {
        QVERIFY2(QString(e.what()).contains("'state'") && QString(e.what()).contains(QString::fromStdString(url)),
                 e.what());
        QVERIFY2(QString(e.what()).contains("no reply"), e.what());
      }
      // The link is given up: the next request fails at once with the same reason.
      QVERIFY_THROWS_EXCEPTION(Error, env.camera().capture());
    }
    slow.join();
  }

  void dropMidEpisodeEndsTheEpisodeWithTheReason() {
    auto server = std::make_unique<Server>("bottle", 0);
    QVERIFY(!server->endpoint.empty());
    RobotBridgeOptions o;
    o.serverSilentS = 1;
    RobotBridgeEnvironment env(server->endpoint, o);
    EpisodeConfig cfg;
    cfg.policyCode = "grasp_part()\npull_part()\npull_part()\nrelease_part()\n";
    Episode ep(env, makeBackends({}), cfg);
    int calls = 0;
    // The server goes away after the first skill: the arm's next request must fail.
    ep.setSkillObserver([&](const SkillEvent&) {
      if (++calls == 1) {
        ::kill(pid_t(server->p.processId()), SIGKILL);
        server->p.waitForFinished(5000);
      }
    });
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QVERIFY(ep.finished());
    QCOMPARE(QString::fromStdString(r.errorStage), QString("execute"));
    QVERIFY2(QString::fromStdString(r.error).contains(QString::fromStdString(server->endpoint)), r.error.c_str());
    QVERIFY(r.infrastructureFailure);
    QVERIFY(!r.verdict.has_value()); // nobody is left to judge
  }

  void otherProtocolVersionIsRefusedNamingBoth() {
    Server server;
    Raw raw(server.endpoint);
    json j = raw.ask(json{{"op", "hello"}, {"protocol", 99}});
    QCOMPARE(j.value("ok", true), false);
    const QString e = QString::fromStdString(j.value("error", std::string()));
    QVERIFY2(e.contains("99") && e.contains("version 1"), qPrintable(e));
    j = raw.ask(json{{"op", "state"}, {"v", 7}});
    QCOMPARE(j.value("ok", true), false);
    QVERIFY(QString::fromStdString(j.value("error", std::string())).contains("7"));
  }

  void malformedAndOversizedRequestsGetAnErrorReply() {
    Server server;
    Raw raw(server.endpoint);
    for (const std::string& bad :
         {std::string("not json"), std::string("[1, 2]"), std::string("{\"op\": 3}"), std::string("{\"op\": \"fly\"}"),
          std::string("{\"op\": \"move_to\", \"pose\": 1}"), std::string(200 * 1024, 'x')}) {
      const json j = raw.ask(bad);
      QVERIFY2(j.is_object() && j.value("ok", true) == false, bad.substr(0, 40).c_str());
      QVERIFY(!j.value("error", std::string()).empty());
    }
    QVERIFY(
        QString::fromStdString(raw.ask(std::string(200 * 1024, 'x')).value("error", std::string())).contains("limit"));
    // Two frames in one request.
    raw.s.send(zmq::buffer(std::string("{\"op\":\"state\"}")), zmq::send_flags::sndmore);
    raw.s.send(zmq::buffer(std::string("tail")), zmq::send_flags::none);
    QCOMPARE(raw.read().value("ok", true), false);
    // A motion with a malformed pose after hello: an error reply, the server lives on.
    QVERIFY(raw.ask(hello(5)).value("ok", false));
    json move = {{"op", "move_to"}, {"pose", {{"p", {0, 0}}, {"q", {1, 0, 0, 0}}}}};
    QCOMPARE(raw.ask(move).value("ok", true), false);
    QVERIFY(raw.ask(json{{"op", "state"}}).value("ok", false));
  }

  void heartbeatTimeoutStopsTheArm() {
    Server server;
    Raw raw(server.endpoint);
    QVERIFY(raw.ask(hello(0.2)).value("ok", false));
    json s;
    for (int i = 0; i < 400; ++i) { // the raw client sends no heartbeat: the server must stop the arm
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      s = raw.ask(json{{"op", "state"}});
      if (s.value("stopped", false)) break;
      // Each request counts as hearing from the client: give the watch room to fire.
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
    }
    QVERIFY(s.value("stopped", false));
    QVERIFY2(QString::fromStdString(s.value("stop_reason", std::string())).contains("heartbeat"), s.dump().c_str());
    const json pose = s["pose"];
    json m = raw.ask(json{{"op", "move_to"}, {"pose", pose}, {"max_seconds", 1}});
    QCOMPARE(m.value("reached", true), false);
    QVERIFY2(QString::fromStdString(m.value("note", std::string())).startsWith("refused: the arm is stopped"),
             m.dump().c_str());
    QVERIFY(!m["safety"].empty());
    QVERIFY(raw.ask(json{{"op", "recover"}}).value("ok", false));
  }

  void stopDuringAMotionEndsItAtOnce() {
    Server server;
    RobotBridgeEnvironment env(server.endpoint);
    Pose target = env.arm().endEffector();
    target.position.z() += 0.3;
    MotionResult result;
    std::thread mover([&] { result = env.arm().moveTo(target, 20); });
    Raw ctl(server.control);
    bool moving = false;
    for (int i = 0; i < 2000 && !moving; ++i) moving = ctl.ask(json{{"op", "heartbeat"}}).value("moving", false);
    QVERIFY(env.emergencyStop("test"));
    mover.join();
    QVERIFY(moving);
    QVERIFY(!result.reached);
    QVERIFY2(QString::fromStdString(result.note).startsWith("stopped: emergency stop"), result.note.c_str());
    QVERIFY(result.seconds < 20);
    const auto events = env.safetyEvents();
    QVERIFY(std::any_of(events.begin(), events.end(),
                        [](const std::string& e) { return e.find("stop") != std::string::npos; }));
    // Latched: the next motion is refused until recover.
    QVERIFY(QString::fromStdString(env.arm().moveTo(target, 5).note).startsWith("refused"));
    env.recover();
    QVERIFY(QString::fromStdString(env.arm().moveTo(env.arm().endEffector(), 2).note).indexOf("refused") < 0);
  }

  void theGripperOpensToAWidthWhenAsked() {
    // A grasp's fingers shaped to the part: open only so far apart; a width with a close, or
    // one that is not a positive number, is an error reply.
    Server server;
    Raw raw(server.endpoint);
    raw.ask(hello());
    QVERIFY(raw.ask(json{{"op", "gripper"}, {"close", false}, {"width", 0.03}}).value("ok", false));
    const double shaped = raw.ask(json{{"op", "state"}})["gripper_width"].get<double>();
    QVERIFY2(std::abs(shaped - 0.03) < 0.003, qPrintable(QString::number(shaped)));
    for (const json& bad : {json{{"op", "gripper"}, {"close", true}, {"width", 0.03}},
                            json{{"op", "gripper"}, {"close", false}, {"width", -0.01}},
                            json{{"op", "gripper"}, {"close", false}, {"width", "wide"}}}) {
      const json r = raw.ask(bad);
      QVERIFY2(!r.value("ok", true) && QString::fromStdString(r.value("error", std::string())).contains("width"),
               r.dump().c_str());
    }
    raw.ask(json{{"op", "gripper"}, {"close", false}});
    QVERIFY(raw.ask(json{{"op", "state"}})["gripper_width"].get<double>() > 0.07); // fully open again
  }

  void helloSaysWhatTheServerDrivesAndItsJoints() {
    Server server;
    Raw raw(server.endpoint);
    const json h = raw.ask(hello());
    QCOMPARE(QString::fromStdString(h.value("hardware", std::string())), QString("simulator"));
    QCOMPARE(int(h["joint_names"].size()), 7);
    QVERIFY(std::find(h["capabilities"].begin(), h["capabilities"].end(), json("joint_state")) !=
            h["capabilities"].end());
    const json st = raw.ask(json{{"op", "state"}});
    QCOMPARE(int(st["joints"].size()), 7);
    QVERIFY(st["gripper_width"].get<double>() > 0.07); // open: 2 x 4 cm
    QCOMPARE(QString::fromStdString(raw.ask(json{{"op", "task"}}).value("hardware", std::string())),
             QString("simulator"));
    RobotBridgeEnvironment env(server.endpoint);
    QVERIFY(!env.drivesRealArm());
    Server real("bottle", 0, {"--declare-real"});
    RobotBridgeEnvironment arm(real.endpoint);
    QCOMPARE(QString::fromStdString(arm.hardware()), QString("real"));
    QVERIFY(arm.drivesRealArm());
    QVERIFY(bridge::isRealHardware("")); // a server that does not say is taken for an arm
  }

  void episodeOnARealArmMovesOnlyOnceConfirmed() {
    Server server("bottle", 0, {"--declare-real"});
    QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
    const QString url = QString::fromStdString(server.endpoint);
    const Pose before = RobotBridgeEnvironment(server.endpoint).arm().endEffector();
    // No flag, no terminal (the test's stdin is not one): refused before anything moves.
    const EpisodeRun refused = testfix::runEpisode({"--robot", url});
    QCOMPARE(refused.status, 2);
    QVERIFY2(refused.err.contains("drives a real arm") && refused.err.contains("--confirm-motion"),
             refused.err.constData());
    QVERIFY(refused.record.isEmpty());
    const Pose after = RobotBridgeEnvironment(server.endpoint).arm().endEffector();
    QVERIFY2((after.position - before.position).norm() < 1e-9, "the arm moved without a confirmation");
    // With the flag the episode runs, and its record says who let it move the arm.
    const EpisodeRun confirmed = testfix::runEpisode({"--robot", url, "--confirm-motion"});
    QVERIFY2(confirmed.status == 0, confirmed.err.constData());
    QVERIFY(!confirmed.record["primitive_calls"].toArray().isEmpty());
    QCOMPARE(confirmed.record["configuration"].toObject()["motion_confirmed_by"].toString(),
             QString("--confirm-motion"));
    // --confirm-motion without --robot is a usage error.
    QCOMPARE(testfix::runEpisode({"--confirm-motion"}).status, 2);
  }

  void episodeOnARealArmAsksOnTheTerminal() {
    if (QStandardPaths::findExecutable("script").isEmpty()) QSKIP("no script(1) to give the episode a terminal");
    for (const char* answer : {"no", "yes"}) {
      Server server("bottle", 0, {"--declare-real"});
      QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
      // script(1) runs the episode on a pseudo-terminal whose input is this process's writes.
      QProcess p;
      p.setProcessChannelMode(QProcess::MergedChannels);
      p.start("script", {"-qec", bin() + " episode --robot " + QString::fromStdString(server.endpoint), "/dev/null"});
      QVERIFY(p.waitForStarted(10000));
      QByteArray out;
      for (int i = 0; i < 600 && !out.contains("Type yes"); ++i) {
        p.waitForReadyRead(500);
        out += p.readAll();
      }
      QVERIFY2(out.contains("The episode's first motion"), out.constData());
      p.write(QByteArray(answer) + "\n");
      QVERIFY(p.waitForFinished(300000));
      out += p.readAll();
      if (QByteArray(answer) == "no") {
        QCOMPARE(p.exitCode(), 3);
        QVERIFY2(out.contains("the operator did not confirm the first motion"), out.constData());
      } else {
        QVERIFY2(p.exitCode() == 0, out.constData());
        QVERIFY2(out.contains("result (judged by the simulator)"), out.constData());
      }
    }
  }

  void limitsAreClampedRefusedOrCheckedByTheClient() {
    Server server;
    RobotBridgeOptions slow;
    slow.limits.maxSpeed = 0.05; // slower than the simulated arm can go: refused by the server
    {
      RobotBridgeEnvironment env(server.endpoint, slow);
      const MotionResult r = env.arm().moveTo(env.arm().endEffector(), 2);
      QVERIFY2(QString::fromStdString(r.note).startsWith("refused: the arm moves at"), r.note.c_str());
      QCOMPARE(int(env.safetyEvents().size()), 1);
    }
    RobotBridgeOptions fast;
    fast.limits.maxSpeed = 2.0; // above the server's cap: clamped, and said so
    RobotBridgeEnvironment env(server.endpoint, fast);
    const MotionResult r = env.arm().moveTo(env.arm().endEffector(), 2);
    QVERIFY(r.note.find("refused") == std::string::npos);
    QVERIFY(env.safetyEvents().size() == 1 && env.safetyEvents()[0].find("clamped") != std::string::npos);
    Pose far = env.arm().endEffector();
    far.position.x() = 5; // outside the workspace box: never sent
    const MotionResult out = env.arm().moveTo(far, 2);
    QVERIFY(!out.reached);
    QVERIFY2(QString::fromStdString(out.note).startsWith("refused by the client"), out.note.c_str());
    QCOMPARE(int(env.safetyEvents().size()), 2);
  }
};

QTEST_GUILESS_MAIN(TestRobotBridge)
#include "test_robot_bridge.moc"
