// Tier 2: the console's main window offscreen, driven through its actions as an operator would.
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

namespace {

constexpr int kStageTimeoutMs = 120000; // a stage may take tens of seconds on a loaded CPU

ConsoleSetup simSetup() {
  ConsoleSetup s;
  // Oracle grounding and uniform scores: link names as box phrases and one heatmap colour,
  // which the checks below read; the console's own defaults are the embedded backends.
  BackendChoice choice;
  choice.grounder = "oracle";
  choice.variant = Variant::NoAffordance;
  s.backends = makeBackends(choice);
  s.config.variant = choice.variant;
  s.environment = [](const std::string& task, std::uint64_t seed) -> std::unique_ptr<Environment> {
    return std::make_unique<sim::SimScene>(task, seed);
  };
  return s;
}

} // namespace

class TestConsole : public QObject {
  Q_OBJECT

  std::unique_ptr<MainWindow> window_;

  template <class T>
  T* find(const char* name) {
    T* w = window_->findChild<T*>(QString::fromLatin1(name));
    if (!w) qFatal("no child %s", name);
    return w;
  }
  QString logText() { return find<QPlainTextEdit>("logView")->toPlainText(); }
  StageListPanel* stages() { return find<StageListPanel>("stageList"); }

  // Starts a bottle episode through the toolbar and waits until it is open.
  bool startBottle(quint64 seed) {
    find<QSpinBox>("seedSpin")->setValue(static_cast<int>(seed));
    QAction* newEpisode = find<QAction>("actionNewEpisode");
    if (!newEpisode->isEnabled()) return false;
    newEpisode->trigger();
    return QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                           kStageTimeoutMs);
  }
  // Steps from capture through plan, each stage in turn.
  bool stepThroughPlan() {
    for (Stage s :
         {Stage::Capture, Stage::Describe, Stage::Ground, Stage::Segment, Stage::Lift, Stage::Afford, Stage::Plan})
      if (!step(s)) return false;
    return true;
  }
  // Puts `code` in the policy editor, applies it and waits until the session is idle again.
  bool applyCode(const QString& code) {
    find<PolicyEditor>("policyEditor")->setPlainText(code);
    QTest::mouseClick(find<QPushButton>("applyCodeButton"), Qt::LeftButton);
    return QTest::qWaitFor([&] { return !window_->session().busy(); }, kStageTimeoutMs);
  }
  // Presses Step (or its shortcut) and waits for that stage to finish.
  bool step(Stage expected, bool byKey = false) {
    if (window_->session().next() != expected) return false;
    QAction* stepAction = find<QAction>("actionStep");
    if (!stepAction->isEnabled()) return false;
    if (byKey) {
      QWidget* stageList = stages();
      stageList->setFocus();
      QTest::keyClick(stageList, Qt::Key_Space);
      if (!window_->session().busy() && window_->session().next() == expected) return false; // not taken
    } else {
      stepAction->trigger();
    }
    // At the execute stage every step runs one skill call: step until the policy has finished.
    for (;;) {
      if (!QTest::qWaitFor([&] { return !window_->session().busy() || window_->session().waitingCall(); },
                           kStageTimeoutMs))
        return false;
      if (!window_->session().waitingCall()) return true;
      if (!stepAction->isEnabled()) return false;
      stepAction->trigger();
    }
  }

