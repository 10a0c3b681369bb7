#pragma once
/// `adarpg robot-server`: a simulated scene behind the robot bridge protocol (docs/robot.md),
/// and the child server that `episode --robot spawn` starts for its own task and seed.
#include <QProcess>
#include <QStringList>

#include <memory>
#include <string>

namespace adarpg::cli {

int runRobotServer(const QStringList& args);

/// A `robot-server --json` child of this process on a free loopback port, stopped (shutdown
/// message, then kill) when this goes.
class SpawnedRobotServer {
public:
  /// Starts it and waits for the endpoint line. Throws adarpg::Error("robot", ...) with the
  /// child's own error when it does not come up.
  SpawnedRobotServer(const std::string& task, std::uint64_t seed, const QString& objectFile);
  ~SpawnedRobotServer();
  const std::string& endpoint() const { return endpoint_; }

private:
  std::unique_ptr<QProcess> process_;
  std::string endpoint_;
};

} // namespace adarpg::cli
