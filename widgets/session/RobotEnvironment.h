#pragma once
/// Where the console's episodes run: the stored robot URL (SettingsKeys.h kRobotUrl), read when
/// each episode's scene is made, picks a robot bridge server or the simulator in process.
#include "widgets/session/EpisodeWorker.h"

namespace adarpg::widgets {

/// A factory that makes a RobotBridgeEnvironment for a tcp:// robot URL in the settings (the
/// server's own scene: task and seed are its), and otherwise calls `simulator`. Throws
/// adarpg::Error("robot", ...) naming the URL when no server answers.
EnvironmentFactory robotOrSimulator(EnvironmentFactory simulator);

} // namespace adarpg::widgets
