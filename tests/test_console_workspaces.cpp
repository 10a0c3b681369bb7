// The console's workspaces, driven as an operator drives them (offscreen): Episode and Annotate
// keep their own layouts across switches and restarts, --workspace opens one, Annotate this
// part takes an episode's part cloud to the workbench, and Open object/URDF… picks a link of a
// model and samples it (the same part the command line makes), refusing a link without a mesh.
#include "tests/AdarpgRun.h"
#include "tests/ConsoleFixture.h"
#include "tests/UrdfFixtures.h"

#include "core/affordance/AnnotationSession.h"
#include "widgets/annotate/AnnotateWorkspace.h"
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/annotate/LinkPickerDialog.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/reactions/AnnotatePartReaction.h"
#include "widgets/session/ConsoleSettings.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/views/VtkView.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/Workspaces.h"

#include <QApplication>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>

using namespace adarpg;
using namespace adarpg::widgets;
using namespace adarpg::testfix;

namespace {

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// A model a person would pick a part from: a root without visuals, a 12 x 3 x 3 cm handle
/// mesh on a joint, and a knob whose mesh file is missing.
QString writeHandleModel(const QTemporaryDir& dir) {
  test::write(dir.filePath("model/meshes/handle.obj"), test::boxObj(0.12, 0.03, 0.03));
  test::write(dir.filePath("model/handle.urdf"), R"(<robot name="door"><link name="base"/>
<link name="handle"><visual><origin xyz="0 0 0.4"/><geometry><mesh filename="meshes/handle.obj"/></geometry></visual></link>
<link name="knob"><visual><geometry><mesh filename="meshes/knob.obj"/></geometry></visual></link>
<joint name="j0" type="revolute"><parent link="base"/><child link="handle"/><axis xyz="1 0 0"/><limit lower="0" upper="1"/></joint>
<joint name="j1" type="fixed"><parent link="handle"/><child link="knob"/></joint></robot>)");
  return dir.filePath("model/handle.urdf");
}

QString dockArea(QMainWindow& w, QDockWidget* d) {
  switch (w.dockWidgetArea(d)) {
  case Qt::LeftDockWidgetArea: return "left";
  case Qt::RightDockWidgetArea: return "right";
  case Qt::TopDockWidgetArea: return "top";
  case Qt::BottomDockWidgetArea: return "bottom";
  default: return "none";
  }
}

} // namespace

class TestConsoleWorkspaces : public QObject, protected ConsoleFixture {
  Q_OBJECT

