#include "MainWindow.h"

#include "CameraView.h"
#include "DescriptionPanel.h"
#include "EpisodeSession.h"
#include "EpisodeStatusBar.h"
#include "EpisodeToolBar.h"
#include "LogPanel.h"
#include "PolicyEditor.h"
#include "PolicyPanel.h"
#include "SettingsKeys.h"
#include "SkillCallsPanel.h"
#include "StageListPanel.h"

#include <QAction>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>

namespace adarpg::widgets {

MainWindow::MainWindow(ConsoleSetup setup, QWidget* parent) : QMainWindow(parent) {
  setObjectName(QStringLiteral("mainWindow"));
  setWindowTitle(tr("AdaRPG Console"));
  setDockNestingEnabled(true);

  statusBar_ = new EpisodeStatusBar(this);
  setStatusBar(statusBar_);
  statusBar_->showBackends(setup.backends, setup.config.variant);

  session_ = new EpisodeSession(std::move(setup.environment), setup.backends, setup.config, this);

  camera_ = new CameraView(this);
  setCentralWidget(camera_);

  toolBar_ = new EpisodeToolBar(setup.tasks, this);
  addToolBar(Qt::TopToolBarArea, toolBar_);

  description_ = new DescriptionPanel(this);
  policy_ = new PolicyPanel(this);
  stages_ = new StageListPanel(this);
  skillCalls_ = new SkillCallsPanel(this);
  log_ = new LogPanel(this);

  QMenu* episodeMenu = menuBar()->addMenu(tr("&Episode"));
  episodeMenu->addAction(toolBar_->newEpisodeAction());
  episodeMenu->addAction(toolBar_->stepAction());
  episodeMenu->addAction(toolBar_->runAction());
  episodeMenu->addSeparator();
  QAction* quit = episodeMenu->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setObjectName(QStringLiteral("actionQuit"));
  quit->setShortcut(QKeySequence::Quit);
  QMenu* viewMenu = menuBar()->addMenu(tr("&View"));

  const auto dock = [&](QWidget* w, const QString& title, const char* name, Qt::DockWidgetArea area) {
    QDockWidget* d = addDock(w, title, QString::fromLatin1(name), area);
    viewMenu->addAction(d->toggleViewAction());
    return d;
  };
  QDockWidget* stagesDock = dock(stages_, tr("Stages"), "stagesDock", Qt::LeftDockWidgetArea);
  QDockWidget* descriptionDock = dock(description_, tr("Part description"), "descriptionDock", Qt::LeftDockWidgetArea);
  QDockWidget* policyDock = dock(policy_, tr("Policy code"), "policyDock", Qt::RightDockWidgetArea);
  QDockWidget* skillDock = dock(skillCalls_, tr("Skill calls"), "skillCallsDock", Qt::BottomDockWidgetArea);
  QDockWidget* logDock = dock(log_, tr("Log"), "logDock", Qt::BottomDockWidgetArea);
  logDock_ = logDock;
  splitDockWidget(stagesDock, descriptionDock, Qt::Vertical);
  tabifyDockWidget(skillDock, logDock);
  skillDock->raise();
  resizeDocks({stagesDock, policyDock}, {260, 460}, Qt::Horizontal);
  resizeDocks({skillDock}, {220}, Qt::Vertical);
  viewMenu->addAction(toolBar_->toggleViewAction());

  connect(toolBar_, &EpisodeToolBar::newEpisodeRequested, session_, &EpisodeSession::start);
  connect(toolBar_->stepAction(), &QAction::triggered, session_, &EpisodeSession::step);
  connect(toolBar_->runAction(), &QAction::triggered, session_, &EpisodeSession::runToEnd);
  connect(description_, &DescriptionPanel::applyRequested, session_, &EpisodeSession::setDescription);
  connect(policy_, &PolicyPanel::applyRequested, session_, &EpisodeSession::setPolicyCode);
  connectSession();

  resize(1440, 900);
  restoreSettings();
  updateActions();
  statusBar_->showMessage(tr("Choose a task and a seed, then start a new episode."));
}

MainWindow::~MainWindow() {
  // Stop the episode thread before the panels its signals update are destroyed.
  delete session_;
  session_ = nullptr;
}

QDockWidget* MainWindow::addDock(QWidget* content, const QString& title, const QString& objectName,
                                 Qt::DockWidgetArea area) {
  auto* d = new QDockWidget(title, this);
  d->setObjectName(objectName); // saveState() restores docks by name
  d->setWidget(content);
  addDockWidget(area, d);
  return d;
}

void MainWindow::connectSession() {
  connect(session_, &EpisodeSession::busyChanged, this, &MainWindow::updateActions);
  connect(session_, &EpisodeSession::recordChanged, this, &MainWindow::showRecord);
  connect(session_, &EpisodeSession::episodeStarted, this, [this](const EpisodeRecord& r) {
    skillCalls_->clear();
    log_->appendInfo(tr("episode"), tr("started %1, seed %2: \"%3\"")
                                        .arg(QString::fromStdString(r.task))
                                        .arg(r.seed)
                                        .arg(QString::fromStdString(r.instruction)));
  });
  connect(session_, &EpisodeSession::stageStarted, this, [this](Stage s) {
    stages_->markRunning(s);
    if (s == Stage::Execute) skillCalls_->clear();
    statusBar_->showMessage(tr("Running %1…").arg(QString::fromUtf8(toString(s))));
  });
  connect(session_, &EpisodeSession::stageFinished, this, [this](Stage s, const EpisodeRecord&) {
    statusBar_->showMessage(tr("Finished %1").arg(QString::fromUtf8(toString(s))), 4000);
  });
  connect(session_, &EpisodeSession::skillEvent, this, [this](const SkillEvent& e) {
    skillCalls_->append(e);
    policy_->editor()->markExecutingLine(e.call.line);
  });
  connect(session_, &EpisodeSession::errorOccurred, this, [this](const QString& stage, const QString& message) {
    log_->appendError(stage, message);
    // Bring the log forward instead of interrupting with a dialog.
    logDock_->raise();
    statusBar_->showMessage(tr("Error in %1: %2").arg(stage, message), 10000);
  });
  connect(session_, &EpisodeSession::message, log_, &LogPanel::appendInfo);
  connect(session_, &EpisodeSession::episodeFinished, this, [this](const EpisodeRecord& r) {
    if (r.verdict)
      log_->appendInfo(tr("judge"), tr("the simulator judges the episode a %1")
                                        .arg(r.verdict->success ? tr("success") : tr("failure")));
  });
}

void MainWindow::showRecord(const EpisodeRecord& r, Stage next) {
  const bool have = session_->hasEpisode();
  camera_->showRecord(r);
  description_->showRecord(r);
  policy_->showRecord(r);
  stages_->showRecord(r, next, have);
  skillCalls_->showRecord(r);
  statusBar_->showRecord(r, have);
  updateActions();
}

void MainWindow::updateActions() {
  const bool busy = session_->busy(), have = session_->hasEpisode();
  const bool finished = session_->next() == Stage::Done;
  toolBar_->updateState(busy, have, finished);
  description_->setApplyEnabled(!busy && have && !finished);
  policy_->setApplyEnabled(!busy && have && !finished);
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
