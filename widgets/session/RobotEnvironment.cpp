#include "widgets/session/RobotEnvironment.h"

#include "widgets/session/RobotLink.h"
#include "widgets/session/SettingsKeys.h"
#include "core/robot/RobotBridgeEnvironment.h"

#include <QSettings>

#include <stdexcept>

namespace adarpg::widgets {

EnvironmentFactory robotOrSimulator(EnvironmentFactory simulator, SelfMaskFactory selfMask) {
  return [simulator = std::move(simulator),
          selfMask = std::move(selfMask)](const std::string& task, std::uint64_t seed) -> std::unique_ptr<Environment> {
    // Read on the episode thread from a QSettings of its own (QSettings is reentrant).
    const QString url = QSettings().value(settings::kRobotUrl).toString().trimmed();
    if (isRobotUrl(url)) {
      RobotBridgeOptions o;
      if (selfMask) o.selfMask = selfMask(); // drawn on this thread, where the episode captures
      return std::make_unique<RobotBridgeEnvironment>(url.toStdString(), o);
    }
    if (!url.isEmpty())
      throw std::runtime_error("the robot URL '" + url.toStdString() +
                               "' in Settings is not tcp://HOST:PORT (empty: the simulator in process)");
    if (!simulator) throw std::runtime_error("no simulator was given to the console");
    return simulator(task, seed);
  };
}

} // namespace adarpg::widgets