  WorkspaceSwitcher* workspaces() { return window_->workspaces(); }
  AnnotationWorkbench* workbench() { return window_->annotateWorkspace()->workbench(); }
  QDockWidget* dock(const char* name) { return find<QDockWidget>(name); }
  void press(Qt::Key key, Qt::KeyboardModifiers mods = Qt::ControlModifier) {
    // The window a closed dialog gives the focus back to; offscreen nothing does that.
    QApplication::setActiveWindow(window_.get());
    QTest::keyClick(window_.get(), key, mods);
    QCoreApplication::processEvents();
  }
  bool menuOffers(const char* title, QAction* action) {
    for (QAction* m : window_->menuBar()->actions())
      if (m->menu() && m->text().remove('&') == QLatin1String(title)) return m->menu()->actions().contains(action);
    return false;
  }
  void reopen() {
    window_->close(); // saves the layouts and the workspace
    window_ = std::make_unique<MainWindow>(simSetup());
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  /// Opens the link picker with Ctrl+U and types `model` into it, as an operator does.
  LinkPickerDialog* pickModel(const QString& model) {
    press(Qt::Key_U);
    LinkPickerDialog* picker = window_->annotateWorkspace()->linkPicker();
    if (!picker || !picker->isVisible()) return nullptr;
    auto* path = picker->findChild<QLineEdit*>("linkModelPath");
    path->clear();
    QSignalSpy read(picker, &LinkPickerDialog::linksRead);
    QTest::keyClicks(path, model);
    QTest::keyClick(path, Qt::Key_Return);
    if (!read.wait(kStageTimeoutMs)) return nullptr;
    return picker;
  }
  bool waitForOpen(const QString& what) {
    return QTest::qWaitFor([&] { return workbench()->document()->isOpen() && workbench()->document()->what() == what; },
                           kStageTimeoutMs);
  }

private Q_SLOTS:
  void initTestCase() { initSuite("test_console_workspaces"); }
  void init() {
    openWindow();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
  }
  void cleanup() { window_.reset(); }

  void theStatusBarNeverWidensTheDefaultWindow() {
    // The verdict and the backends line are cut, not the window widened: at the default
    // 1440 x 900 a judged episode with HTTP backends once made it 1,516 pixels wide, moving
    // every dock. A record with long backend names and a long verdict, as such an episode has.
    EpisodeRecord r;
    r.task = "microwave";
    r.seed = 7;
    r.backends = {{"reasoner", "openai-compatible http://reasoner.lab.example:8000/v1 (gpt-4o-2024-08-06)"},
                  {"grounder", "http grounding server http://perception.lab.example:9000/ground"},
                  {"segmenter", "http segmentation server http://perception.lab.example:9000/segment"},
                  {"affordance", "torchscript /home/operator/models/part_affordance_20250101-120000.pt"}};
    r.verdict = Verdict{true, 1.234, 0.45, "door angle of the microwave's door about its hinge (rad)", ""};
    auto* bar = find<EpisodeStatusBar>("statusBar");
    bar->showRecord(r, true);
    QCoreApplication::processEvents();
    QTest::qWait(200); // the window lays out again on a posted event
    QCOMPARE(window_->width(), 1440);
    auto* backends = find<QLabel>("backendsLabel");
    QVERIFY(bar->backendsText().contains("gpt-4o-2024-08-06")); // the whole line, drawn cut
    QVERIFY(backends->toolTip().contains("part_affordance_20250101-120000.pt"));
    QVERIFY(bar->verdictText().contains("about its hinge"));
  }

  void switchingWorkspacesKeepsEachLayout() {
    QCOMPARE(workspaces()->current(), Workspace::Episode);
    QVERIFY(!window_->annotateWorkspace()->hasWorkbench()); // made when first needed
    QVERIFY(find<QAction>("actionEpisodeWorkspace")->isChecked());
    QCOMPARE(find<QAction>("actionAnnotateWorkspace")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_2));
    QVERIFY(menuOffers("View", find<QAction>("actionAnnotateWorkspace")));
    QVERIFY(menuOffers("View", find<QAction>("actionShowAllBoxes")));
    // The operator rearranges the episode workspace: the scene closed, the camera on the right.
    dock("sceneDock")->close();
    window_->addDockWidget(Qt::RightDockWidgetArea, dock("cameraDock"));
    const QString logInEpisode = dockArea(*window_, dock("logDock"));

    press(Qt::Key_2); // Annotate
    QCOMPARE(workspaces()->current(), Workspace::Annotate);
    QVERIFY(find<QAction>("actionAnnotateWorkspace")->isChecked());
    QVERIFY(window_->centralWidget()->isAncestorOf(workbench()));
    QVERIFY(workbench()->isVisible());
    for (const char* d : {"cameraDock", "reasoningDock", "affordanceDock", "policyDock", "timelineDock"}) {
      QVERIFY2(!dock(d)->isVisible(), d);
      QVERIFY2(!dock(d)->toggleViewAction()->isVisible(), d); // the View menu offers this workspace's docks
    }
    QVERIFY(dock("logDock")->isVisible());
    QCOMPARE(dockArea(*window_, dock("logDock")), QString("bottom"));
    QVERIFY(workbench()->width() > window_->width() / 2);
    // Ctrl+O and Ctrl+S are the workbench's here: the episode folder actions step aside.
    QVERIFY(!find<QAction>("actionOpenFolder")->isVisible() && !find<QAction>("actionSaveFolder")->isVisible());
    QVERIFY(find<QAction>("actionOpenModel")->isVisible());
    // ...and rearranges this one: the log to the top.
    window_->addDockWidget(Qt::TopDockWidgetArea, dock("logDock"));

    press(Qt::Key_1); // Episode, as left
    QCOMPARE(workspaces()->current(), Workspace::Episode);
    QVERIFY(!workbench()->isVisible());
    QVERIFY(!dock("sceneDock")->isVisible());
    QCOMPARE(dockArea(*window_, dock("cameraDock")), QString("right"));
    QCOMPARE(dockArea(*window_, dock("logDock")), logInEpisode);
    for (const char* d : {"cameraDock", "policyDock", "timelineDock", "logDock"}) QVERIFY2(dock(d)->isVisible(), d);
    QVERIFY(find<QAction>("actionOpenFolder")->isVisible() && !find<QAction>("actionOpenModel")->isVisible());

    // The toolbar switches too, and the annotate layout is the one left there.
    auto* toolBar = find<QToolBar>("workspaceToolBar");
    QTest::mouseClick(toolBar->widgetForAction(find<QAction>("actionAnnotateWorkspace")), Qt::LeftButton);
    QCOMPARE(workspaces()->current(), Workspace::Annotate);
    QCOMPARE(dockArea(*window_, dock("logDock")), QString("top"));
    QVERIFY(!dock("cameraDock")->isVisible());
  }

