#include "widgets/window/MainWindow.h"

#include "widgets/dialogs/AffordanceTrainingDialog.h"
#include "widgets/dialogs/BenchmarkRunDialog.h"
#include "widgets/dialogs/ShortcutsDialog.h"
#include "widgets/panels/CameraPanel.h"
#include "widgets/panels/DescriptionPanel.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/PolicyPanel.h"
#include "widgets/panels/ReasoningPanel.h"
#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"
#include "widgets/panels/TimelinePanel.h"
#include "widgets/reactions/BenchmarkReaction.h"
#include "widgets/reactions/NewEpisodeReaction.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/reactions/RerunReaction.h"
#include "widgets/reactions/RobotReaction.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SettingsKeys.h"
#include "widgets/annotate/AnnotateWorkspace.h"
#include "widgets/reactions/AnnotatePartReaction.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/views/SceneView.h"
#include "widgets/window/ConsoleIcons.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/EpisodeToolBar.h"
#include "widgets/window/LanguageMenu.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenu>
#include <QLayout>
#include <QMenuBar>
#include <QToolBar>
#include <QSettings>

namespace adarpg::widgets {
namespace {

struct DockInfo {
  MainWindow::Dock dock;
  const char* objectName;
};
constexpr DockInfo kDocks[] = {
    {MainWindow::Dock::Camera, "cameraDock"},
    {MainWindow::Dock::Reasoning, "reasoningDock"},
    {MainWindow::Dock::Affordance, "affordanceDock"},
    {MainWindow::Dock::Policy, "policyDock"},
    {MainWindow::Dock::Scene, "sceneDock"},
    {MainWindow::Dock::Timeline, "timelineDock"},
    {MainWindow::Dock::Log, "logDock"},
};

/// Where a stage's artifact is shown, so that clicking it in the timeline brings it forward.
MainWindow::Dock dockOf(Stage s) {
  switch (s) {
  case Stage::Describe: return MainWindow::Dock::Reasoning;
  case Stage::Lift:
  case Stage::Afford: return MainWindow::Dock::Affordance;
  case Stage::Plan: return MainWindow::Dock::Policy;
  case Stage::Execute:
  case Stage::Judge: return MainWindow::Dock::Scene;
  default: return MainWindow::Dock::Camera;
  }
}

} // namespace

MainWindow::MainWindow(ConsoleSetup setup, QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  setDockNestingEnabled(true);
  // In the episode workspace every view is a dock (the central widget is an empty strip,
  // Workspaces.h); the side docks run the full height.
  setCorner(Qt::TopLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

  statusBar_ = new EpisodeStatusBar(this);
  setStatusBar(statusBar_);
  statusBar_->showBackends(setup.backends, setup.config.variant);

  const double threshold = setup.config.skills.scoreThreshold;
  session_ = new EpisodeSession(std::move(setup.environment), setup.backends, setup.config, this);

  tasks_ = setup.tasks;
  toolBar_ = new EpisodeToolBar(setup.tasks, this);
  addToolBar(Qt::TopToolBarArea, toolBar_);

  cameraPanel_ = new CameraPanel(this);
  camera_ = cameraPanel_->view();
  reasoning_ = new ReasoningPanel(this);
  affordance_ = new AffordanceView(this);
  affordance_->setThreshold(threshold);
  policy_ = new PolicyPanel(this);
  scene_ = new SceneView(this);
  timeline_ = new TimelinePanel(this);
  log_ = new LogPanel(this);
  rerun_ = new RerunReaction(*session_, *timeline_->stages(), this);
  rerun_->action()->setIcon(consoleIcon(QStringLiteral("rerun"), QStyle::SP_BrowserReload, style()));
  toolBar_->addAction(rerun_->action());
  setWindowIcon(applicationIcon());
  folders_ = new RecordFolderReaction(*session_, this);
  settings_ = new SettingsReaction(*session_, this, std::move(setup.makeBackends));
  newEpisode_ = new NewEpisodeReaction(*toolBar_, *settings_, *session_, tasks_, this);
  benchmark_ = new BenchmarkReaction(this);
  robot_ = new RobotReaction(*session_, *statusBar_, this);
  robot_->emergencyStopAction()->setIcon(consoleIcon(QStringLiteral("stop"), QStyle::SP_BrowserStop, style()));
  toolBar_->addSeparator();
  toolBar_->addAction(robot_->emergencyStopAction());
  toolBar_->addAction(robot_->confirmMotionAction());
  toolBar_->addAction(robot_->stepCallsAction());
  connect(settings_, &SettingsReaction::robotUrlChanged, robot_, &RobotReaction::setRobotUrl);
  connect(robot_, &RobotReaction::errorOccurred, this, &MainWindow::reportError);
  connect(robot_, &RobotReaction::message, this,
          [this](const QString& stage, const QString& text) { log_->appendInfo(stage, text); });
  buildDocks();
  buildWorkspaces(std::move(setup.modelLinks));
  buildMenus();
  resize(1440, 900);
  sizeEpisodeDocks();

  connect(toolBar_, &EpisodeToolBar::newEpisodeRequested, session_, &EpisodeSession::start);
  connect(toolBar_, &EpisodeToolBar::resetRequested, session_, &EpisodeSession::start);
  connect(toolBar_->stepAction(), &QAction::triggered, session_, &EpisodeSession::step);
  connect(toolBar_->runAction(), &QAction::triggered, session_, &EpisodeSession::runToEnd);
  connect(toolBar_->pauseAction(), &QAction::triggered, session_, &EpisodeSession::pause);
  connect(toolBar_->stopAction(), &QAction::triggered, session_, &EpisodeSession::stop);
  connect(reasoning_->description(), &DescriptionPanel::applyRequested, this, &MainWindow::applyDescription);
  connect(policy_, &PolicyPanel::applyRequested, this, &MainWindow::applyCode);
  connect(camera_, &CameraView::boxDrawn, this, &MainWindow::applyBox);
  connect(timeline_, &TimelinePanel::stageActivated, this, [this](Stage s) {
    showStageMoment(s);
    dock(dockOf(s))->raise();
  });
  connect(timeline_, &TimelinePanel::skillCallActivated, this, [this](int index, int line) {
    policy_->editor()->markExecutingLine(line);
    showCallMoment(index);
    dock(Dock::Policy)->raise();
  });
  connectSession();

  retranslate();
  restoreSettings();
  updateActions();
  statusBar_->showMessage(tr("Choose a task and a seed, then start a new episode."));
}

MainWindow::~MainWindow() {
  // Stop the episode thread before the panels its signals update are destroyed.
  delete session_;
  session_ = nullptr;
}

void MainWindow::buildDocks() {
  const std::map<Dock, QWidget*> content = {{Dock::Camera, cameraPanel_},
                                            {Dock::Reasoning, reasoning_},
                                            {Dock::Affordance, affordance_},
                                            {Dock::Policy, policy_},
                                            {Dock::Scene, scene_},
                                            {Dock::Timeline, timeline_},
                                            {Dock::Log, log_}};
  for (const DockInfo& info : kDocks) {
    auto* d = new QDockWidget(this);
    d->setObjectName(QString::fromLatin1(info.objectName)); // saveState() restores docks by name
    d->setWidget(content.at(info.dock));
    docks_[info.dock] = d;
  }
  // Left: the timeline over the reasoning; right: the policy over the log; middle: the camera
  // above (the widest view: its image is what the operator checks the grounding on), the
  // affordance cloud and the live scene below it.
  addDockWidget(Qt::LeftDockWidgetArea, dock(Dock::Timeline));
  splitDockWidget(dock(Dock::Timeline), dock(Dock::Reasoning), Qt::Vertical);
  addDockWidget(Qt::RightDockWidgetArea, dock(Dock::Policy));
  splitDockWidget(dock(Dock::Policy), dock(Dock::Log), Qt::Vertical);
  addDockWidget(Qt::TopDockWidgetArea, dock(Dock::Camera));
  addDockWidget(Qt::BottomDockWidgetArea, dock(Dock::Affordance));
  splitDockWidget(dock(Dock::Affordance), dock(Dock::Scene), Qt::Horizontal);
}

void MainWindow::sizeEpisodeDocks() {
  // The sizes are of the window as it is laid out now: before it is shown, lay it out at its
  // size first, or they would be taken from the docks' size hints.
  layout()->setGeometry(QRect(QPoint(0, 0), size()));
  resizeDocks({dock(Dock::Timeline), dock(Dock::Policy)}, {330, 420}, Qt::Horizontal);
  resizeDocks({dock(Dock::Camera), dock(Dock::Affordance)}, {480, 300}, Qt::Vertical);
  resizeDocks({dock(Dock::Timeline), dock(Dock::Reasoning)}, {400, 400}, Qt::Vertical);
  resizeDocks({dock(Dock::Policy), dock(Dock::Log)}, {560, 240}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(folders_->openAction());
  fileMenu_->addAction(folders_->saveAction());
  fileMenu_->addAction(annotate_->openModelAction());
  fileMenu_->addAction(benchmark_->action());
  fileMenu_->addSeparator();
  fileMenu_->addAction(settings_->action());
  fileMenu_->addSeparator();
  quit_ = fileMenu_->addAction(QString(), this, &QWidget::close);
  quit_->setObjectName(QStringLiteral("actionQuit"));
  quit_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Q)); // not QKeySequence::Quit: empty on some platforms

  episodeMenu_ = menuBar()->addMenu(QString());
  for (QAction* a : {toolBar_->newEpisodeAction(), newEpisode_->action(), toolBar_->resetAction()})
    episodeMenu_->addAction(a);
  episodeMenu_->addSeparator();
  for (QAction* a : {toolBar_->stepAction(), toolBar_->runAction(), toolBar_->pauseAction(), toolBar_->stopAction()})
    episodeMenu_->addAction(a);
  episodeMenu_->addAction(rerun_->action());
  episodeMenu_->addSeparator();
  for (QAction* a : {robot_->connectAction(), robot_->emergencyStopAction(), robot_->confirmMotionAction(),
                     robot_->stepCallsAction()})
    episodeMenu_->addAction(a);

  viewMenu_ = menuBar()->addMenu(QString());
  for (Workspace w : {Workspace::Episode, Workspace::Annotate}) viewMenu_->addAction(workspaces_->action(w));
  viewMenu_->addSeparator();
  for (const DockInfo& info : kDocks) viewMenu_->addAction(dock(info.dock)->toggleViewAction());
  viewMenu_->addAction(toolBar_->toggleViewAction());
  viewMenu_->addAction(workspaces_->toolBar()->toggleViewAction());
  viewMenu_->addSeparator();
  viewMenu_->addAction(camera_->showAllBoxesAction());
  viewMenu_->addSeparator();
  languageMenu_ = new LanguageMenu(this);
  viewMenu_->addMenu(languageMenu_);

  toolsMenu_ = menuBar()->addMenu(QString());
  toolsMenu_->addAction(annotatePart_->action());
  toolsMenu_->addSeparator();
  train_ = toolsMenu_->addAction(QString(), this, [this] { showTrainingDialog(); });
  train_->setObjectName(QStringLiteral("actionTrainAffordance"));
  runBenchmark_ = toolsMenu_->addAction(QString(), this, [this] { showBenchmarkRunDialog(); });
  runBenchmark_->setObjectName(QStringLiteral("actionRunBenchmark"));
  runBenchmark_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B)); // beside Ctrl+B, open a result

  helpMenu_ = menuBar()->addMenu(QString());
  shortcuts_ = helpMenu_->addAction(QString(), this, [this] {
    ShortcutsDialog dialog(this, this);
    dialog.exec();
  });
  shortcuts_->setObjectName(QStringLiteral("actionShortcuts"));
  shortcuts_->setShortcut(Qt::Key_F1); // not HelpContents: empty on some platforms
}

