#pragma once
/// Serves any Environment (the simulator, a test double) over the robot bridge protocol
/// (docs/robot.md): a command channel (REQ/REP) for capture, state and motions, and a control
/// channel (REQ/REP on a second port) for heartbeats and the emergency stop, which is read at
/// every control tick while a motion runs.
#include "core/robot/BridgeProtocol.h"
#include "core/robot/Environment.h"

#include <functional>
#include <memory>
#include <string>

namespace adarpg {

struct RobotBridgeServerOptions {
  /// Command endpoint; port 0 picks a free port (see endpoint()).
  std::string bind = "tcp://127.0.0.1:0";
  /// Control endpoint; empty: the command host on the next port, or a free one for port 0.
  std::string control;
  std::string name = "adarpg-sim";
  /// What hello and task say this server drives (bridge::kHardwareSimulator and the like): the
  /// client takes a real arm's precautions unless it says the simulator or a stand-in.
  std::string hardware = bridge::kHardwareSimulator;
  /// Seconds of silence from the client after which the arm is stopped; a hello may ask less.
  double heartbeatTimeoutS = 1.0;
  /// The most a motion may ask for: a request above is clamped to these, and the reply says so.
  bridge::MotionLimits caps;
  /// What the arm does on its own (the simulated arm's path speed and force limit): a request
  /// below cannot be honoured by an arm that cannot slow down, so the motion is refused.
  bridge::MotionLimits arm{0.2, 60};
  /// Offer `judge` (simulation only).
  bool judge = true;
};

class RobotBridgeServer {
public:
  /// Binds both channels; throws adarpg::Error("robot", ...) naming an endpoint that cannot be bound.
  RobotBridgeServer(Environment& env, RobotBridgeServerOptions options = {});
  ~RobotBridgeServer();
  RobotBridgeServer(const RobotBridgeServer&) = delete;
  RobotBridgeServer& operator=(const RobotBridgeServer&) = delete;

  /// The bound command and control endpoints, with their real ports.
  std::string endpoint() const;
  std::string controlEndpoint() const;

  /// Serves requests until a `shutdown` message, or until `quit` (asked every poll tick, at
  /// most 50 ms apart, and at every control tick of a motion) returns true.
  void run(const std::function<bool()>& quit = {});

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace adarpg
