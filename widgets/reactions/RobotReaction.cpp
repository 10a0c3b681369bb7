#include "widgets/reactions/RobotReaction.h"

#include "widgets/session/EpisodeSession.h"
#include "widgets/session/RobotLink.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/window/EpisodeStatusBar.h"

#include <QAction>
#include <QElapsedTimer>
#include <QSettings>
#include <QWidget>

namespace adarpg::widgets {

RobotReaction::RobotReaction(EpisodeSession& session, EpisodeStatusBar& statusBar, QWidget* actionParent)
    : QObject(actionParent), session_(session), statusBar_(statusBar), link_(new RobotLink(this)) {
  connect_ = new QAction(actionParent);
  connect_->setObjectName(QStringLiteral("actionConnectRobot"));
  estop_ = new QAction(actionParent);
  estop_->setObjectName(QStringLiteral("actionEmergencyStop"));
  estop_->setShortcut(Qt::Key_Escape);
  // Reachable from any dock or editor of the window, whatever has the focus there (not from a
  // dialog, where Esc closes the dialog).
  estop_->setShortcutContext(Qt::WindowShortcut);
  confirm_ = new QAction(actionParent);
  confirm_->setObjectName(QStringLiteral("actionConfirmMotion"));
  confirm_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return));
  stepCalls_ = new QAction(actionParent);
  stepCalls_->setObjectName(QStringLiteral("actionStepCalls"));
  stepCalls_->setCheckable(true);
  stepCalls_->setShortcut(Qt::Key_F7);
  actionParent->addAction(estop_);
  actionParent->addAction(confirm_);
  actionParent->addAction(stepCalls_);
  connect(stepCalls_, &QAction::toggled, this, [this](bool on) {
    session_.setStepCalls(on);
    Q_EMIT message(QStringLiteral("robot"), on ? tr("step skill calls: on (each skill call waits for Step)")
                                               : tr("step skill calls: off (Run lets the skill calls go)"));
  });
  connect(connect_, &QAction::triggered, this, &RobotReaction::connectToRobot);
  connect(estop_, &QAction::triggered, this, &RobotReaction::emergencyStop);
  connect(confirm_, &QAction::triggered, this, [this] {
    if (!session_.motionNeedsConfirmation()) return;
    session_.confirmMotion();
    Q_EMIT message(QStringLiteral("robot"), tr("first motion confirmed by the operator"));
    updateState();
  });
  connect(link_, &RobotLink::stateChanged, this, [this](RobotLink::State state, const QString& text) {
    statusBar_.showRobotLink(text, state == RobotLink::State::Lost);
    // A real arm: skill calls step one at a time unless the operator turns it off (once a link).
    if (link_->realArm() && steppedFor_ != link_->url()) {
      steppedFor_ = link_->url();
      stepCalls_->setChecked(true);
      statusBar_.showMessage(
          tr("%1 drives a real arm: each skill call waits for Step (Space); Step skill calls (%2) turns that off")
              .arg(link_->url(), stepCalls_->shortcut().toString(QKeySequence::NativeText)),
          10000);
    }
    updateState();
  });
  connect(&session_, &EpisodeSession::callWaitingChanged, this, [this](int line, const QString& skill) {
    if (line > 0 && session_.motionNeedsConfirmation())
      statusBar_.showMessage(tr("Line %1: %2 is this episode's first motion on the robot: Confirm motion (%3) lets "
                                "it go, Esc stops")
                                 .arg(line)
                                 .arg(skill, confirm_->shortcut().toString(QKeySequence::NativeText)));
    updateState();
  });
  // An episode on a robot links to it, so that the stop button reaches its control channel.
  connect(&session_, &EpisodeSession::episodeStarted, this, [this] {
    if (isRobotUrl(url_) && (link_->state() != RobotLink::State::Connected || link_->url() != url_)) connectToRobot();
  });
  setRobotUrl(QSettings().value(settings::kRobotUrl).toString());
  retranslate();
}

void RobotReaction::setRobotUrl(const QString& url) {
  url_ = url.trimmed();
  session_.setConfirmFirstMotion(isRobotUrl(url_));
  if (link_->state() != RobotLink::State::Off && link_->url() != url_) link_->disconnectLink();
  statusBar_.showRobotLink(
      isRobotUrl(url_)
          ? (link_->state() == RobotLink::State::Off ? tr("Robot: %1, not connected").arg(url_) : link_->text())
          : tr("Robot: the simulator in process"));
  updateState();
}

void RobotReaction::connectToRobot() {
  if (!isRobotUrl(url_)) {
    Q_EMIT errorOccurred(QStringLiteral("robot"),
                         url_.isEmpty() ? tr("no robot URL is set (Settings: Robot); episodes run in the simulator")
                                        : tr("the robot URL '%1' is not tcp://HOST:PORT").arg(url_));
    return;
  }
  link_->connectTo(url_);
}

void RobotReaction::emergencyStop() {
  const QString reason = tr("operator (emergency stop button or Esc)");
  // The robot first: its control channel is read at every control tick, whatever the
  // episode's command channel is waiting for.
  if (link_->state() == RobotLink::State::Connected) {
    QElapsedTimer t;
    t.start();
    QString error;
    if (link_->emergencyStop(reason, &error))
      lastStopAckMs_ = t.nsecsElapsed() / 1e6;
    else
      Q_EMIT errorOccurred(QStringLiteral("robot"), error);
  } else if (isRobotUrl(url_)) {
    Q_EMIT errorOccurred(QStringLiteral("robot"),
                         tr("no link to %1: the stop reached the episode only (Connect links the robot)").arg(url_));
  }
  session_.emergencyStop(reason);
  statusBar_.showMessage(tr("Emergency stop: %1").arg(reason), 10000);
  Q_EMIT message(QStringLiteral("robot"), tr("emergency stop: %1").arg(reason));
  updateState();
}

void RobotReaction::updateState() { confirm_->setEnabled(session_.motionNeedsConfirmation()); }

void RobotReaction::retranslate() {
  connect_->setText(tr("Connect to robot"));
  connect_->setToolTip(tr("Link to the robot bridge server named in Settings and show its state in the status bar"));
  estop_->setText(tr("Emergency stop"));
  estop_->setToolTip(tr("Stop the arm now, whatever the episode is doing (Esc)"));
  confirm_->setText(tr("Confirm motion"));
  confirm_->setToolTip(tr("Let the first motion of this episode go on the robot (%1)")
                           .arg(confirm_->shortcut().toString(QKeySequence::NativeText)));
  stepCalls_->setText(tr("Step skill calls"));
  stepCalls_->setToolTip(tr("Every skill call waits for Step (Space), under Run too; on by default with a real arm "
                            "(%1)")
                             .arg(stepCalls_->shortcut().toString(QKeySequence::NativeText)));
}

} // namespace adarpg::widgets
