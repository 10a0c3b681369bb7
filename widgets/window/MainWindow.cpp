#include "window/MainWindow.h"

#include "dialogs/AffordanceTrainingDialog.h"
#include "views/AffordanceView.h"
#include "reactions/BenchmarkReaction.h"
#include "dialogs/BenchmarkRunDialog.h"
#include "window/ConsoleIcons.h"
#include "reactions/NewEpisodeReaction.h"
#include "panels/CameraPanel.h"
#include "views/CameraView.h"
#include "panels/DescriptionPanel.h"
#include "session/EpisodeMoment.h"
#include "session/EpisodeSession.h"
#include "window/EpisodeStatusBar.h"
#include "window/EpisodeToolBar.h"
#include "window/LanguageMenu.h"
#include "panels/LogPanel.h"
#include "panels/PolicyEditor.h"
#include "panels/PolicyPanel.h"
#include "panels/ReasoningPanel.h"
#include "reactions/RecordFolderReaction.h"
#include "reactions/RerunReaction.h"
#include "views/SceneView.h"
#include "session/SettingsKeys.h"
#include "reactions/SettingsReaction.h"
#include "dialogs/ShortcutsDialog.h"
#include "panels/SkillCallsPanel.h"
#include "panels/StageListPanel.h"
#include "panels/TimelinePanel.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>

