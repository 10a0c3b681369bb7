// Stepping skill calls in the console, widget tier (offscreen): stop, pause and run around a
// waiting call, the moments a click on a stage or a call shows, errors marked at their line, and
// the highlighter.
#include "tests/ConsoleFixture.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/session/EpisodeMoment.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/MainWindow.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/PythonHighlighter.h"
#include "widgets/session/ConsoleSettings.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/dialogs/BenchmarkRunDialog.h"
#include "widgets/session/BenchmarkRunJob.h"
#include "widgets/panels/PolicyPanel.h"
#include "widgets/panels/ReasoningPanel.h"
#include "widgets/dialogs/SettingsDialog.h"
#include "tests/ApplySettings.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/views/SceneView.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/dialogs/ShortcutsDialog.h"
#include "widgets/views/VtkView.h"
#include "sim/SimScene.h"
#include "widgets/dialogs/NewEpisodeDialog.h"
#include "widgets/reactions/NewEpisodeReaction.h"
#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeFolder.h"
#include <QAction>
#include <map>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QSettings>
#include <QPlainTextEdit>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QApplication>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QWheelEvent>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QTimer>
#include <QTextBlock>

using namespace adarpg;
using namespace adarpg::widgets;
using namespace adarpg::testfix;

class TestConsoleStepping : public QObject, protected ConsoleFixture {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() { initSuite("test_console_stepping"); }
  void init() {
    openWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void stopCancelsARunningPolicy() {
    QVERIFY(startBottle(3));
    bool executing = false;
    connect(&window_->session(), &EpisodeSession::stageStarted, this,
            [&](Stage s) { executing = executing || s == Stage::Execute; });
    find<QAction>("actionRun")->trigger();
    QVERIFY(QTest::qWaitFor([&] { return executing; }, kStageTimeoutMs));
    QVERIFY(find<QAction>("actionStop")->isEnabled());
    QTest::qWait(300); // let the policy make a call or two
    find<QAction>("actionStop")->trigger();
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy(); }, kStageTimeoutMs));
    QCOMPARE(window_->session().next(), Stage::Judge); // stopped before judging
    QVERIFY2(logText().contains("stopped by the operator"), qPrintable(logText()));
    QVERIFY(step(Stage::Judge)); // and the episode can still be judged
  }

  // Clicking a finished stage or a skill call shows the image, mask and cloud of that moment.
  void clickingAStageOrACallShowsThatMoment() {
    QVERIFY(startBottle(3));
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    find<QAction>("actionRun")->trigger();
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    auto* camera = find<CameraView>("cameraView");
    auto* affordance = window_->affordanceView();
    QVERIFY(camera->hasMask() && affordance->hasGrasp());
    const auto click = [](QTreeWidget* list, int row) {
      QTreeWidgetItem* item = list->topLevelItem(row);
      list->scrollToItem(item); // the call list follows the latest call
      QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
    };
    const auto row = [](Stage s) { return static_cast<int>(s); };
    click(stages(), row(Stage::Capture));
    QVERIFY(camera->hasImage());
    QVERIFY(!camera->hasMask());
    QCOMPARE(camera->boxCount(), 0);
    QCOMPARE(affordance->partPointCount(), 0);
    QVERIFY(find<QLabel>("momentLabel")->text().contains("after the capture stage"));
    click(stages(), row(Stage::Segment));
    QVERIFY(camera->hasMask() && camera->boxCount() > 0);
    QCOMPARE(affordance->partPointCount(), 0);
    click(stages(), row(Stage::Lift));
    QCOMPARE(affordance->partPointCount(), static_cast<int>(window_->session().record().cloud.size()));
    QVERIFY(!affordance->hasGrasp());

    auto* calls = find<SkillCallsPanel>("skillCallList");
    QVERIFY(calls->topLevelItemCount() > 0);
    const SkillEvent& first = window_->session().record().skillEvents.front();
    click(calls, 0);
    const QString text = find<QLabel>("momentLabel")->text();
    QVERIFY2(
        text.startsWith(
            QStringLiteral("Call 1, line %1: %2(").arg(first.call.line).arg(QString::fromStdString(first.call.name))) &&
            text.contains(first.result ? "returned True" : "returned False"),
        qPrintable(text));
    QCOMPARE(affordance->hasGrasp(), first.grasp.has_value());
    QVERIFY(camera->hasMask());
    QCOMPARE(find<PolicyEditor>("policyEditor")->executingLine(), first.call.line);
  }

  // A call after a part named mid-policy shows that part's grounding; stages clear in order.
  void momentsPickTheArtifactsOfTheirTime() {
    EpisodeRecord r;
    r.frame.width = 2;
    r.frame.height = 1;
    r.frame.rgb = {1, 2, 3, 4, 5, 6};
    r.boxes = {Box{}};
    r.cloud.points = {Eigen::Vector3f(0, 0, 0)};
    r.scores = {0.5f};
    r.code.code = "grasp_part('the handle')";
    r.verdict = Verdict{};
    SkillEvent a, b, c;
    a.call.name = "grasp_part";
    a.call.line = 1;
    b.call.name = "grasp_part";
    b.call.part = "the handle";
    b.call.line = 2;
    b.result = true;
    GraspChoice g;
    g.point = g.normal = Eigen::Vector3d::Zero(); // the moment shows the pose and count, not these
    g.selected = 7;
    b.grasp = g;
    c.call.name = "rotate_part";
    c.call.line = 3;
    c.note = "turned 0.3 rad";
    r.skillEvents = {a, b, c};
    PartGrounding handle;
    handle.text = "the handle";
    handle.line = 2;
    handle.boxes = {Box{}, Box{}};
    handle.cloud.points = {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)};
    handle.scores = {0.1f, 0.2f, 0.9f};
    r.partGroundings = {handle};

    const EpisodeMoment first = momentAtCall(r, 0);
    QCOMPARE(first.partGrounding, -1);
    QCOMPARE(first.record.cloud.size(), std::size_t(1));
    QVERIFY(!first.record.grasp.has_value());
    QCOMPARE(first.record.skillEvents.size(), std::size_t(1));
    const EpisodeMoment third = momentAtCall(r, 2);
    QCOMPARE(third.partGrounding, 0);
    QCOMPARE(third.record.cloud.size(), std::size_t(3));
    QCOMPARE(third.record.boxes.size(), std::size_t(2));
    QCOMPARE(third.record.frame.rgb, r.frame.rgb); // the grounding kept no image: the capture's
    QVERIFY(third.record.grasp && third.record.grasp->selected == 7);
    QVERIFY(!third.record.verdict);
    const QString text = describeCall(r, third, 2);
    QVERIFY2(text.contains("Call 3, line 3: rotate_part(clockwise=True) returned False") &&
                 text.contains("turned 0.3 rad") && text.contains("\"the handle\" grounded at line 2"),
             qPrintable(text));
    QVERIFY_THROWS_EXCEPTION(std::out_of_range, momentAtCall(r, 3));

    const EpisodeMoment grounded = momentAfterStage(r, Stage::Ground);
    QCOMPARE(grounded.record.boxes.size(), std::size_t(1));
    QVERIFY(grounded.record.cloud.size() == 0 && grounded.record.scores.empty() && grounded.record.code.code.empty());
    QVERIFY(grounded.record.skillEvents.empty() && !grounded.record.verdict);
    const EpisodeMoment lifted = momentAfterStage(r, Stage::Lift);
    QCOMPARE(lifted.record.cloud.size(), std::size_t(1));
    QVERIFY(lifted.record.scores.empty());
    QVERIFY(momentAfterStage(r, Stage::Judge).record.verdict.has_value());
  }

  // At the execute stage Space runs one skill call: the policy waits before each call, the
  // editor marks the waiting call's line, and the skill-call list grows by one per key.
  void spaceStepsOneSkillCallAtATime() {
    QVERIFY(startBottle(2));
    QVERIFY(stepThroughPlan());
    auto* editor = find<PolicyEditor>("policyEditor");
    QVERIFY(applyCode(QStringLiteral("grasp_part()\nlog('between')\nrotate_part(clockwise=False)\n"
                                     "rotate_part(clockwise=False)\npull_part()\n")));
    auto* calls = find<SkillCallsPanel>("skillCallList");
    QAction* stepAction = find<QAction>("actionStep");
    const auto press = [&] {
      stages()->setFocus();
      QTest::keyClick(stages(), Qt::Key_Space);
    };
    const auto waitingAt = [&](int line) {
      return QTest::qWaitFor(
          [&] {
            const auto& w = window_->session().waitingCall();
            return w && w->line == line;
          },
          kStageTimeoutMs);
    };
    press(); // starts the policy, which stops before its first call
    QVERIFY(waitingAt(1));
    QCOMPARE(window_->session().waitingCall()->skill, QStringLiteral("grasp_part"));
    QCOMPARE(editor->executingLine(), 1);
    QVERIFY(stepAction->isEnabled()); // busy, yet Step takes the waiting call
    QTest::qWait(300);
    QCOMPARE(calls->topLevelItemCount(), 0);                                    // nothing runs without a step
    const std::vector<std::pair<int, int>> expected = {{3, 1}, {4, 2}, {5, 3}}; // next line, calls done
    for (const auto& [line, done] : expected) {
      press();
      QVERIFY2(waitingAt(line), qPrintable(QString::number(line)));
      QCOMPARE(calls->topLevelItemCount(), done);
      QCOMPARE(editor->executingLine(), line);
      QCOMPARE(window_->session().next(), Stage::Execute);
    }
    press(); // the last call, then the policy ends
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QCOMPARE(window_->session().next(), Stage::Judge);
    QCOMPARE(calls->topLevelItemCount(), 4);
    QVERIFY(!window_->session().waitingCall());
    QVERIFY(window_->session().record().policy.ok());
    QVERIFY(step(Stage::Judge));
  }

  // F5 while a call waits runs the rest of the policy and the judge without further steps.
  void runReleasesAWaitingCall() {
    QVERIFY(startBottle(3));
    QVERIFY(stepThroughPlan());
    find<QAction>("actionStep")->trigger();
    QVERIFY(QTest::qWaitFor([&] { return window_->session().waitingCall().has_value(); }, kStageTimeoutMs));
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    QTest::keyClick(window_.get(), Qt::Key_F5);
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QCOMPARE(window_->session().next(), Stage::Done);
    QVERIFY(!window_->session().record().skillEvents.empty());
  }

  // Pause (F6) while the policy runs freely holds its next skill call; F5 runs the rest.
  void pauseWhileExecutingHoldsTheNextCall() {
    QVERIFY(startBottle(3));
    int callsSeen = 0;
    connect(&window_->session(), &EpisodeSession::skillEvent, this, [&] { ++callsSeen; });
    find<QAction>("actionRun")->trigger();
    QVERIFY(QTest::qWaitFor([&] { return callsSeen > 0; }, kStageTimeoutMs));
    QTest::keyClick(window_.get(), Qt::Key_F6);
    QVERIFY(QTest::qWaitFor([&] { return window_->session().waitingCall().has_value(); }, kStageTimeoutMs));
    const int held = callsSeen;
    QTest::qWait(500);
    QCOMPARE(callsSeen, held); // nothing runs while the call waits
    QCOMPARE(window_->session().next(), Stage::Execute);
    QCOMPARE(find<PolicyEditor>("policyEditor")->executingLine(), window_->session().waitingCall()->line);
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    QTest::keyClick(window_.get(), Qt::Key_F5);
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QCOMPARE(window_->session().next(), Stage::Done);
    QVERIFY(callsSeen > held);
  }

  // Stop at a waiting call cancels the policy there: nothing more runs, and judging still works.
  void stopCancelsAWaitingCall() {
    QVERIFY(startBottle(3));
    QVERIFY(stepThroughPlan());
    find<QAction>("actionStep")->trigger();
    QVERIFY(QTest::qWaitFor([&] { return window_->session().waitingCall().has_value(); }, kStageTimeoutMs));
    QVERIFY(find<QAction>("actionStop")->isEnabled());
    find<QAction>("actionStop")->trigger();
    QVERIFY(!window_->session().waitingCall());
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy(); }, kStageTimeoutMs));
    QCOMPARE(window_->session().next(), Stage::Judge);
    QVERIFY(window_->session().record().skillEvents.empty()); // the waiting first call never ran
    QCOMPARE(window_->session().record().policy.status, PolicyResult::Status::Cancelled);
    QVERIFY(step(Stage::Judge));
  }

  // A traceback and a sandbox refusal mark their line in the editor, with the message as the
  // line's tooltip and in the log; editing the code takes the marks away.
  void policyErrorsAreMarkedAtTheirLine() {
    QVERIFY(startBottle(2));
    QVERIFY(stepThroughPlan());
    auto* editor = find<PolicyEditor>("policyEditor");
    QVERIFY(applyCode(QStringLiteral("rotate_part(clockwise=False)\nx = 2\ny = x / (x - 2)\npull_part()\n")));
    QVERIFY(editor->errorLines().isEmpty());
    QVERIFY(step(Stage::Execute));
    QCOMPARE(editor->errorLines(), QList<int>({3}));
    QVERIFY2(editor->errorMessage(3).contains("ZeroDivision"), qPrintable(editor->errorMessage(3)));
    const QTextBlock third = editor->document()->findBlockByNumber(2);
    const int y = editor->cursorRect(QTextCursor(third)).center().y();
    QCOMPARE(editor->errorMessageAt(y), editor->errorMessage(3));                  // what the tooltip shows there
    QVERIFY(editor->errorMessageAt(y - editor->fontMetrics().height()).isEmpty()); // line 2 is fine
    QVERIFY2(logText().contains("line 3") && logText().contains("ZeroDivision"), qPrintable(logText()));
    editor->moveCursor(QTextCursor::End);
    QTest::keyClicks(editor, "#");
    QVERIFY(editor->errorLines().isEmpty());

    // A refusal before anything runs: the sandbox's allow-list, at line 2, on a re-run.
    QVERIFY(applyCode(QStringLiteral("rotate_part(clockwise=False)\nimport os\n")));
    QTRY_COMPARE_WITH_TIMEOUT(editor->errorLines(), QList<int>({2}), kStageTimeoutMs);
    QVERIFY2(!editor->errorMessage(2).isEmpty(), "no message for the refused line");
  }

  void highlighterColoursSkillCalls() {
    auto* editor = find<PolicyEditor>("policyEditor");
    editor->setPlainText(QStringLiteral("if grasp_part():  # try\n    s = \"\"\"a\nb\"\"\" + str(3.5)\n"));
    const QTextBlock first = editor->document()->firstBlock();
    const auto formatAt = [](const QTextBlock& b, int pos) {
      for (const auto& r : b.layout()->formats())
        if (pos >= r.start && pos < r.start + r.length) return r.format;
      return QTextCharFormat();
    };
    const QColor keyword = formatAt(first, 0).foreground().color();
    const QColor skill = formatAt(first, 3).foreground().color();
    const QColor comment = formatAt(first, 20).foreground().color();
    QVERIFY(keyword.isValid() && skill.isValid() && comment.isValid());
    QVERIFY(keyword != skill && skill != comment);
    // The triple-quoted string continues onto the next line.
    const QTextBlock third = first.next().next();
    QCOMPARE(formatAt(third, 0).foreground().color(), formatAt(first.next(), 8).foreground().color());
    QVERIFY(PythonHighlighter::skillNames().contains("rotate_part"));
  }
};

QTEST_MAIN(TestConsoleStepping)
#include "test_console_stepping.moc"
