#pragma once
/// The options of an episode through the robot bridge (docs/cli.md): the robot's self-mask
/// (--self-mask, --self-mask-urdf) and the real arm's guard (--confirm-motion).
#include "core/robot/RobotBridgeEnvironment.h"

#include <QCommandLineParser>

#include <memory>
#include <optional>
#include <string>

namespace adarpg::cli {

void addRobotOptions(QCommandLineParser& p);

/// Reads --self-mask and --self-mask-urdf into `o` (the mask drawn by sim::ArmSelfMask); a usage
/// error message when one is wrong. Throws adarpg::Error for a model file that is refused.
std::optional<QString> readSelfMaskOptions(const QCommandLineParser& p, RobotBridgeOptions& o);

/// An episode may move a real arm (the server's hello says so, bridge::isRealHardware) only with
/// --confirm-motion, or once the operator has said yes on a terminal (stdin and stderr are
/// terminals) to its first motion, which `gate` then asks before it goes. Returns why it may not
/// run at all (no flag, no terminal), empty when it may; `how` says which way it was let go.
std::string guardRealArm(RobotBridgeEnvironment& bridge, bool confirmMotion, std::unique_ptr<Environment>& gate,
                         std::string& how);

} // namespace adarpg::cli
