#pragma once
/// An Environment whose camera and arm are on the other end of the robot bridge protocol
/// (docs/robot.md): a real arm's server or `adarpg robot-server`. Every request has a receive
/// timeout; a server that is not there, answers late or goes silent (its heartbeats stop)
/// raises adarpg::Error("robot", ...) naming the URL and the request, and every later request
/// fails at once with the same reason. Motions are checked against the workspace box (and the
/// joint limits, where the server gives them) before they are sent, and carry speed and force
/// limits the server enforces.
#include "core/robot/BridgeProtocol.h"
#include "core/robot/Environment.h"
#include "core/robot/SelfMask.h"

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

namespace adarpg {

struct RobotBridgeOptions {
  double helloTimeoutS = 5;    ///< the first request: is a server there at all
  double requestTimeoutS = 10; ///< a reply to any other request (motions add 4x their max seconds)
  double heartbeatPeriodS = 0.2;
  /// The server is taken for gone after this long without a heartbeat reply.
  double serverSilentS = 5;
  /// Asked of the server: it stops the arm after this long without hearing from the client.
  double heartbeatTimeoutS = 1;
  bridge::MotionLimits limits;
  /// No motion target outside this box (world frame, metres) is sent.
  Eigen::Vector3d workspaceMin{-0.2, -0.9, -0.05}, workspaceMax{1.2, 0.9, 1.3};
  /// Draws the robot's own pixels into captured frames (from the joints `state` reports), as
  /// selfMaskMode says; none: frames keep what the server sent.
  std::shared_ptr<SelfMask> selfMask;
  SelfMaskMode selfMaskMode = SelfMaskMode::Auto;
};

class RobotBridgeEnvironment : public Environment {
public:
  /// Connects to `url` (tcp://HOST:PORT) and says hello. Throws adarpg::Error("robot", ...)
  /// when no server answers, or it speaks another protocol version.
  explicit RobotBridgeEnvironment(const std::string& url, RobotBridgeOptions options = {});
  ~RobotBridgeEnvironment() override;

  std::string task() const override;
  std::string instruction() const override;
  RgbdCamera& camera() override;
  Arm& arm() override;
  /// The simulator's verdict through the bridge; throws for a server without `judge`.
  Verdict judge() override;
  std::vector<std::string> safetyEvents() const override;

  const std::string& url() const;
  /// The server's name and capabilities, as its hello said.
  std::string serverName() const;
  std::vector<std::string> capabilities() const;
  /// What the server says it drives (hello's `hardware`; empty from a server that does not say).
  std::string hardware() const;
  /// True unless the server says it is the simulator or a stand-in (bridge::isRealHardware).
  bool drivesRealArm() const;
  /// Sends `stop` on the control channel, so it is seen while a motion runs; callable from
  /// any thread. Returns false when the server did not acknowledge it in time.
  bool emergencyStop(const std::string& reason = "operator");
  /// Asks a stopped arm to take motions again (after a stop or a heartbeat timeout).
  void recover();
  /// Asks the server to exit (robot-server started by this client).
  void shutdownServer();

  struct Impl;

private:
  std::unique_ptr<Impl> d;
};

} // namespace adarpg
