#include "app/RobotOptions.h"

#include "sim/arm/ArmSelfMask.h"
#include "core/common/FileRead.h"
#include "core/common/PrintableText.h"
#include "core/robot/FirstMotionGate.h"

#include <QFileInfo>

#include <iostream>
#include <unistd.h>

namespace adarpg::cli {

void addRobotOptions(QCommandLineParser& p) {
  p.addOptions(
      {{"confirm-motion", "With --robot: let the episode move a real arm without asking on the terminal (the server "
                          "says it drives real hardware)."},
       {"self-mask",
        "With --robot: draw the robot's own pixels into each captured frame from its joint angles and the calibrated "
        "camera: auto (frames that come without a self-mask: a real camera), draw (every frame), off.",
        "MODE", "auto"},
       {"self-mask-urdf", "The arm model the self-mask draws (default: the embedded arm, a Franka Panda's kinematics).",
        "FILE"}});
}

std::optional<QString> readSelfMaskOptions(const QCommandLineParser& p, RobotBridgeOptions& o) {
  const QString mode = p.value("self-mask");
  if (mode == "auto")
    o.selfMaskMode = SelfMaskMode::Auto;
  else if (mode == "draw")
    o.selfMaskMode = SelfMaskMode::Draw;
  else if (mode == "off")
    o.selfMaskMode = SelfMaskMode::Off;
  else
    return QString("--self-mask is auto, draw or off, not '%1'").arg(mode);
  if (p.isSet("self-mask-urdf") && mode == "off")
    return QString("--self-mask-urdf draws a mask that --self-mask off turns off");
  if (o.selfMaskMode == SelfMaskMode::Off) return std::nullopt;
  std::string urdf, source, meshDir;
  if (p.isSet("self-mask-urdf")) {
    source = p.value("self-mask-urdf").toStdString();
    urdf = readRegularFile(source, 4 << 20, "an arm model (URDF)", "robot");
    meshDir = QFileInfo(p.value("self-mask-urdf")).absolutePath().toStdString();
  }
  o.selfMask = std::make_shared<sim::ArmSelfMask>(urdf, source, meshDir);
  return std::nullopt;
}

namespace {

bool yes(std::string answer) {
  for (char& c : answer) c = char(std::tolower(static_cast<unsigned char>(c)));
  while (!answer.empty() && std::isspace(static_cast<unsigned char>(answer.back()))) answer.pop_back();
  return answer == "yes" || answer == "y";
}

} // namespace

std::string guardRealArm(RobotBridgeEnvironment& bridge, bool confirmMotion, std::unique_ptr<Environment>& gate,
                         std::string& how) {
  if (!bridge.drivesRealArm()) return {};
  const std::string who = "the robot at " + bridge.url() + " (" + printable(bridge.serverName()) + ")";
  if (confirmMotion) {
    how = "--confirm-motion";
    return {};
  }
  if (!isatty(STDIN_FILENO) || !isatty(STDERR_FILENO))
    return who +
           (bridge.hardware().empty() ? " does not say what it drives, so it is taken for a real arm"
                                      : " drives a real arm") +
           ": pass --confirm-motion to let this episode move it, or run it on a terminal to confirm its first motion";
  how = "terminal";
  gate = std::make_unique<FirstMotionGate>(
      bridge,
      [who](const std::string& motion) {
        std::cerr << "adarpg: " << who << " drives a real arm. The episode's first motion: " << motion
                  << ".\nType yes to let it move the arm (anything else stops the episode): " << std::flush;
        std::string answer;
        return std::getline(std::cin, answer) && yes(answer);
      },
      "the operator did not confirm the first motion on " + who);
  return {};
}

} // namespace adarpg::cli
