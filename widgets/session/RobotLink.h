#pragma once
/// The console's link to a robot bridge server (docs/robot.md), apart from any episode: Connect
/// asks who is there (`task`, which starts no session and clears no stop) on a thread of its
/// own, then keeps a heartbeat on the control channel to show whether the arm moves or is
/// stopped. The emergency stop goes out on the control channel from the caller's thread at
/// once, never behind the episode's command channel.
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace adarpg::widgets {

/// True for a robot URL the bridge client takes (tcp://HOST:PORT); empty means the simulator in process.
bool isRobotUrl(const QString& url);

class RobotLink : public QObject {
  Q_OBJECT
public:
  enum class State { Off, Connecting, Connected, Lost };

  explicit RobotLink(QObject* parent = nullptr);
  /// Ends the heartbeat thread (within its 50 ms slice).
  ~RobotLink() override;

  /// Connects to `url` anew (any link before is dropped); returns at once, stateChanged says how it went.
  void connectTo(const QString& url);
  void disconnectLink();

  State state() const { return state_; }
  QString url() const { return url_; }
  /// The line the status bar shows, e.g. "Robot: adarpg-sim bottle seed 3 at tcp://..., idle".
  QString text() const { return text_; }
  /// Once connected: whether the server drives a real arm (bridge::isRealHardware of what its
  /// task reply says; a server that does not say counts as one).
  bool realArm() const { return state_ == State::Connected && realArm_; }

  /// Sends `stop` with `reason` on the control channel now and waits at most `ackTimeoutS` for
  /// the acknowledgement (the server reads the control channel at every control tick). False,
  /// with `error`, when there is no link or no acknowledgement came.
  bool emergencyStop(const QString& reason, QString* error, double ackTimeoutS = 0.25);

  /// Heartbeat period while connected, seconds.
  static constexpr double kHeartbeatS = 0.5;

Q_SIGNALS:
  void stateChanged(adarpg::widgets::RobotLink::State state, const QString& text);

private:
  void run(std::string url, std::shared_ptr<std::atomic<bool>> quit);
  /// Called on the link's thread: hands the new state to the GUI thread.
  void post(State s, const QString& text, bool realArm = false);
  void stopThread();

  State state_ = State::Off;
  bool realArm_ = false;
  QString url_, text_;
  std::thread thread_;
  std::shared_ptr<std::atomic<bool>> quit_;
  mutable std::mutex m_;
  std::string control_; ///< the control endpoint, once known (guarded by m_)
};

} // namespace adarpg::widgets
