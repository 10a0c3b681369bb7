#pragma once
/// Where the console's episodes run: the stored robot URL (SettingsKeys.h kRobotUrl), read when
/// each episode's scene is made, picks a robot bridge server or the simulator in process.
#include "widgets/session/EpisodeWorker.h"
#include "core/robot/SelfMask.h"

#include <functional>
#include <memory>

namespace adarpg::widgets {

/// Makes the robot's self-mask for each episode on a robot (the console's sim/ implementation).
using SelfMaskFactory = std::function<std::shared_ptr<SelfMask>()>;

/// A factory that makes a RobotBridgeEnvironment for a tcp:// robot URL in the settings (the
/// server's own scene: task and seed are its), and otherwise calls `simulator`. Frames from a
/// robot that come without a self-mask (a real camera) get one from `selfMask`, where given.
/// Throws adarpg::Error("robot", ...) naming the URL when no server answers.
EnvironmentFactory robotOrSimulator(EnvironmentFactory simulator, SelfMaskFactory selfMask = {});

} // namespace adarpg::widgets
