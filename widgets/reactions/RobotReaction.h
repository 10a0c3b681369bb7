#pragma once
/// The console's robot actions: Connect (the link state in the status bar), Emergency stop
/// (toolbar button and Esc), Confirm motion (the first motion of each episode on a real
/// robot) and Step skill calls (every skill call waits for Step; on by default once a link is
/// made to a robot that drives a real arm). The stop goes out at once from the GUI thread: on
/// the bridge's control channel when a robot is linked, and to the episode (cancelled, an arm in
/// process held) in every case; the record's safety_events says so.
#include <QObject>
#include <QString>

class QAction;
class QWidget;

namespace adarpg::widgets {

class EpisodeSession;
class EpisodeStatusBar;
class RobotLink;

class RobotReaction : public QObject {
  Q_OBJECT
public:
  RobotReaction(EpisodeSession& session, EpisodeStatusBar& statusBar, QWidget* actionParent);

  QAction* connectAction() const { return connect_; }
  QAction* emergencyStopAction() const { return estop_; }
  QAction* confirmMotionAction() const { return confirm_; }
  /// Checkable: the session's step mode for skill calls (EpisodeSession::setStepCalls).
  QAction* stepCallsAction() const { return stepCalls_; }
  RobotLink& link() const { return *link_; }

  /// The stored robot URL changed (Settings): a tcp:// URL makes the first motion of each
  /// episode wait for Confirm motion; a running link to another robot is dropped.
  void setRobotUrl(const QString& url);
  /// Milliseconds the last emergency stop took to be acknowledged by the robot's control channel; -1 when none was.
  double lastStopAckMs() const { return lastStopAckMs_; }

  void retranslate();

Q_SIGNALS:
  void errorOccurred(const QString& stage, const QString& message);
  void message(const QString& stage, const QString& text);

private:
  void connectToRobot();
  void emergencyStop();
  void updateState();

  EpisodeSession& session_;
  EpisodeStatusBar& statusBar_;
  RobotLink* link_ = nullptr;
  QAction* connect_ = nullptr;
  QAction* estop_ = nullptr;
  QAction* confirm_ = nullptr;
  QAction* stepCalls_ = nullptr;
  QString url_;
  QString steppedFor_; ///< the real arm's URL step mode was turned on for (once a link, so the operator may turn it off)
  double lastStopAckMs_ = -1;
};

} // namespace adarpg::widgets