namespace adarpg::widgets {
namespace {

struct DockInfo {
  MainWindow::Dock dock;
  const char* objectName;
};
constexpr DockInfo kDocks[] = {
    {MainWindow::Dock::Camera, "cameraDock"},     {MainWindow::Dock::Reasoning, "reasoningDock"},
    {MainWindow::Dock::Affordance, "affordanceDock"}, {MainWindow::Dock::Policy, "policyDock"},
    {MainWindow::Dock::Scene, "sceneDock"},       {MainWindow::Dock::Timeline, "timelineDock"},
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
  // Every view is a dock: no central widget, the side docks run the full height.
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
  buildDocks();
  buildMenus();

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

  resize(1440, 900);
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
  const std::map<Dock, QWidget*> content = {
      {Dock::Camera, cameraPanel_},   {Dock::Reasoning, reasoning_}, {Dock::Affordance, affordance_},
      {Dock::Policy, policy_},   {Dock::Scene, scene_},         {Dock::Timeline, timeline_},
      {Dock::Log, log_}};
  for (const DockInfo& info : kDocks) {
    auto* d = new QDockWidget(this);
    d->setObjectName(QString::fromLatin1(info.objectName)); // saveState() restores docks by name
    d->setWidget(content.at(info.dock));
    docks_[info.dock] = d;
  }
  // Left: the timeline over the reasoning; right: the policy; middle: camera and affordance
  // above, the live scene and the log below.
  addDockWidget(Qt::LeftDockWidgetArea, dock(Dock::Timeline));
  splitDockWidget(dock(Dock::Timeline), dock(Dock::Reasoning), Qt::Vertical);
  addDockWidget(Qt::RightDockWidgetArea, dock(Dock::Policy));
  addDockWidget(Qt::TopDockWidgetArea, dock(Dock::Camera));
  splitDockWidget(dock(Dock::Camera), dock(Dock::Affordance), Qt::Horizontal);
  addDockWidget(Qt::BottomDockWidgetArea, dock(Dock::Scene));
  splitDockWidget(dock(Dock::Scene), dock(Dock::Log), Qt::Horizontal);
  resizeDocks({dock(Dock::Timeline), dock(Dock::Policy)}, {330, 430}, Qt::Horizontal);
  resizeDocks({dock(Dock::Camera), dock(Dock::Scene)}, {440, 330}, Qt::Vertical);
  resizeDocks({dock(Dock::Timeline), dock(Dock::Reasoning)}, {420, 380}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  fileMenu_ = menuBar()->addMenu(QString());
  fileMenu_->addAction(folders_->openAction());
  fileMenu_->addAction(folders_->saveAction());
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

  viewMenu_ = menuBar()->addMenu(QString());
  for (const DockInfo& info : kDocks) viewMenu_->addAction(dock(info.dock)->toggleViewAction());
  viewMenu_->addAction(toolBar_->toggleViewAction());
  viewMenu_->addSeparator();
  languageMenu_ = new LanguageMenu(this);
  viewMenu_->addMenu(languageMenu_);

  toolsMenu_ = menuBar()->addMenu(QString());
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

void MainWindow::connectSession() {
  connect(session_, &EpisodeSession::busyChanged, this, &MainWindow::updateActions);
  connect(session_, &EpisodeSession::recordChanged, this, &MainWindow::showRecord);
  connect(session_, &EpisodeSession::sceneChanged, scene_, &SceneView::showSnapshot);
  connect(session_, &EpisodeSession::episodeStarted, this, [this](const EpisodeRecord& r) {
    timeline_->skillCalls()->clear();
    log_->appendInfo(tr("episode"), tr("started %1, seed %2: \"%3\"")
                                        .arg(QString::fromStdString(r.task))
                                        .arg(r.seed)
                                        .arg(QString::fromStdString(r.instruction)));
  });
  connect(session_, &EpisodeSession::stageStarted, this, [this](Stage s) {
    timeline_->stages()->markRunning(s);
    if (s == Stage::Execute) timeline_->skillCalls()->clear();
    statusBar_->showMessage(tr("Running %1…").arg(StageListPanel::title(s)));
  });
  connect(session_, &EpisodeSession::stageFinished, this, [this](Stage s, const EpisodeRecord& r) {
    statusBar_->showMessage(tr("Finished %1").arg(StageListPanel::title(s)), 4000);
    // The stage's error names the first issue; the others, marked in the editor too, go here.
    if (s == Stage::Execute && !r.policy.ok())
      for (std::size_t i = 1; i < r.policy.issues.size(); ++i)
        log_->appendError(QStringLiteral("policy"), r.policy.issues[i].line > 0
                                                        ? tr("line %1: %2")
                                                              .arg(r.policy.issues[i].line)
                                                              .arg(QString::fromStdString(r.policy.issues[i].message))
                                                        : QString::fromStdString(r.policy.issues[i].message));
  });
  connect(session_, &EpisodeSession::skillEvent, this, [this](const SkillEvent& e) {
    timeline_->skillCalls()->append(e);
    policy_->editor()->markExecutingLine(e.call.line);
  });
  connect(session_, &EpisodeSession::callWaitingChanged, this, [this](int line, const QString& skill) {
    if (line > 0) {
      policy_->editor()->markExecutingLine(line);
      statusBar_->showMessage(tr("Line %1: %2 waits. Step (Space) runs it, Run (F5) runs the rest.").arg(line).arg(skill));
    }
    updateActions();
  });
  connect(session_, &EpisodeSession::errorOccurred, this, &MainWindow::reportError);
  connect(folders_, &RecordFolderReaction::errorOccurred, this, &MainWindow::reportError);
  connect(settings_, &SettingsReaction::errorOccurred, this, &MainWindow::reportError);
  connect(benchmark_, &BenchmarkReaction::errorOccurred, this, &MainWindow::reportError);
  connect(settings_, &SettingsReaction::applied, this, [this](const Backends& b, const EpisodeConfig& c) {
    statusBar_->showBackends(b, c.variant);
    affordance_->setThreshold(c.skills.scoreThreshold);
    log_->appendInfo(tr("settings"), tr("new episodes use the new settings"));
  });
  connect(folders_, &RecordFolderReaction::busyChanged, this, &MainWindow::updateActions);
  connect(settings_, &SettingsReaction::busyChanged, this, [this](bool busy) {
    const QString making = tr("Making the backends…");
    if (busy) statusBar_->showMessage(making);
    else if (statusBar_->currentMessage() == making) statusBar_->clearMessage(); // not a message shown since
    updateActions();
  });
  connect(folders_, &RecordFolderReaction::opened, this, [this](const QString& dir) {
    timeline_->skillCalls()->clear();
    timeline_->skillCalls()->showRecord(session_->record());
    // New episode and Reset then start from the opened record's task and seed.
    toolBar_->setChoice(QString::fromStdString(session_->record().task), session_->record().seed);
    log_->appendInfo(tr("record"), tr("opened %1").arg(dir));
  });
  connect(folders_, &RecordFolderReaction::saved, this,
          [this](const QString& dir) { log_->appendInfo(tr("record"), tr("saved %1").arg(dir)); });
  connect(session_, &EpisodeSession::message, log_, &LogPanel::appendInfo);
  connect(session_, &EpisodeSession::episodeFinished, this, [this](const EpisodeRecord& r) {
    if (r.verdict)
      log_->appendInfo(tr("judge"), tr("the simulator judges the episode a %1")
                                        .arg(r.verdict->success ? tr("success") : tr("failure")));
  });
}

bool MainWindow::editsNeedRerun() const {
  return session_->isLoaded() || session_->next() == Stage::Judge || session_->next() == Stage::Done;
}

void MainWindow::applyCode(const QString& code) {
  if (!editsNeedRerun()) return session_->setPolicyCode(code);
  EpisodeEdit edit;
  edit.code = code.toStdString();
  session_->rerunWith(edit);
}

void MainWindow::applyDescription(const QString& text) {
  if (!editsNeedRerun()) return session_->setDescription(text);
  EpisodeEdit edit;
  edit.description = text.toStdString();
  session_->rerunWith(edit);
}

void MainWindow::applyBox(const Box& box) {
  if (startsNothing()) return; // a drawn box is not queued behind running work
  if (!editsNeedRerun()) return session_->setBox(box);
  EpisodeEdit edit;
  edit.box = box;
  session_->rerunWith(edit);
}

void MainWindow::reportError(const QString& stage, const QString& message) {
  log_->appendError(stage, message);
  // Bring the log forward instead of interrupting with a dialog.
  dock(Dock::Log)->show();
  dock(Dock::Log)->raise();
  statusBar_->showMessage(tr("Error in %1: %2").arg(stage, message), 10000);
}

void MainWindow::showMoment(const EpisodeMoment& moment, const QString& text) {
  // Converted here, on a click: a moment is looked at, not streamed.
  const SharedRecordView view = makeRecordView(moment.record);
  camera_->showView(*view);
  affordance_->showRecord(view->record);
  timeline_->showMoment(text);
}

void MainWindow::showStageMoment(Stage s) {
  if (!session_->hasRecord()) return;
  const EpisodeRecord& r = session_->record();
  bool ran = false;
  for (const StageTiming& t : r.timings) ran = ran || t.stage == s;
  if (!ran) return; // nothing of it to show yet
  showMoment(momentAfterStage(r, s), tr("Showing the episode after the %1 stage (a new stage or a click on a skill "
                                        "call shows another moment)")
                                         .arg(StageListPanel::title(s)));
}

void MainWindow::showCallMoment(int index) {
  const EpisodeRecord& r = session_->record();
  if (index < 0 || index >= static_cast<int>(r.skillEvents.size())) return;
  const EpisodeMoment m = momentAtCall(r, index);
  showMoment(m, describeCall(r, m, index));
}

void MainWindow::showRecord(const EpisodeRecord& r, Stage next) {
  const bool have = session_->hasRecord();
  timeline_->showMoment(QString()); // the live record replaces a moment looked back at
  // The images come converted and the record shared (RecordView, made on the episode thread):
  // the camera and the affordance view take references, not copies.
  camera_->showView(*session_->view());
  reasoning_->showRecord(r);
  affordance_->showRecord(session_->view()->record);
  policy_->showRecord(r);
  timeline_->stages()->showRecord(r, next, have);
  timeline_->skillCalls()->showRecord(r);
  if (!session_->hasEpisode()) scene_->clear(); // a loaded record has no live scene
  statusBar_->showRecord(r, have);
  updateActions();
}

bool MainWindow::startsNothing() const {
  // A record folder being read counts: a run started meanwhile would be overwritten by it. So do
  // backends being made: a new episode or re-run started meanwhile would run with the old ones.
  return session_->busy() || folders_->busy() || settings_->busy();
}

void MainWindow::updateActions() {
  const bool busy = startsNothing(), have = session_->hasEpisode();
  const bool finished = session_->next() == Stage::Done;
  toolBar_->updateState(busy, session_->busy(), have, finished, session_->waitingCall().has_value());
  // A finished or loaded episode takes edits too: they re-run it (applyCode()).
  reasoning_->description()->setApplyEnabled(!busy && session_->hasRecord());
  policy_->setApplyEnabled(!busy && session_->hasRecord());
  // Re-run and Open wait for backends being made too (a re-run would take the old ones).
  rerun_->setHeld(settings_->busy());
  folders_->setHeld(settings_->busy());
}

void MainWindow::startEpisode(const QString& task, quint64 seed) {
  toolBar_->setChoice(task, seed);
  session_->start(task, seed);
}

void MainWindow::restoreSettings() {
  QSettings s;
  restoreGeometry(s.value(settings::kMainWindowGeometry).toByteArray());
  restoreState(s.value(settings::kMainWindowState).toByteArray(), settings::kMainWindowStateVersion);
  toolBar_->setChoice(s.value(settings::kLastTask).toString(), s.value(settings::kLastSeed, 0).toULongLong());
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue(settings::kMainWindowGeometry, saveGeometry());
  s.setValue(settings::kMainWindowState, saveState(settings::kMainWindowStateVersion));
  s.setValue(settings::kLastTask, toolBar_->task());
  s.setValue(settings::kLastSeed, toolBar_->seed());
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  QMainWindow::closeEvent(event);
}

} // namespace adarpg::widgets
