// The console against a real `adarpg robot-server` child on a loopback port: Connect shows the
// link state in the status bar; an episode on the robot holds its first motion for the
// operator's confirmation; Esc during the running episode stops it through the bridge's
// control channel and the record says why.
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"
#include "widgets/reactions/RobotReaction.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/RobotEnvironment.h"
#include "widgets/session/RobotLink.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/EpisodeToolBar.h"
#include "widgets/window/MainWindow.h"

#include <QAction>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

#include <algorithm>
#include <memory>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kStageTimeoutMs = 120000; // a stage may take tens of seconds on a loaded CPU

/// `adarpg robot-server` for bottle, seed 0, on free loopback ports; SIGTERM at the end.
struct RobotServer {
  QProcess process;
  QString endpoint;
  explicit RobotServer(const QStringList& extra = {}) {
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(qEnvironmentVariable("ADARPG_BIN"), QStringList{"robot-server", "--task", "bottle", "--seed", "0",
                                                                  "--bind", "tcp://127.0.0.1:0", "--json"} +
                                                          extra);
    if (!process.waitForStarted(10000)) return;
    while (!process.canReadLine() && process.state() == QProcess::Running) process.waitForReadyRead(60000);
    endpoint = QJsonDocument::fromJson(process.readLine()).object().value("endpoint").toString();
  }
  ~RobotServer() {
    process.terminate();
    if (!process.waitForFinished(10000)) process.kill();
    process.waitForFinished(2000);
  }
};

ConsoleSetup robotSetup() {
  ConsoleSetup s;
  BackendChoice choice; // oracle grounding and uniform scores: the quickest stages
  choice.grounder = "oracle";
  choice.variant = Variant::NoAffordance;
  s.backends = makeBackends(choice);
  s.config.variant = choice.variant;
  s.environment = robotOrSimulator([](const std::string& task, std::uint64_t seed) -> std::unique_ptr<Environment> {
    return std::make_unique<sim::SimScene>(task, seed);
  });
  return s;
}

} // namespace