void MainWindow::retranslate() {
  setWindowTitle(tr("AdaRPG Console"));
  fileMenu_->setTitle(tr("&File"));
  folders_->retranslate();
  robot_->retranslate();
  settings_->retranslate();
  newEpisode_->retranslate();
  benchmark_->retranslate();
  episodeMenu_->setTitle(tr("&Episode"));
  viewMenu_->setTitle(tr("&View"));
  toolsMenu_->setTitle(tr("&Tools"));
  train_->setText(tr("&Train affordance model…"));
  runBenchmark_->setText(tr("Run &benchmark…"));
  helpMenu_->setTitle(tr("&Help"));
  quit_->setText(tr("&Quit"));
  shortcuts_->setText(tr("&Keyboard shortcuts"));
  rerun_->retranslate();
  workspaces_->retranslate();
  annotate_->retranslate();
  annotatePart_->retranslate();
  dock(Dock::Camera)->setWindowTitle(tr("Camera"));
  dock(Dock::Reasoning)->setWindowTitle(tr("Reasoning"));
  dock(Dock::Affordance)->setWindowTitle(tr("Affordance 3D"));
  dock(Dock::Policy)->setWindowTitle(tr("Policy editor"));
  dock(Dock::Scene)->setWindowTitle(tr("Scene"));
  dock(Dock::Timeline)->setWindowTitle(tr("Timeline"));
  dock(Dock::Log)->setWindowTitle(tr("Log"));
}