private Q_SLOTS:
  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true); // QSettings goes to a test location
    QCoreApplication::setOrganizationName(QStringLiteral("AdaRPG-test"));
    QCoreApplication::setApplicationName(QStringLiteral("test_console"));
  }

  void init() {
    QSettings().clear(); // each test starts from the default layout
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void windowLayout() {
    QCOMPARE(window_->windowTitle(), QStringLiteral("AdaRPG Console"));
    const std::vector<std::pair<const char*, const char*>> docks = {{"cameraDock", "Camera"},
                                                                    {"reasoningDock", "Reasoning"},
                                                                    {"affordanceDock", "Affordance 3D"},
                                                                    {"policyDock", "Policy editor"},
                                                                    {"sceneDock", "Scene"},
                                                                    {"timelineDock", "Timeline"},
                                                                    {"logDock", "Log"}};
    for (const auto& [name, title] : docks) {
      auto* d = window_->findChild<QDockWidget*>(QString::fromLatin1(name));
      QVERIFY2(d, name);
      QCOMPARE(d->windowTitle(), QString::fromLatin1(title));
      QVERIFY2(d->isVisible(), name);
    }
    QVERIFY(window_->centralWidget() == nullptr); // every view is a dock
    QCOMPARE(find<QAction>("actionStep")->shortcut(), QKeySequence(Qt::Key_Space));
    QVERIFY(find<QAction>("actionStep")->shortcuts().contains(QKeySequence(Qt::Key_F10)));
    QCOMPARE(find<QAction>("actionRun")->shortcut(), QKeySequence(Qt::Key_F5));
    QVERIFY(!find<QAction>("actionStep")->isEnabled()); // nothing to step before an episode
    // Stand-ins are labelled before any episode runs.
    const QString backends = find<EpisodeStatusBar>("statusBar")->backendsText();
    QVERIFY2(backends.contains("reasoner: offline") && backends.contains("grounder: oracle"), qPrintable(backends));
  }

  void stepsThroughAnEpisode() {
    QVERIFY(startBottle(2));
    auto* camera = find<CameraView>("cameraView");
    auto* description = find<QPlainTextEdit>("descriptionEdit");
    auto* editor = find<PolicyEditor>("policyEditor");
    auto* calls = find<SkillCallsPanel>("skillCallList");
    QCOMPARE(stages()->statusOf(Stage::Capture), QStringLiteral("next"));
    QVERIFY(!camera->hasImage());

    QVERIFY(step(Stage::Capture, true)); // Space steps
    QVERIFY(camera->hasImage());
    QCOMPARE(stages()->statusOf(Stage::Capture), QStringLiteral("done"));

    QVERIFY(step(Stage::Describe));
    QVERIFY2(description->toPlainText().contains("cap"), qPrintable(description->toPlainText()));
    const QString summary = find<ReasoningPanel>("reasoningPanel")->summaryText();
    QVERIFY2(summary.contains("offline: offline, no tokens"), qPrintable(summary));

    QVERIFY(step(Stage::Ground));
    QVERIFY(camera->boxCount() > 0);
    QVERIFY2(camera->boxLabel(0).startsWith("cap"), qPrintable(camera->boxLabel(0)));

    QVERIFY(step(Stage::Segment));
    QVERIFY(camera->hasMask());
    auto* affordance = window_->affordanceView();
    QCOMPARE(affordance->partPointCount(), 0);
    QVERIFY(step(Stage::Lift));
    QCOMPARE(affordance->partPointCount(), static_cast<int>(window_->session().record().cloud.size()));
    QVERIFY(affordance->partPointCount() > 0);
    QVERIFY(affordance->scenePointCount() > affordance->partPointCount()); // the whole depth image
    QVERIFY2(affordance->describePoint(0).contains("not scored"), qPrintable(affordance->describePoint(0)));
    QVERIFY(step(Stage::Afford));
    // The uniform stand-in scores every point 1: above the 0.5 threshold.
    affordance->selectPoint(0);
    QVERIFY2(affordance->describePoint(0).contains("score 1.000") && affordance->describePoint(0).contains("above"),
             qPrintable(affordance->describePoint(0)));
    QVERIFY(find<QLabel>("affordanceInfo")->text().startsWith("point 0: score 1.000"));
    QVERIFY(!affordance->hasGrasp());

    QVERIFY(editor->toPlainText().isEmpty());
    QVERIFY(step(Stage::Plan));
    QVERIFY(editor->toPlainText().contains("grasp_part"));

    // Rows must show up while execute is still running, not only once it has finished.
    int rowsSeenWhileRunning = 0;
    auto probe = connect(&window_->session(), &EpisodeSession::skillEvent, this, [&] {
      if (stages()->statusOf(Stage::Execute) == QStringLiteral("running"))
        rowsSeenWhileRunning = std::max(rowsSeenWhileRunning, calls->topLevelItemCount());
    });
    // The scene view moves while the policy runs, not only when the stage ends.
    auto* scene = window_->sceneView();
    QVERIFY(scene->shapeCount() > 0);
    int sceneUpdatesWhileRunning = 0;
    const int updatesBefore = scene->updateCount();
    const double timeBefore = scene->shownTime();
    auto sceneProbe = connect(&window_->session(), &EpisodeSession::sceneChanged, this, [&] {
      if (stages()->statusOf(Stage::Execute) == QStringLiteral("running")) ++sceneUpdatesWhileRunning;
    });
    QVERIFY(step(Stage::Execute));
    disconnect(probe);
    disconnect(sceneProbe);
    QVERIFY2(sceneUpdatesWhileRunning >= 3, qPrintable(QString::number(sceneUpdatesWhileRunning)));
    QVERIFY(scene->updateCount() > updatesBefore + 2);
    QVERIFY(scene->shownTime() > timeBefore);
    QVERIFY(affordance->hasGrasp());
    QVERIFY(rowsSeenWhileRunning > 0);
    QCOMPARE(calls->topLevelItemCount(), static_cast<int>(window_->session().record().skillEvents.size()));
    const QString result = calls->topLevelItem(0)->text(SkillCallsPanel::ResultColumn);
    QVERIFY(result == "True" || result == "False");
    QVERIFY(editor->executingLine() > 0);

    QVERIFY(step(Stage::Judge));
    const QString verdict = find<EpisodeStatusBar>("statusBar")->verdictText();
    QVERIFY2(verdict.contains("Simulator verdict") && (verdict.contains("SUCCESS") || verdict.contains("FAILURE")),
             qPrintable(verdict));
    for (Stage s : allStages()) QVERIFY2(stages()->statusOf(s) == QStringLiteral("done"), toString(s));
    QVERIFY(!find<QAction>("actionStep")->isEnabled());
    QVERIFY(!logText().contains("error in"));
  }

  void runToEndWithTheRunAction() {
    QVERIFY(startBottle(3));
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    QTest::keyClick(window_.get(), Qt::Key_F5);
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QVERIFY(find<EpisodeStatusBar>("statusBar")->verdictText().contains("Simulator verdict"));
    QCOMPARE(stages()->statusOf(Stage::Judge), QStringLiteral("done"));
  }

  void docksKeepTheirPlaceWhileAnEpisodeRuns() {
    // A status line that grew with its text (the scene's time, the part cloud's counts) once
    // widened its dock mid-episode, squeezed the log to 70 pixels and repainted every panel.
    QCoreApplication::processEvents();
    std::map<QString, QRect> before;
    for (auto* d : window_->findChildren<QDockWidget*>()) before[d->objectName()] = d->geometry();
    QVERIFY(startBottle(3));
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    QTest::keyClick(window_.get(), Qt::Key_F5);
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QCoreApplication::processEvents();
    for (auto* d : window_->findChildren<QDockWidget*>()) {
      QCOMPARE(d->geometry(), before.at(d->objectName()));
      QVERIFY2(d->width() >= 150, qPrintable(d->objectName()));
    }
  }

  void editedDescriptionChangesWhatIsGrounded() {
    QVERIFY(startBottle(2));
    QVERIFY(step(Stage::Capture));
    QVERIFY(step(Stage::Describe));
    auto* description = find<QPlainTextEdit>("descriptionEdit");
    auto* apply = find<QPushButton>("applyDescriptionButton");
    auto* camera = find<CameraView>("cameraView");

    // Another declared part: the box follows the operator's text.
    description->setPlainText(QStringLiteral("The body of the bottle, below the cap."));
    QVERIFY(apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QCOMPARE(stages()->statusOf(Stage::Ground), QStringLiteral("next"));
    QVERIFY(step(Stage::Ground));
    QVERIFY2(camera->boxLabel(0).startsWith("body"), qPrintable(camera->boxLabel(0)));
    // The edit survives the record coming back from the worker.
    QCOMPARE(description->toPlainText(), QStringLiteral("The body of the bottle, below the cap."));

    // Text that names no part: grounding fails, the log says so, the window carries on.
    description->setPlainText(QStringLiteral("a purple elephant"));
    QTest::mouseClick(apply, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QVERIFY(step(Stage::Ground));
    QCOMPARE(camera->boxCount(), 0);
    QCOMPARE(stages()->statusOf(Stage::Ground), QStringLiteral("failed"));
    QVERIFY2(logText().contains("error in ground") && logText().contains("purple elephant"), qPrintable(logText()));
    QVERIFY(window_->isVisible());
    // The simulator still judges the episode.
    QVERIFY(step(Stage::Judge));
    QVERIFY(find<EpisodeStatusBar>("statusBar")->verdictText().contains("Simulator verdict"));
    QCOMPARE(stages()->statusOf(Stage::Segment), QStringLiteral("skipped"));
  }

  void aFailingScenePutsTheErrorInTheLog() {
    find<QDockWidget>("logDock")->close();
    // A task the simulator does not build: the factory throws on the worker thread.
    window_->session().start(QStringLiteral("no-such-task"), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QVERIFY(!window_->session().hasEpisode());
    // The log is brought forward, even when the operator had closed it.
    QVERIFY(!find<QDockWidget>("logDock")->visibleRegion().isEmpty());
    QVERIFY2(logText().contains("error in episode") && logText().contains("no-such-task"), qPrintable(logText()));
    QVERIFY(!find<QAction>("actionStep")->isEnabled());
    QVERIFY(window_->isVisible());
    // And the window still runs the next episode.
    QVERIFY(startBottle(2));
    QVERIFY(step(Stage::Capture));
  }

  void aSceneThatCannotBeBuiltKeepsTheRecordOnScreen() {
    // The second scene asked for fails (a record of an object file's task, a broken
    // interpreter): what the operator was looking at stays, and the error goes to the log.
    ConsoleSetup setup = simSetup();
    auto scenes = std::make_shared<int>(0);
    setup.environment = [scenes](const std::string& task, std::uint64_t seed) -> std::unique_ptr<Environment> {
      if (++*scenes > 1) throw std::runtime_error("no scene for the second episode");
      return std::make_unique<sim::SimScene>(task, seed);
    };
    window_ = std::make_unique<MainWindow>(std::move(setup));
    window_->show();
    QVERIFY(startBottle(4));
    QVERIFY(step(Stage::Capture));
    window_->session().start(QStringLiteral("bottle"), 5);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QVERIFY2(logText().contains("no scene for the second episode"), qPrintable(logText()));
    QCOMPARE(window_->session().record().seed, std::uint64_t(4));
    QCOMPARE(stages()->statusOf(Stage::Capture), QStringLiteral("done"));
  }

  void editedCodeIsWhatExecutes() {
    QVERIFY(startBottle(2));
    QVERIFY(stepThroughPlan());
    find<PolicyEditor>("policyEditor"); // the editor is there (qFatal otherwise)
    QVERIFY(
        applyCode(QStringLiteral("# operator's code\nlog('hello from the operator')\nrotate_part(clockwise=False)\n")));
    QVERIFY(step(Stage::Execute));
    auto* calls = find<SkillCallsPanel>("skillCallList");
    QCOMPARE(calls->topLevelItemCount(), 1);
    QCOMPARE(calls->topLevelItem(0)->text(SkillCallsPanel::SkillColumn), QStringLiteral("rotate_part"));
    QCOMPARE(calls->topLevelItem(0)->text(SkillCallsPanel::ArgsColumn), QStringLiteral("clockwise=False"));
    QCOMPARE(calls->topLevelItem(0)->text(SkillCallsPanel::LineColumn), QStringLiteral("3"));
    QVERIFY2(logText().contains("hello from the operator"), qPrintable(logText()));
  }

  // Save the finished episode, open it again, then re-run it from a selected stage.
  void recordFoldersSaveOpenAndRerun() {
    QVERIFY(startBottle(3));
    find<QAction>("actionRun")->trigger();
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    const EpisodeRecord ran = window_->session().record();
    QVERIFY(ran.verdict.has_value());
    QTemporaryDir tmp;
    const QString dir = tmp.filePath(QStringLiteral("bottle-3"));
    RecordFolderReaction* folders = window_->recordFolders();
    QVERIFY(find<QAction>("actionSaveFolder")->isEnabled());
    QCOMPARE(find<QAction>("actionSaveFolder")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_S));
    QSignalSpy saved(folders, &RecordFolderReaction::saved);
    folders->saveFolder(dir);
    QVERIFY(saved.wait(kStageTimeoutMs));
    QVERIFY(QFileInfo::exists(dir + "/manifest.json") && QFileInfo::exists(dir + "/mask.png"));

    // A new episode, then the saved one in its place.
    QVERIFY(startBottle(1));
    QSignalSpy opened(folders, &RecordFolderReaction::opened);
    folders->openFolder(dir);
    QVERIFY(opened.wait(kStageTimeoutMs));
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    QVERIFY(window_->session().isLoaded() && !window_->session().hasEpisode());
    QCOMPARE(window_->session().record().seed, std::uint64_t(3));
    QCOMPARE(find<QSpinBox>("seedSpin")->value(), 3); // Reset starts the opened task and seed
    QVERIFY(find<CameraView>("cameraView")->hasMask());
    QCOMPARE(find<SkillCallsPanel>("skillCallList")->topLevelItemCount(), static_cast<int>(ran.skillEvents.size()));
    QCOMPARE(stages()->statusOf(Stage::Execute), QStringLiteral("done"));
    QVERIFY(!find<QAction>("actionStep")->isEnabled()); // nothing live to step

    // Re-run from plan: earlier stages take the recorded artifacts, the reasoner writes again.
    QAction* rerun = find<QAction>("actionRerunFromStage");
    QVERIFY(!rerun->isEnabled()); // no stage selected yet
    stages()->selectStage(Stage::Plan);
    QVERIFY(rerun->isEnabled());
    QSignalSpy finished(&window_->session(), &EpisodeSession::episodeFinished);
    QTest::keyClick(window_.get(), Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(finished.wait(kStageTimeoutMs) || finished.count() > 0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    const EpisodeRecord again = window_->session().record();
    QVERIFY(window_->session().hasEpisode());
    QVERIFY(again.verdict.has_value());
    QCOMPARE(again.inputs.at("describe"), std::string("recorded"));
    QCOMPARE(again.inputs.at("segment"), std::string("recorded"));
    QCOMPARE(again.codeSource, ran.codeSource); // written afresh by the same reasoner
    QVERIFY2(logText().contains("re-running bottle, seed 3"), qPrintable(logText()));
  }

  void aBadRecordFolderGoesToTheLog() {
    QTemporaryDir tmp;
    RecordFolderReaction* folders = window_->recordFolders();
    QSignalSpy failed(folders, &RecordFolderReaction::errorOccurred);
    folders->openFolder(tmp.filePath(QStringLiteral("missing")));
    QVERIFY(failed.wait(kStageTimeoutMs));
    QVERIFY(QApplication::activeModalWidget() == nullptr);
    QVERIFY2(logText().contains("error in record") && logText().contains("missing"), qPrintable(logText()));
    // A folder without its manifest: the error names the file.
    folders->openFolder(tmp.path());
    QVERIFY(failed.wait(kStageTimeoutMs));
    QVERIFY2(logText().contains("manifest.json"), qPrintable(logText()));
    QVERIFY(!window_->session().hasRecord());
    // Nothing to save yet: said in the log, no file written.
    folders->saveFolder(tmp.filePath(QStringLiteral("out")));
    QVERIFY(logText().contains("no episode to save"));
    QVERIFY(!QFileInfo::exists(tmp.filePath(QStringLiteral("out"))));
  }

  // A box dragged on the camera image replaces the grounded one and is segmented at once.
  void aDrawnBoxIsSegmentedAgain() {
    QVERIFY(startBottle(2));
    for (Stage s : {Stage::Capture, Stage::Describe, Stage::Ground}) QVERIFY(step(s));
    auto* camera = find<CameraView>("cameraView");
    const Box grounded = window_->session().record().boxes.front();
    // Zoom in about a point: the image point under it stays put.
    const QPointF about = camera->imageRect().center() + QPointF(20, 10);
    const QPointF under = camera->toImage(about);
    QWheelEvent wheel(about, camera->mapToGlobal(about), {}, {0, 240}, Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase,
                      false);
    QCoreApplication::sendEvent(camera, &wheel);
    QVERIFY(camera->zoom() > 1.5);
    QVERIFY((camera->toImage(about) - under).manhattanLength() < 0.5);
    // Pan with the right button.
    const QPointF panBefore = camera->pan();
    QTest::mousePress(camera, Qt::RightButton, {}, QPoint(50, 50));
    QTest::mouseMove(camera, QPoint(80, 60));
    QTest::mouseRelease(camera, Qt::RightButton, {}, QPoint(80, 60));
    QCOMPARE(camera->pan() - panBefore, QPointF(30, 10));
    camera->resetView();

    // Drag a box a little larger than the grounded one.
    const QRectF r = camera->imageRect();
    const double s = r.width() / window_->session().record().frame.width;
    const QPoint a((r.left() + (grounded.x0 - 6) * s), (r.top() + (grounded.y0 - 6) * s));
    const QPoint b((r.left() + (grounded.x1 + 6) * s), (r.top() + (grounded.y1 + 6) * s));
    QSignalSpy drawn(camera, &CameraView::boxDrawn);
    QTest::mousePress(camera, Qt::LeftButton, {}, a);
    QTest::mouseMove(camera, b);
    QTest::mouseRelease(camera, Qt::LeftButton, {}, b);
    QCOMPARE(drawn.count(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->session().busy(), kStageTimeoutMs);
    const EpisodeRecord& rec = window_->session().record();
    QCOMPARE(rec.boxes.size(), std::size_t(1));
    QCOMPARE(rec.boxes.front().phrase, std::string("operator"));
    const double onePixel = 1.5 / s; // the drag is in whole widget pixels
    QVERIFY2(std::abs(rec.boxes.front().x0 - (grounded.x0 - 6)) < onePixel &&
                 std::abs(rec.boxes.front().y1 - (grounded.y1 + 6)) < onePixel,
             qPrintable(QStringLiteral("%1 %2 vs %3 %4, scale %5")
                            .arg(rec.boxes.front().x0)
                            .arg(rec.boxes.front().y1)
                            .arg(grounded.x0 - 6)
                            .arg(grounded.y1 + 6)
                            .arg(s)));
    QCOMPARE(rec.inputs.at("ground"), std::string("operator"));
    QCOMPARE(window_->session().next(), Stage::Lift); // segmented again from the drawn box
    QVERIFY(camera->hasMask());
    QVERIFY2(logText().contains("box replaced"), qPrintable(logText()));
  }

  void settingsAreStoredAndApplied() {
    SettingsReaction* reaction = window_->settingsReaction();
    QCOMPARE(find<QAction>("actionSettings")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Comma));
    BackendChoice choice;
    choice.grounder = "embedded";
    choice.llm.model = "llava";
    SkillParams params;
    params.scoreThreshold = 0.7;
    params.rotationStep = 20 * M_PI / 180;
    QVERIFY(applyAndWait(*reaction, choice, params));
    QSettings s;
    QCOMPARE(s.value(settings::kGrounder).toString(), QStringLiteral("embedded"));
    QCOMPARE(backendChoiceFrom(s).llm.model, std::string("llava"));
    QVERIFY(std::abs(skillParamsFrom(s).rotationStep - params.rotationStep) < 1e-9);
    QCOMPARE(window_->session().config().skills.scoreThreshold, 0.7);
    QCOMPARE(window_->affordanceView()->threshold(), 0.7);
    QVERIFY2(find<EpisodeStatusBar>("statusBar")->backendsText().contains("grounder: embedded"),
             qPrintable(find<EpisodeStatusBar>("statusBar")->backendsText()));

    // A backend this build cannot make: the choice is stored, the log says why, the
    // backends in use stay.
    choice.grounder = "torchscript";
    QVERIFY(!applyAndWait(*reaction, choice, params));
    QVERIFY2(logText().contains("error in settings") && logText().contains("torchscript"), qPrintable(logText()));
    QCOMPARE(QSettings().value(settings::kGrounder).toString(), QStringLiteral("torchscript"));
    QVERIFY(find<EpisodeStatusBar>("statusBar")->backendsText().contains("grounder: embedded"));
    QVERIFY(QApplication::activeModalWidget() == nullptr);
  }

  // Backends are made off the GUI thread (a TorchScript grounder loads for many seconds): the
  // window keeps drawing, nothing starts under them, and the episode waits for them to stand.
  void backendsAreMadeWhileTheWindowKeepsRunning() {
    ConsoleSetup setup = simSetup();
    auto madeOn = std::make_shared<QThread*>(nullptr);
    setup.makeBackends = [madeOn](const BackendChoice& c) {
      *madeOn = QThread::currentThread();
      QThread::msleep(600);
      return makeBackends(c);
    };
    window_ = std::make_unique<MainWindow>(std::move(setup));
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(startBottle(0)); // an episode on screen, a stage selected: Re-run is on
    QVERIFY(step(Stage::Capture));
    stages()->selectStage(Stage::Capture);
    QVERIFY(find<QAction>("actionRerunFromStage")->isEnabled());
    int ticks = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, [&] { ++ticks; });
    tick.start(10);
    BackendChoice chosen; // the window's are the oracle's: the episode must run with these
    chosen.grounder = "embedded";
    chosen.variant = Variant::NoAffordance;
    QSignalSpy made(window_->settingsReaction(), &SettingsReaction::finished);
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 8, chosen));
    QVERIFY(window_->settingsReaction()->busy());
    stages()->clearSelection(); // a selection does not turn Re-run back on
    stages()->selectStage(Stage::Capture);
    for (const char* action : {"actionNewEpisode", "actionSettings", "actionOpenFolder", "actionStop", "actionPause",
                               "actionRerunFromStage", "actionStep", "actionRun"})
      QVERIFY2(!find<QAction>(action)->isEnabled(), action);
    QVERIFY(!window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 9, chosen)); // one at a time
    QVERIFY2(find<EpisodeStatusBar>("statusBar")->currentMessage().contains("backends"),
             qPrintable(find<EpisodeStatusBar>("statusBar")->currentMessage()));
    QVERIFY(made.wait(kStageTimeoutMs));
    QVERIFY(made.first().first().toBool());
    QVERIFY(*madeOn != nullptr && *madeOn != QThread::currentThread());
    QVERIFY2(ticks >= 5, qPrintable(QString::number(ticks))); // 600 ms of making: the loop ran on
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                            kStageTimeoutMs));
    QCOMPARE(window_->session().record().seed, quint64(8));
    QCOMPARE(window_->session().record().backends.at("grounder"), std::string("embedded-geometric"));
    for (const char* action : {"actionNewEpisode", "actionSettings", "actionOpenFolder"})
      QVERIFY2(find<QAction>(action)->isEnabled(), action);
  }

  // At launch the window opens with the built-in backends and makes the stored ones after it;
  // stored ones that cannot be made leave the built-in ones, say why, and keep the setting, and
  // what the command line asked for (an episode, a record folder) still runs.
  void launchWithStoredBackendsThatCannotBeMade() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString conf = dir.filePath(QStringLiteral("config/AdaRPG/adarpg-console.conf"));
    QVERIFY(QDir().mkpath(QFileInfo(conf).path()));
    QFile f(conf);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("[backends]\nreasoner=no-such-reasoner\nvariant=some-later-variant\n");
    f.close();
    const auto launch = [&](const QStringList& args, QString& err) {
      QProcess console;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
      env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
      console.setProcessEnvironment(env);
      console.start(QCoreApplication::applicationDirPath() + QStringLiteral("/adarpg-console"), args);
      if (!console.waitForFinished(kStageTimeoutMs)) return -1;
      err = QString::fromUtf8(console.readAllStandardError());
      return console.exitStatus() == QProcess::NormalExit ? console.exitCode() : -2;
    };
    QString err;
    QCOMPARE(launch({QStringLiteral("--task"), QStringLiteral("bottle"), QStringLiteral("--seed"), QStringLiteral("3"),
                     QStringLiteral("--run"), QStringLiteral("--quit")},
                    err),
             0);
    QVERIFY2(err.contains("no-such-reasoner"), qPrintable(err));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray kept = f.readAll();
    f.close();
    QVERIFY2(kept.contains("reasoner=no-such-reasoner") && kept.contains("variant=some-later-variant"),
             kept.constData());

    // A record folder named at launch is opened once the session has taken the backends.
    QVERIFY(startBottle(3));
    QVERIFY(step(Stage::Capture));
    const QString record = dir.filePath(QStringLiteral("record"));
    writeEpisodeFolder(window_->session().record(), record.toStdString());
    QCOMPARE(launch({record, QStringLiteral("--quit")}, err), 0);
  }

  void modelFilesAreSettingsAndAMissingOneIsLogged() {
    // Every model file field round-trips through the dialog and QSettings.
    BackendChoice choice;
    choice.variant = Variant::Full;
    choice.server.url = "http://gpu-box:8000";
    choice.torchscript.samEncoder = "/models/sam_encoder.pt";
    choice.torchscript.samDecoder = "/models/sam_decoder.pt";
    choice.torchscript.groundingDino = "/models/gdino.pt";
    choice.torchscript.bertVocab = "/models/vocab.txt";
    choice.torchscript.boxThreshold = 0.4;
    choice.torchscript.textThreshold = 0.3;
    choice.affordanceWeights = "/nonexistent/part_affordance.pt";
    SettingsDialog dialog;
    dialog.setValues(choice, {});
    const BackendChoice back = dialog.choice();
    QCOMPARE(back.variant, Variant::Full);
    QCOMPARE(back.server.url, choice.server.url);
    QCOMPARE(back.torchscript.samEncoder, choice.torchscript.samEncoder);
    QCOMPARE(back.torchscript.samDecoder, choice.torchscript.samDecoder);
    QCOMPARE(back.torchscript.groundingDino, choice.torchscript.groundingDino);
    QCOMPARE(back.torchscript.bertVocab, choice.torchscript.bertVocab);
    QCOMPARE(back.torchscript.boxThreshold, 0.4);
    QCOMPARE(back.torchscript.textThreshold, 0.3);
    QCOMPARE(back.affordanceWeights, choice.affordanceWeights);

    // Variant full with weights that are not there: the log names the file, the choice is
    // stored, the backends in use stay.
    const QString inUse = find<EpisodeStatusBar>("statusBar")->backendsText();
    QVERIFY(!applyAndWait(*window_->settingsReaction(), back, dialog.params({})));
    QVERIFY2(logText().contains("Part affordance weights file /nonexistent/part_affordance.pt does not exist"),
             qPrintable(logText()));
    QVERIFY2(logText().contains("/models/sam_decoder.pt does not exist"), qPrintable(logText()));
    QSettings s;
    const BackendChoice stored = backendChoiceFrom(s);
    QCOMPARE(stored.affordanceWeights, choice.affordanceWeights);
    QCOMPARE(stored.torchscript.groundingDino, choice.torchscript.groundingDino);
    QCOMPARE(stored.torchscript.boxThreshold, 0.4);
    QCOMPARE(stored.variant, Variant::Full);
    QCOMPARE(find<EpisodeStatusBar>("statusBar")->backendsText(), inUse);

    // Files that exist are not reported; backends that do not use a missing file still apply.
    QTemporaryDir dir;
    const QString encoder = dir.filePath(QStringLiteral("sam_encoder.pt"));
    QFile f(encoder);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("x");
    f.close();
    BackendChoice other;
    other.torchscript.samEncoder = encoder.toStdString();
    other.torchscript.samDecoder = dir.filePath(QStringLiteral("missing_decoder.pt")).toStdString();
    const QStringList problems = unreadableModelFiles(other);
    QCOMPARE(problems.size(), 1);
    QVERIFY2(problems[0].contains("SAM decoder") && problems[0].contains("missing_decoder.pt"), qPrintable(problems[0]));
    QVERIFY(applyAndWait(*window_->settingsReaction(), other, {}));
    QCOMPARE(QString::fromStdString(backendChoiceFrom(QSettings()).torchscript.samEncoder), encoder);
    QVERIFY(QApplication::activeModalWidget() == nullptr);
  }

  // New episode with backends: the dialog offers the backends Settings does, filled from the stored
  // choice; its OK stores the choice and opens the episode with those backends and that variant.
  void newEpisodeWithBackendsStartsWithTheChosenVariant() {
    QCOMPARE(find<QAction>("actionNewEpisodeWithBackends")->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    NewEpisodeDialog dialog({QStringLiteral("bottle"), QStringLiteral("door")});
    BackendChoice stored;
    stored.grounder = "oracle";
    stored.variant = Variant::NoPrompt;
    dialog.setValues(QStringLiteral("door"), 7, stored);
    QCOMPARE(dialog.task(), QStringLiteral("door"));
    QCOMPARE(dialog.seed(), quint64(7));
    QCOMPARE(dialog.findChild<QComboBox*>("newVariantCombo")->currentText(), QStringLiteral("no-prompt"));
    dialog.findChild<QComboBox*>("newVariantCombo")->setCurrentText(QStringLiteral("no-affordance"));
    const BackendChoice chosen = dialog.choice(stored);
    QCOMPARE(chosen.grounder, std::string("oracle"));
    QCOMPARE(chosen.variant, Variant::NoAffordance);

    QSignalSpy made(window_->settingsReaction(), &SettingsReaction::finished);
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 5, chosen));
    QVERIFY(made.wait(kStageTimeoutMs));
    QVERIFY(QTest::qWaitFor([&] { return !window_->session().busy() && window_->session().hasEpisode(); },
                            kStageTimeoutMs));
    QCOMPARE(window_->session().record().seed, quint64(5));
    QCOMPARE(find<QSpinBox>("seedSpin")->value(), 5);
    const QString backends = find<EpisodeStatusBar>("statusBar")->backendsText();
    QVERIFY2(backends.contains("variant: no-affordance") && backends.contains("oracle"), qPrintable(backends));
    QCOMPARE(backendChoiceFrom(QSettings()).variant, Variant::NoAffordance);

    // A backend that cannot be made starts nothing and says why.
    BackendChoice bad = chosen;
    bad.reasoner = "no-such-reasoner";
    made.clear();
    QVERIFY(window_->newEpisodeReaction()->start(QStringLiteral("bottle"), 6, bad));
    QVERIFY(made.wait(kStageTimeoutMs));
    QCOMPARE(made.first().first().toBool(), false);
    QTest::qWait(50); // a start, had one been queued, would now be under way
    QVERIFY(!window_->session().busy());
    QCOMPARE(window_->session().record().seed, quint64(5));
    QVERIFY2(logText().contains("no-such-reasoner"), qPrintable(logText()));
  }

  void runBenchmarkOpensItsDialogFromTheToolsMenu() {
    QVERIFY(window_->benchmarkRunDialog() == nullptr); // made on first use
    QAction* run = find<QAction>("actionRunBenchmark");
    QCOMPARE(run->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
    run->trigger();
    BenchmarkRunDialog* dialog = window_->benchmarkRunDialog();
    QVERIFY(dialog && dialog->isVisible());
    QVERIFY(!dialog->isModal()); // the console stays usable while a benchmark runs
    // It offers the tasks the toolbar offers, every one checked.
    QCOMPARE(int(dialog->request().settings.tasks.size()), window_->findChild<QComboBox*>("taskCombo")->count());
    ShortcutsDialog shortcuts(window_.get());
    QCOMPARE(shortcuts.keysOf(QStringLiteral("Run benchmark…")),
             QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B).toString(QKeySequence::NativeText));
  }

  void revertPutsTheGeneratedCodeBackUndoably() {
    PolicyPanel panel;
    auto* revert = panel.findChild<QPushButton*>("revertCodeButton");
    QVERIFY(revert && !revert->isEnabled()); // nothing generated yet
    EpisodeRecord r;
    r.code.code = "grasp_part()\n";
    r.codeSource = "offline";
    panel.showRecord(r);
    QVERIFY(!revert->isEnabled()); // the editor holds the generated code
    panel.editor()->setPlainText(QStringLiteral("pull_part()\n"));
    QVERIFY(revert->isEnabled());
    revert->click();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("grasp_part()\n"));
    QVERIFY(!revert->isEnabled());
    panel.editor()->undo();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("pull_part()\n"));
    // A re-run with the operator's code keeps the generated code to revert to.
    r.code.code = "pull_part()\n";
    r.codeSource = "operator";
    panel.showRecord(r);
    QCOMPARE(panel.generatedCode(), QStringLiteral("grasp_part()\n"));
    panel.revertToGenerated();
    QCOMPARE(panel.editor()->toPlainText(), QStringLiteral("grasp_part()\n"));
  }

  void theApiKeyIsNeverStored() {
    const QByteArray key = "sk-test-never-on-disk-1234";
    qputenv("OPENAI_API_KEY", key);
    SettingsDialog dialog;
    QVERIFY2(dialog.apiKeyStatus().contains("is set"), qPrintable(dialog.apiKeyStatus()));
    QVERIFY(dialog.findChildren<QLineEdit*>().size() >= 4);
    for (QLineEdit* e : dialog.findChildren<QLineEdit*>()) QVERIFY(!e->text().contains(key));
    BackendChoice choice;
    choice.reasoner = "openai";
    choice.llm.baseUrl = "http://127.0.0.1:9/v1";
    dialog.setValues(choice, {});
    QCOMPARE(dialog.choice().reasoner, std::string("openai"));
    QCOMPARE(dialog.choice().llm.baseUrl, choice.llm.baseUrl);
    QVERIFY(applyAndWait(*window_->settingsReaction(), dialog.choice(), dialog.params({})));
    QSettings s;
    s.sync();
    QFile file(s.fileName());
    QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(s.fileName()));
    const QByteArray stored = file.readAll();
    QVERIFY(stored.contains("openai"));
    QVERIFY(!stored.contains(key));
    qunsetenv("OPENAI_API_KEY");
    QVERIFY(dialog.apiKeyStatus().contains("not set"));
  }

  void glViewsShowWhyTheyAreOff() {
    // Offscreen there is no OpenGL: each 3D view says so instead of drawing (or crashing).
    const auto views = window_->findChildren<VtkView*>();
    QCOMPARE(views.size(), 2);
    for (VtkView* v : views) {
      QVERIFY(!v->hasGl());
      QVERIFY2(v->placeholderText().contains("offscreen"), qPrintable(v->placeholderText()));
      QVERIFY(v->findChild<QLabel*>("glPlaceholder")->isVisible());
    }
  }

  void dockLayoutIsRestored() {
    auto* scene = find<QDockWidget>("sceneDock");
    scene->close();
    window_->addDockWidget(Qt::RightDockWidgetArea, find<QDockWidget>("cameraDock"));
    window_->close(); // saves the layout
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(!find<QDockWidget>("sceneDock")->isVisible());
    QCOMPARE(window_->dockWidgetArea(find<QDockWidget>("cameraDock")), Qt::RightDockWidgetArea);
    QCOMPARE(window_->dockWidgetArea(find<QDockWidget>("logDock")), Qt::BottomDockWidgetArea);
    // A layout saved by another version of the docks is ignored, not half-applied.
    QSettings().setValue(settings::kMainWindowState, window_->saveState(settings::kMainWindowStateVersion - 1));
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->show();
    QVERIFY(find<QDockWidget>("sceneDock")->isVisible());
  }

  void shortcutsDialogListsTheKeys() {
    ShortcutsDialog dialog(window_.get());
    QVERIFY(dialog.rowCount() >= 8);
    QCOMPARE(dialog.keysOf("Step"), QStringLiteral("Space, F10"));
    QCOMPARE(dialog.keysOf("Run"), QStringLiteral("F5"));
    QCOMPARE(dialog.keysOf("Stop"), QKeySequence(Qt::SHIFT | Qt::Key_F5).toString(QKeySequence::NativeText));
  }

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

  // The window and the toolbar carry the console's own icons from its resources (the style's
  // stand in only where Qt cannot draw SVG).
  void windowAndToolbarShowTheConsoleIcons() {
    for (const char* name : {"adarpg-console", "new-episode", "step", "run", "pause", "stop", "reset", "rerun"})
      QVERIFY2(QFile::exists(QStringLiteral(":/icons/%1.svg").arg(QLatin1String(name))), name);
    for (const char* action : {"actionNewEpisode", "actionStep", "actionRun", "actionPause", "actionStop",
                               "actionReset", "actionRerunFromStage"})
      QVERIFY2(!find<QAction>(action)->icon().isNull(), action);
    if (!QImageReader::supportedImageFormats().contains("svg")) QSKIP("Qt's SVG plugin (libqt6svg6) is not installed");
    QVERIFY(!window_->windowIcon().isNull());
    // The run arrow is drawn in the console's green, not a style's generic play icon.
    const QImage run = find<QAction>("actionRun")->icon().pixmap(24, 24).toImage();
    QCOMPARE(run.pixelColor(12, 12), QColor(0x06, 0x7d, 0x17));
  }

  void languageSwitchRetranslatesTheWindow() {
    // Texts that panels made from an episode before the switch follow it too.
    QVERIFY(startBottle(0));
    QVERIFY(step(Stage::Capture));
    const QString verdictBefore = find<EpisodeStatusBar>("statusBar")->verdictText();
    QVERIFY2(verdictBefore.contains("not judged yet"), qPrintable(verdictBefore));
    QCOMPARE(stages()->statusOf(Stage::Capture), QStringLiteral("done"));
    find<QAction>("actionLanguageChinese")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(stages()->topLevelItem(0)->text(StageListPanel::StageColumn), QString::fromUtf8("采集"));
    QCOMPARE(stages()->headerItem()->text(StageListPanel::StageColumn), QString::fromUtf8("阶段"));
    QVERIFY2(stages()->statusOf(Stage::Capture) != QStringLiteral("done"),
             qPrintable(stages()->statusOf(Stage::Capture)));
    QVERIFY2(stages()->statusOf(Stage::Describe) != QStringLiteral("next"),
             qPrintable(stages()->statusOf(Stage::Describe)));
    const QString verdictAfter = find<EpisodeStatusBar>("statusBar")->verdictText();
    QVERIFY2(!verdictAfter.contains("not judged yet") && verdictAfter.contains("bottle"), qPrintable(verdictAfter));
    QVERIFY2(!find<QPushButton>("applyDescriptionButton")->text().contains("Apply"),
             qPrintable(find<QPushButton>("applyDescriptionButton")->text()));
    auto* calls = find<SkillCallsPanel>("skillCallList");
    QVERIFY2(calls->headerItem()->text(SkillCallsPanel::SkillColumn) != QStringLiteral("Skill"),
             qPrintable(calls->headerItem()->text(SkillCallsPanel::SkillColumn)));
    // Qt's own buttons (dialogs' Cancel) too, where Debian's catalogue of them is installed.
    if (QFile::exists(QLibraryInfo::path(QLibraryInfo::TranslationsPath) + "/qtbase_zh_CN.qm"))
      QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QString::fromUtf8("取消"));
    QCOMPARE(find<QDockWidget>("cameraDock")->windowTitle(), QString::fromUtf8("相机"));
    QCOMPARE(find<QAction>("actionStep")->text(), QString::fromUtf8("单步"));
    // The policy panel's buttons and the empty editor's hint follow too.
    QCOMPARE(find<QPushButton>("applyCodeButton")->text(), QString::fromUtf8("应用代码"));
    QVERIFY2(!find<QPushButton>("revertCodeButton")->text().contains("Revert"),
             qPrintable(find<QPushButton>("revertCodeButton")->text()));
    QVERIFY2(!find<PolicyEditor>("policyEditor")->placeholderText().contains("policy code"),
             qPrintable(find<PolicyEditor>("policyEditor")->placeholderText()));
    QCOMPARE(QSettings().value(settings::kLanguage).toString(), QStringLiteral("zh_CN"));
    find<QAction>("actionLanguageEnglish")->trigger();
    QCoreApplication::processEvents();
    QCOMPARE(find<QDockWidget>("cameraDock")->windowTitle(), QStringLiteral("Camera"));
    QCOMPARE(find<QAction>("actionStep")->text(), QStringLiteral("Step"));
    QCOMPARE(find<QPushButton>("applyCodeButton")->text(), QStringLiteral("Apply code"));
    QCOMPARE(stages()->statusOf(Stage::Capture), QStringLiteral("done"));
    QCOMPARE(stages()->topLevelItem(0)->text(StageListPanel::StageColumn), QStringLiteral("capture"));
    QCOMPARE(find<EpisodeStatusBar>("statusBar")->verdictText(), verdictBefore);
  }

  // A language model's answer shows its model, token counts and latency; a stage whose
  // backend reported none says so rather than showing a number.
  void reasoningPanelShowsTokensAndLatency() {
    EpisodeRecord r;
    r.backends = {{"reasoner", "openai:gpt-4o"}, {"grounder", "oracle"}};
    r.timings = {{Stage::Describe, 900.0}, {Stage::Plan, 1500.0}};
    TextExchange describe{"describe", "openai:gpt-4o", "[system]\nDescribe the part", "The cap."};
    describe.model = "gpt-4o-2024-08-06";
    describe.promptTokens = 1200;
    describe.completionTokens = 30;
    describe.latencyMs = 873;
    TextExchange plan{"plan", "openai:gpt-4o", "[system]\nWrite code", "rotate_part()"};
    r.exchanges = {describe, plan};
    auto* panel = find<ReasoningPanel>("reasoningPanel");
    panel->showRecord(r);
    const QString summary = panel->summaryText();
    QVERIFY2(summary.contains("openai:gpt-4o (model gpt-4o-2024-08-06): 1200 prompt + 30 completion tokens, "
                              "answer in 873 ms"),
             qPrintable(summary));
    QVERIFY2(summary.contains("no token counts in the reply, stage 1500.0 ms"), qPrintable(summary));
    const QString sent = find<QPlainTextEdit>("promptSentView")->toPlainText();
    QVERIFY2(sent.contains("Describe the part") && sent.contains("Write code"), qPrintable(sent));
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

QTEST_MAIN(TestConsole)
#include "test_console.moc"
