// The console window, widget tier (offscreen): its layout and docks, stepping and running an
// episode, editing the description, the code and the box, record folders, the console launched
// as a process, languages and icons.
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

class TestConsole : public QObject, protected ConsoleFixture {
  Q_OBJECT

private Q_SLOTS:
  void initTestCase() { initSuite("test_console"); }
  void init() {
    openWindow();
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
    QCOMPARE(window_->centralWidget()->height(), 0); // every view is a dock
    // At the default 1440 x 900 the camera view gets 40% of the width (it had 160 pixels, its
    // minimum, before the docks were laid out again).
    QCOMPARE(window_->size(), QSize(1440, 900));
    QCoreApplication::processEvents();
    QVERIFY2(find<CameraView>("cameraView")->width() >= 576,
             qPrintable(QString::number(find<CameraView>("cameraView")->width())));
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
    // The image itself, fitted into the view, is shown about 40% of the window wide.
    QVERIFY2(camera->imageRect().width() >= 560, qPrintable(QString::number(camera->imageRect().width())));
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
    QCOMPARE(window_->dockWidgetArea(find<QDockWidget>("logDock")), Qt::RightDockWidgetArea);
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
};

QTEST_MAIN(TestConsole)
#include "test_console.moc"