AffordanceTrainingDialog* MainWindow::showTrainingDialog() {
  if (!training_) {
    training_ = new AffordanceTrainingDialog(this);
    connect(training_, &AffordanceTrainingDialog::errorOccurred, this, &MainWindow::reportError);
    connect(training_, &AffordanceTrainingDialog::trained, this, [this](const QString& file) {
      log_->appendInfo(tr("train"), tr("affordance weights written to %1").arg(file));
    });
  }
  training_->show();
  training_->raise();
  return training_;
}

BenchmarkRunDialog* MainWindow::showBenchmarkRunDialog() {
  if (!benchmarkRun_) {
    benchmarkRun_ = new BenchmarkRunDialog(tasks_, this);
    connect(benchmarkRun_, &BenchmarkRunDialog::errorOccurred, this, &MainWindow::reportError);
    connect(benchmarkRun_, &BenchmarkRunDialog::message, log_, &LogPanel::appendInfo);
  }
  benchmarkRun_->show();
  benchmarkRun_->raise();
  return benchmarkRun_;
}

void MainWindow::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QMainWindow::changeEvent(event);
}

void MainWindow::startEpisode(const QString& task, quint64 seed) {
  toolBar_->setChoice(task, seed);
  session_->start(task, seed);
}

void MainWindow::restoreSettings() {
  QSettings s;
  restoreGeometry(s.value(settings::kMainWindowGeometry).toByteArray());
  camera_->showAllBoxesAction()->setChecked(s.value(settings::kShowAllBoxes, false).toBool());
  workspaces_->restore(s);
  toolBar_->setChoice(s.value(settings::kLastTask).toString(), s.value(settings::kLastSeed, 0).toULongLong());
}

void MainWindow::saveSettings() {
  QSettings s;
  s.setValue(settings::kMainWindowGeometry, saveGeometry());
  workspaces_->save(s);
  s.setValue(settings::kShowAllBoxes, camera_->showAllBoxesAction()->isChecked());
  s.setValue(settings::kLastTask, toolBar_->task());
  s.setValue(settings::kLastSeed, toolBar_->seed());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  QMainWindow::closeEvent(event);
}

} // namespace adarpg::widgets
