#include "widgets/session/RobotLink.h"

#include "core/robot/BridgeProtocol.h"
#include "core/robot/RobotProbe.h"

#include <QMetaObject>

#include <chrono>

namespace adarpg::widgets {

bool isRobotUrl(const QString& url) { return url.trimmed().startsWith(QLatin1String("tcp://")); }

RobotLink::RobotLink(QObject* parent) : QObject(parent) {}

RobotLink::~RobotLink() { stopThread(); }

void RobotLink::stopThread() {
  if (quit_) *quit_ = true;
  if (thread_.joinable()) thread_.join();
  quit_.reset();
  std::lock_guard<std::mutex> l(m_);
  control_.clear();
}

void RobotLink::connectTo(const QString& url) {
  stopThread();
  url_ = url.trimmed();
  if (!isRobotUrl(url_)) {
    state_ = State::Lost;
    text_ = tr("Robot: '%1' is not a robot URL (tcp://HOST:PORT)").arg(url_);
    Q_EMIT stateChanged(state_, text_);
    return;
  }
  state_ = State::Connecting;
  text_ = tr("Robot: connecting to %1…").arg(url_);
  Q_EMIT stateChanged(state_, text_);
  quit_ = std::make_shared<std::atomic<bool>>(false);
  thread_ = std::thread([this, u = url_.toStdString(), q = quit_] { run(u, q); });
}

void RobotLink::disconnectLink() {
  stopThread();
  state_ = State::Off;
  text_ = tr("Robot: not connected");
  Q_EMIT stateChanged(state_, text_);
}

void RobotLink::post(State s, const QString& text, bool realArm) {
  QMetaObject::invokeMethod(
      this,
      [this, s, text, realArm] {
        if (state_ == s && text_ == text && realArm_ == realArm) return;
        state_ = s;
        text_ = text;
        realArm_ = realArm;
        Q_EMIT stateChanged(s, text);
      },
      Qt::QueuedConnection);
}

void RobotLink::run(std::string url, std::shared_ptr<std::atomic<bool>> quit) {
  const QString u = QString::fromStdString(url);
  const RobotProbe p = probeRobot(url, 5);
  if (*quit) return;
  if (!p.ok) {
    post(State::Lost, tr("Robot: no link: %1").arg(QString::fromStdString(p.error)));
    return;
  }
  {
    std::lock_guard<std::mutex> l(m_);
    control_ = p.control;
  }
  const bool real = bridge::isRealHardware(p.hardware);
  const QString who = real ? tr("Robot: %1 at %2 (a real arm)").arg(QString::fromStdString(p.server), u)
                           : tr("Robot: %1 at %2").arg(QString::fromStdString(p.server), u);
  while (!*quit) {
    const RobotControlStatus s = controlHeartbeat(p.control, 2);
    if (*quit) return;
    if (!s.ok) {
      post(State::Lost, tr("Robot: link lost: %1").arg(QString::fromStdString(s.error)));
      return;
    }
    post(State::Connected,
         s.stopped  ? tr("%1, stopped (%2)").arg(who, QString::fromStdString(s.stopReason))
         : s.moving ? tr("%1, moving").arg(who)
                    : tr("%1, idle").arg(who),
         real);
    // Short slices: closing the window or connecting anew ends this thread promptly.
    for (int i = 0; i < int(kHeartbeatS * 20) && !*quit; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

bool RobotLink::emergencyStop(const QString& reason, QString* error, double ackTimeoutS) {
  std::string control;
  {
    std::lock_guard<std::mutex> l(m_);
    control = control_;
  }
  if (control.empty()) {
    if (error) *error = tr("no robot link (Connect first): the stop reached only the episode");
    return false;
  }
  const RobotControlStatus s = controlStop(control, reason.toStdString(), ackTimeoutS);
  if (!s.ok && error) *error = tr("the stop was sent but not acknowledged: %1").arg(QString::fromStdString(s.error));
  return s.ok;
}

} // namespace adarpg::widgets