  void aRestartRestoresTheWorkspaceAndItsLayout() {
    press(Qt::Key_2);
    window_->addDockWidget(Qt::TopDockWidgetArea, dock("logDock"));
    reopen();
    QCOMPARE(workspaces()->current(), Workspace::Annotate);
    QVERIFY(window_->annotateWorkspace()->hasWorkbench() && workbench()->isVisible());
    QCOMPARE(dockArea(*window_, dock("logDock")), QString("top"));
    QVERIFY(!dock("cameraDock")->isVisible());
    QCOMPARE(QSettings().value(settings::kWorkspace).toString(), QString("annotate"));
    // The episode layout came back with it.
    press(Qt::Key_1);
    QVERIFY(dock("cameraDock")->isVisible() && dock("sceneDock")->isVisible());
    QCOMPARE(dockArea(*window_, dock("logDock")), QString("right"));
    reopen();
    QCOMPARE(workspaces()->current(), Workspace::Episode);
    QVERIFY(!window_->annotateWorkspace()->hasWorkbench());
    QVERIFY(dock("cameraDock")->isVisible());
  }

  // --workspace on the command line, run as the console process with settings of its own.
  void workspaceOnTheCommandLine() {
    QTemporaryDir dir;
    const auto launch = [&](const QStringList& args, QString& err) {
      QProcess console;
      QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
      env.insert("XDG_CONFIG_HOME", dir.filePath("config"));
      env.insert("QT_QPA_PLATFORM", "offscreen");
      console.setProcessEnvironment(env);
      console.start(QCoreApplication::applicationDirPath() + "/adarpg-console", args);
      if (!console.waitForFinished(kStageTimeoutMs)) return -1;
      err = QString::fromUtf8(console.readAllStandardError() + console.readAllStandardOutput());
      return console.exitStatus() == QProcess::NormalExit ? console.exitCode() : -2;
    };
    QString out;
    QCOMPARE(launch({"--help"}, out), 0);
    QVERIFY2(out.contains("--workspace"), qPrintable(out));
    QCOMPARE(launch({"--workspace", "sideways", "--quit"}, out), 2);
    QVERIFY2(out.contains("--workspace must be episode or annotate"), qPrintable(out));
    // The window opened in the annotate workspace shows the workbench where a window switched
    // to it here does, and not what the episode workspace shows there.
    const QString annotateShot = dir.filePath("annotate.png"), episodeShot = dir.filePath("episode.png");
    QCOMPARE(launch({"--workspace", "annotate", "--screenshot", annotateShot, "--quit"}, out), 0);
    QCOMPARE(launch({"--workspace", "episode", "--screenshot", episodeShot, "--quit"}, out), 0);
    press(Qt::Key_2);
    QCoreApplication::processEvents();
    const QRect bench(workbench()->mapTo(window_.get(), QPoint(0, 0)), workbench()->size());
    const QImage here = window_->grab().toImage().copy(bench);
    // Not compared pixel for pixel with this window: the status bar's labels widen it here
    // (1,516 px against the launched window's 1,440), which moves the workbench's columns.
    QVERIFY(QImage(episodeShot).convertToFormat(here.format()).copy(bench) != here);
  }

