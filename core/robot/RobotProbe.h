#pragma once
/// One-shot requests to a robot bridge server that start no session and clear no stop
/// (docs/robot.md): who is there (`task` on the command channel, which names the control
/// endpoint), how it is (`heartbeat` on the control channel) and an emergency stop sent on the
/// control channel alone. For a console's link display and its stop button; each call makes
/// its own socket, so any thread may call them.
#include <string>

namespace adarpg {

struct RobotProbe {
  bool ok = false;
  std::string error; ///< why not, naming the URL
  std::string server, task, instruction, control;
  std::string hardware; ///< what the server says it drives (bridge::isRealHardware); empty where it does not say
};

/// Asks `url` (tcp://HOST:PORT) for `task`, waiting at most `timeoutS`.
RobotProbe probeRobot(const std::string& url, double timeoutS);

struct RobotControlStatus {
  bool ok = false;
  std::string error;
  bool moving = false, stopped = false;
  std::string stopReason;
};

/// A heartbeat on the control endpoint `control`; the reply says whether the arm moves or is stopped.
RobotControlStatus controlHeartbeat(const std::string& control, double timeoutS);

/// Sends `stop` with `reason` on the control endpoint and waits at most `timeoutS` for its
/// acknowledgement. The request is queued for sending before this returns.
RobotControlStatus controlStop(const std::string& control, const std::string& reason, double timeoutS);

} // namespace adarpg