class TestConsoleRobot : public QObject {
  Q_OBJECT
  std::unique_ptr<RobotServer> server_;
  std::unique_ptr<MainWindow> window_;

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("AdaRPG-test"));
    QCoreApplication::setApplicationName(QStringLiteral("test_console_robot"));
  }

  void init() {
    // A robot that says it drives a real arm for the test named so (the simulator all the same).
    const bool real = QString(QTest::currentTestFunction()).contains("RealArm");
    server_ = std::make_unique<RobotServer>(real ? QStringList{"--declare-real"} : QStringList{});
    QVERIFY2(!server_->endpoint.isEmpty(), "the robot server printed no endpoint");
    QSettings().clear();
    QSettings().setValue(settings::kRobotUrl, server_->endpoint);
    window_ = std::make_unique<MainWindow>(robotSetup());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(QTest::qWaitForWindowActive(window_.get())); // Esc is a shortcut of the active window
  }

  void cleanup() {
    window_.reset();
    server_.reset();
  }

  void connectShowsTheLinkState() {
    auto& bar = *window_->findChild<EpisodeStatusBar*>();
    QVERIFY2(bar.robotLinkText().contains("not connected"), qPrintable(bar.robotLinkText()));
    window_->robot()->connectAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(window_->robot()->link().state() == RobotLink::State::Connected, kStageTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(bar.robotLinkText().contains("idle"), kStageTimeoutMs);
    QVERIFY2(bar.robotLinkText().contains("adarpg-sim bottle seed 0") && bar.robotLinkText().contains(server_->endpoint),
             qPrintable(bar.robotLinkText()));
    // The server goes away: the heartbeat goes unanswered and the link shows it.
    server_.reset();
    QTRY_VERIFY_WITH_TIMEOUT(window_->robot()->link().state() == RobotLink::State::Lost, kStageTimeoutMs);
    QVERIFY2(bar.robotLinkText().contains("link lost"), qPrintable(bar.robotLinkText()));
  }

  void aRealArmStepsEverySkillCallByDefault() {
    EpisodeSession& session = window_->session();
    QAction* stepCalls = window_->robot()->stepCallsAction();
    QVERIFY(!stepCalls->isChecked()); // off until a link says the arm is real
    window_->startEpisode(QStringLiteral("bottle"), 0);
    QTRY_VERIFY_WITH_TIMEOUT(session.hasEpisode() && !session.busy(), kStageTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(window_->robot()->link().state() == RobotLink::State::Connected, kStageTimeoutMs);
    QVERIFY(window_->robot()->link().realArm());
    QTRY_VERIFY_WITH_TIMEOUT(stepCalls->isChecked(), kStageTimeoutMs);
    QVERIFY(session.stepsCalls());
    QVERIFY(window_->findChild<EpisodeStatusBar*>()->robotLinkText().contains("a real arm"));
    QSignalSpy calls(&session, &EpisodeSession::skillEvent);
    session.runToEnd();
    QTRY_VERIFY_WITH_TIMEOUT(session.motionNeedsConfirmation(), kStageTimeoutMs);
    window_->robot()->confirmMotionAction()->trigger();
    // Confirmed, that call goes alone: the next one waits for Step, under Run too.
    QTRY_VERIFY_WITH_TIMEOUT(calls.count() == 1 && session.waitingCall().has_value(), kStageTimeoutMs);
    QVERIFY(!session.motionNeedsConfirmation());
    QTest::qWait(300);
    QCOMPARE(calls.count(), 1);
    window_->findChild<EpisodeToolBar*>()->stepAction()->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(calls.count() == 2 && session.waitingCall().has_value(), kStageTimeoutMs);
    // The operator turns step mode off; nothing goes by itself, Run then lets the rest go.
    stepCalls->setChecked(false);
    QVERIFY(!session.stepsCalls());
    QTest::qWait(300);
    QCOMPARE(calls.count(), 2);
    session.runToEnd();
    QTRY_VERIFY_WITH_TIMEOUT(!session.busy() && session.next() == Stage::Done, kStageTimeoutMs);
    QVERIFY(calls.count() > 2);
    // The operator's choice stands while the link does: a new episode does not turn it on again.
    window_->startEpisode(QStringLiteral("bottle"), 0);
    QTRY_VERIFY_WITH_TIMEOUT(session.hasEpisode() && !session.busy(), kStageTimeoutMs);
    QTest::qWait(1200); // two heartbeats of the link
    QVERIFY(!stepCalls->isChecked());
  }

  void escDuringARunningEpisodeStopsItThroughTheBridge() {
    EpisodeSession& session = window_->session();
    QVERIFY(session.confirmsFirstMotion());                     // a tcp:// robot: the first motion waits
    QVERIFY(!window_->robot()->stepCallsAction()->isChecked()); // the simulator: Run runs freely
    window_->startEpisode(QStringLiteral("bottle"), 0);
    QTRY_VERIFY_WITH_TIMEOUT(session.hasEpisode() && !session.busy(), kStageTimeoutMs);
    QTRY_VERIFY_WITH_TIMEOUT(window_->robot()->link().state() == RobotLink::State::Connected, kStageTimeoutMs);
    QCOMPARE(session.record().backends.at("arm").rfind("robot-bridge:", 0), std::size_t(0));
    session.runToEnd();
    // Run does not let the first motion go on a robot: it waits for Confirm motion.
    QTRY_VERIFY_WITH_TIMEOUT(session.motionNeedsConfirmation(), kStageTimeoutMs);
    QVERIFY(window_->robot()->confirmMotionAction()->isEnabled());
    QVERIFY(session.busy());
    QSignalSpy calls(&session, &EpisodeSession::skillEvent);
    window_->robot()->confirmMotionAction()->trigger();
    QVERIFY(!session.motionNeedsConfirmation());
    QTRY_VERIFY_WITH_TIMEOUT(calls.count() >= 1, kStageTimeoutMs); // the policy moves the arm
    QTest::keyClick(window_.get(), Qt::Key_Escape);
    QVERIFY2(window_->robot()->lastStopAckMs() >= 0, "the robot's control channel acknowledged the stop");
    QTRY_VERIFY_WITH_TIMEOUT(!session.busy(), kStageTimeoutMs);
    const EpisodeRecord& r = session.record();
    QString events;
    for (const auto& e : r.safetyEvents) events += QString::fromStdString(e) + "\n";
    // The record says why: the operator's stop, and what the robot reported of it.
    QVERIFY2(events.contains("stop: emergency stop (operator"), qPrintable(events));
    QVERIFY2(!r.success(), "a stopped episode did not finish its task");
    QVERIFY(!r.error.empty());
    // The server latched the stop: the link's heartbeat reports it.
    QTRY_VERIFY_WITH_TIMEOUT(window_->findChild<EpisodeStatusBar*>()->robotLinkText().contains("stopped"),
                             kStageTimeoutMs);
  }
};

QTEST_MAIN(TestConsoleRobot)
#include "test_console_robot.moc"