  // Weights chosen in the workbench (its comparison's Use for next episode) reach the window's
  // backends, though the workbench is made only when the Annotate workspace is first entered.
  void weightsChosenInTheWorkbenchMakeTheBackends() {
    press(Qt::Key_2);
    QTemporaryDir dir;
    const QString weights = dir.filePath("retrained.pt");
    QVERIFY(QFile::copy(":/weights/part_affordance.pt", weights));
    QSignalSpy done(window_->settingsReaction(), &SettingsReaction::finished);
    Q_EMIT workbench()->affordanceWeightsChosen(weights);
    QVERIFY(done.wait(kStageTimeoutMs));
    QCOMPARE(QString::fromStdString(backendChoiceFrom(QSettings()).affordanceWeights), weights);
  }

  void annotateThisPartOpensTheEpisodesCloud() {
    QAction* annotate = find<QAction>("actionAnnotatePart");
    auto* button = find<QToolButton>("actionAnnotatePartButton");
    QVERIFY(button->isVisible());
    QVERIFY(!annotate->isEnabled() && !button->isEnabled());
    QVERIFY2(button->toolTip().contains("No part cloud yet"), qPrintable(button->toolTip()));
    QVERIFY(startBottle(2));
    for (Stage s : {Stage::Capture, Stage::Describe, Stage::Ground, Stage::Segment}) QVERIFY(step(s));
    QVERIFY(!annotate->isEnabled()); // a mask, no cloud yet
    QVERIFY(step(Stage::Lift));
    const PartCloud& cloud = window_->session().record().cloud;
    QVERIFY(cloud.size() > 0 && cloud.normals.size() == cloud.size());
    QVERIFY(annotate->isEnabled() && button->isEnabled());
    QVERIFY2(button->toolTip().contains(QString("%1 points, with normals").arg(cloud.size())),
             qPrintable(button->toolTip()));

    QTest::mouseClick(button, Qt::LeftButton);
    QCOMPARE(workspaces()->current(), Workspace::Annotate);
    AnnotationDocument* doc = workbench()->document();
    QVERIFY2(doc->isOpen(), qPrintable(workbench()->messageText()));
    QCOMPARE(doc->what(), QString("episode:bottle:seed=2"));
    const PartCloud& opened = doc->session().part().cloud;
    QCOMPARE(opened.size(), cloud.size());
    QCOMPARE(opened.points.front(), cloud.points.front());
    QCOMPARE(opened.normals.back(), cloud.normals.back());
    QVERIFY(opened.viewpoint.has_value());
    // Ready to fit: the box is fitted around the points, its +z face the surface.
    QVERIFY(doc->session().part().box.local.volume() > 0);
    QCOMPARE(doc->session().face(), 5);
    QVERIFY2(workbench()->countsText().startsWith("positives "), qPrintable(workbench()->countsText()));
    QVERIFY(logText().contains("opened the part cloud of episode:bottle:seed=2"));
    // Back in the episode, the episode goes on where it was.
    press(Qt::Key_1);
    QVERIFY(step(Stage::Afford));
  }

