// The main window's side of the episode: what it shows as the session reports, the edits it
// sends back, and which of its actions the session's state allows.
#include "widgets/window/MainWindow.h"

#include "widgets/panels/DescriptionPanel.h"
#include "widgets/panels/LogPanel.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/panels/PolicyPanel.h"
#include "widgets/panels/ReasoningPanel.h"
#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"
#include "widgets/panels/TimelinePanel.h"
#include "widgets/reactions/BenchmarkReaction.h"
#include "widgets/reactions/RecordFolderReaction.h"
#include "widgets/reactions/SettingsReaction.h"
#include "widgets/session/EpisodeMoment.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SessionActivity.h"
#include "widgets/views/AffordanceView.h"
#include "widgets/views/CameraView.h"
#include "widgets/views/SceneView.h"
#include "widgets/window/EpisodeStatusBar.h"
#include "widgets/window/EpisodeToolBar.h"

#include <QDockWidget>

namespace adarpg::widgets {

void MainWindow::connectSession() {
  // The reactions follow the activity themselves; the toolbar and the apply buttons follow it here.
  connect(&session_->activity(), &SessionActivity::changed, this, &MainWindow::updateActions);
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
        log_->appendError(
            QStringLiteral("policy"),
            r.policy.issues[i].line > 0
                ? tr("line %1: %2").arg(r.policy.issues[i].line).arg(QString::fromStdString(r.policy.issues[i].message))
                : QString::fromStdString(r.policy.issues[i].message));
  });
  connect(session_, &EpisodeSession::skillEvent, this, [this](const SkillEvent& e) {
    timeline_->skillCalls()->append(e);
    policy_->editor()->markExecutingLine(e.call.line);
  });
  connect(session_, &EpisodeSession::callWaitingChanged, this, [this](int line, const QString& skill) {
    if (line > 0) {
      policy_->editor()->markExecutingLine(line);
      statusBar_->showMessage(
          session_->stepsCalls()
              ? tr("Line %1: %2 waits (Step skill calls is on). Step (Space) runs it; with Step skill calls off, "
                   "Run (F5) runs the rest.")
                    .arg(line)
                    .arg(skill)
              : tr("Line %1: %2 waits. Step (Space) runs it, Run (F5) runs the rest.").arg(line).arg(skill));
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
  connect(settings_, &SettingsReaction::busyChanged, this, [this](bool busy) {
    const QString making = tr("Making the backends…");
    if (busy)
      statusBar_->showMessage(making);
    else if (statusBar_->currentMessage() == making)
      statusBar_->clearMessage(); // not a message shown since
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
      log_->appendInfo(
          tr("judge"),
          tr("the simulator judges the episode a %1").arg(r.verdict->success ? tr("success") : tr("failure")));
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
  showAffordance(view->record);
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
  showAffordance(session_->view()->record);
  policy_->showRecord(r);
  timeline_->stages()->showRecord(r, next, have);
  timeline_->skillCalls()->showRecord(r);
  if (!session_->hasEpisode()) scene_->clear(); // a loaded record has no live scene
  statusBar_->showRecord(r, have);
  updateActions();
}

bool MainWindow::startsNothing() const { return session_->activity().startsNothing(); }

void MainWindow::updateActions() {
  const bool busy = startsNothing(), have = session_->hasEpisode();
  const bool finished = session_->next() == Stage::Done;
  toolBar_->updateState(busy, session_->busy(), have, finished, session_->waitingCall().has_value());
  // A finished or loaded episode takes edits too: they re-run it (applyCode()).
  reasoning_->description()->setApplyEnabled(!busy && session_->hasRecord());
  policy_->setApplyEnabled(!busy && session_->hasRecord());
}

} // namespace adarpg::widgets
