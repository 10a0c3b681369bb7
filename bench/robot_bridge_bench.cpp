// The robot bridge's costs on loopback, against `adarpg robot-server` (a child of this
// program) and the same scene in process: capture rate at 640x480, the overhead of one skill
// step (a 6 mm Cartesian move and the pose queries around it), and the stop latency from the
// stop message to the arm at rest.
//   usage: adarpg-robot-bridge-bench ADARPG [captures] [steps]
#include "sim/SimScene.h"
#include "core/robot/RobotBridgeEnvironment.h"

#include <QCoreApplication>
#include <QProcess>
#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

using namespace adarpg;
using Clock = std::chrono::steady_clock;

namespace {

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

/// One skill step as the skills take it: where am I, a short straight move, where am I now.
double stepMs(Arm& arm, int steps) {
  Pose p = arm.endEffector();
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) {
    p = arm.endEffector();
    p.position.z() += (i % 2 ? -0.006 : 0.006);
    arm.moveTo(p, 2);
    (void)arm.endEffector();
  }
  return msSince(t0) / steps;
}

double captureMs(RgbdCamera& cam, int n) {
  cam.capture(); // the first one builds the renderer
  const auto t0 = Clock::now();
  for (int i = 0; i < n; ++i) cam.capture();
  return msSince(t0) / n;
}

} // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s ADARPG [captures] [steps]\n", argv[0]);
    return 2;
  }
  const int captures = argc > 2 ? std::atoi(argv[2]) : 30;
  const int steps = argc > 3 ? std::atoi(argv[3]) : 20;
  QProcess server;
  server.start(argv[1], {"robot-server", "--task", "bottle", "--seed", "0", "--bind", "tcp://127.0.0.1:0", "--json"});
  if (!server.waitForStarted(10000)) return 3;
  while (!server.canReadLine() && server.state() == QProcess::Running)
    if (!server.waitForReadyRead(60000)) break;
  const auto hello = nlohmann::json::parse(server.readLine().toStdString(), nullptr, false);
  if (!hello.is_object() || !hello.contains("endpoint")) return 3;
  const std::string url = hello["endpoint"].get<std::string>(), control = hello["control"].get<std::string>();

  sim::SimScene local("bottle", 0);
  RobotBridgeEnvironment remote(url);
  const double capLocal = captureMs(local.camera(), captures), capRemote = captureMs(remote.camera(), captures);
  // State round trip alone: the smallest request.
  auto t0 = Clock::now();
  for (int i = 0; i < 200; ++i) (void)remote.arm().endEffector();
  const double stateMs = msSince(t0) / 200;
  const double stepLocal = stepMs(local.arm(), steps), stepRemote = stepMs(remote.arm(), steps);

  // Stop latency: a long motion, the stop once the server says it is moving, the reply at rest.
  Pose up = remote.arm().endEffector();
  up.position.z() += 0.25;
  MotionResult moved;
  Clock::time_point stopSent;
  std::thread mover([&] { moved = remote.arm().moveTo(up, 20); });
  {
    zmq::context_t ctx{1};
    zmq::socket_t ctl{ctx, zmq::socket_type::req};
    ctl.set(zmq::sockopt::linger, 0);
    ctl.connect(control);
    for (int i = 0; i < 4000; ++i) {
      ctl.send(zmq::buffer(std::string("{\"op\":\"heartbeat\"}")), zmq::send_flags::none);
      zmq::message_t m;
      if (!ctl.recv(m)) break;
      if (nlohmann::json::parse(m.to_string(), nullptr, false).value("moving", false)) break;
    }
  }
  stopSent = Clock::now();
  remote.emergencyStop("bench");
  mover.join();
  const double stopMs = msSince(stopSent);
  remote.shutdownServer();
  server.waitForFinished(5000);

  std::printf("capture 640x480: in process %.1f ms (%.1f frames/s), through the bridge %.1f ms (%.1f frames/s)\n",
              capLocal, 1000 / capLocal, capRemote, 1000 / capRemote);
  std::printf("state round trip: %.3f ms\n", stateMs);
  std::printf("skill step (pose, 6 mm move, pose): in process %.2f ms, through the bridge %.2f ms (+%.2f ms)\n",
              stepLocal, stepRemote, stepRemote - stepLocal);
  std::printf("stop: motion reply at rest %.1f ms after the stop was sent (note: %s)\n", stopMs, moved.note.c_str());
  return 0;
}