  void linkPickerSamplesALinkAsTheCommandLineDoes() {
    QTemporaryDir dir;
    const QString model = writeHandleModel(dir);
    press(Qt::Key_2);
    QVERIFY(!window_->annotateWorkspace()->linkPicker());
    LinkPickerDialog* picker = pickModel(model);
    QVERIFY(picker);
    QTreeWidget* tree = picker->linkTree();
    const auto base = tree->findItems("base", Qt::MatchExactly, 0);
    QCOMPARE(base.size(), 1);
    QCOMPARE(base.front()->childCount(), 1); // handle under base, knob under handle
    QCOMPARE(base.front()->child(0)->text(0), QString("handle"));
    QCOMPARE(base.front()->child(0)->child(0)->text(0), QString("knob"));
    QCOMPARE(base.front()->text(1), QString("no mesh"));

    // The root has no mesh: the dialog says so and will not sample it.
    tree->setCurrentItem(base.front());
    QVERIFY(!picker->sampleButton()->isEnabled());
    QVERIFY2(picker->messageText().contains("'base' has no mesh"), qPrintable(picker->messageText()));

    // The handle, 3000 points of its full surface: opened in the workbench.
    QVERIFY(picker->selectLink("handle"));
    QVERIFY(picker->sampleButton()->isEnabled());
    picker->findChild<QSpinBox*>("linkPoints")->setValue(3000);
    QTest::mouseClick(picker->sampleButton(), Qt::LeftButton);
    QVERIFY(!picker->isVisible());
    QVERIFY(window_->annotateWorkspace()->sampling());
    QVERIFY2(waitForOpen(model + ":handle"), qPrintable(workbench()->messageText()));
    QCOMPARE(workbench()->document()->session().part().cloud.size(), std::size_t(3000));
    // Saved with a category, it is the part `adarpg affordance annotate --urdf` makes, byte for byte.
    workbench()->setDatasetFolder(dir.filePath("gui"));
    workbench()->categoryEdit()->setText("Door");
    workbench()->kindEdit()->setText("handle");
    workbench()->action("save")->trigger();
    QVERIFY2(workbench()->messageText().startsWith("Saved"), qPrintable(workbench()->messageText()));
    const Run cli = runAdarpg({"affordance", "annotate", "--urdf", model, "--link", "handle", "--points", "3000",
                               "--face", "+z", "--category", "Door", "--kind", "handle", "--out", dir.filePath("cli")},
                              kStageTimeoutMs);
    QCOMPARE(cli.status, 0);
    for (const char* f : {"0000.json", "0000.ply", "index.json"})
      QCOMPARE(bytes(dir.filePath(QString("gui/") + f)), bytes(dir.filePath(QString("cli/") + f)));
  }

  void aLinkThatCannotBeSampledSaysWhyAndTheWindowGoesOn() {
    QTemporaryDir dir;
    const QString model = writeHandleModel(dir);
    press(Qt::Key_2);
    LinkPickerDialog* picker = pickModel(model);
    QVERIFY(picker);
    // The knob names a mesh file that is not there: said in the workbench's panel and the log.
    QVERIFY(picker->selectLink("knob"));
    QTest::mouseClick(picker->sampleButton(), Qt::LeftButton);
    QVERIFY(QTest::qWaitFor([&] { return !window_->annotateWorkspace()->sampling(); }, kStageTimeoutMs));
    QVERIFY2(workbench()->messageText().contains("knob.obj"), qPrintable(workbench()->messageText()));
    QVERIFY2(logText().contains("error in annotate"), qPrintable(logText()));
    QVERIFY(!workbench()->document()->isOpen());
    // A model that does not exist: said in the dialog, which stays usable.
    picker = pickModel(dir.filePath("nothing.urdf"));
    QVERIFY(picker);
    QVERIFY2(picker->messageText().contains("nothing.urdf"), qPrintable(picker->messageText()));
    QCOMPARE(picker->linkTree()->topLevelItemCount(), 0);
    QVERIFY(!picker->sampleButton()->isEnabled());
    // A sidecar object file: its URDF's links, sampled at the sidecar's scale (0.5).
    const QString sidecar = QString::fromStdString(test::writeCabinet(QDir(dir.filePath("cabinet"))));
    picker = pickModel(sidecar);
    QVERIFY(picker);
    QVERIFY2(picker->selectLink("link_2"), qPrintable(picker->messageText()));
    QTest::mouseClick(picker->sampleButton(), Qt::LeftButton);
    QVERIFY2(waitForOpen(sidecar + ":link_2"), qPrintable(workbench()->messageText()));
    Eigen::AlignedBox3f bounds;
    for (const auto& p : workbench()->document()->session().part().cloud.points) bounds.extend(p);
    QVERIFY2(std::abs(bounds.sizes().maxCoeff() - 0.12f) < 0.005f,
             qPrintable(QString::number(bounds.sizes().maxCoeff())));
    // And the episode workspace still runs an episode.
    press(Qt::Key_1);
    QVERIFY(startBottle(1));
    QVERIFY(step(Stage::Capture));
  }
};

int main(int argc, char** argv) {
  VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  TestConsoleWorkspaces t;
  return QTest::qExec(&t, argc, argv);
}
#include "test_console_workspaces.moc"
