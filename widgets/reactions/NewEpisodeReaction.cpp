#include "widgets/reactions/NewEpisodeReaction.h"

#include "widgets/session/ConsoleSettings.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SessionActivity.h"
#include "widgets/window/EpisodeToolBar.h"
#include "widgets/dialogs/NewEpisodeDialog.h"
#include "widgets/reactions/SettingsReaction.h"

#include <QAction>
#include <QSettings>

namespace adarpg::widgets {

NewEpisodeReaction::NewEpisodeReaction(EpisodeToolBar& toolBar, SettingsReaction& settings, EpisodeSession& session,
                                       QStringList tasks, QWidget* dialogParent)
    : Reaction("actionNewEpisodeWithBackends", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N), dialogParent,
               &session.activity()),
      toolBar_(toolBar), settings_(settings), session_(session), tasks_(std::move(tasks)) {
  retranslate();
  updateState();
}

void NewEpisodeReaction::act() {
  NewEpisodeDialog dialog(tasks_, dialogParent());
  const BackendChoice stored = backendChoiceFrom(QSettings());
  dialog.setValues(toolBar_.task(), toolBar_.seed(), stored);
  if (dialog.exec() == QDialog::Accepted) start(dialog.task(), dialog.seed(), dialog.choice(stored));
}

bool NewEpisodeReaction::mayAct() const { return !activity().startsNothing() && !tasks_.isEmpty(); }

void NewEpisodeReaction::retranslate() {
  action()->setText(tr("New episode with &backends…"));
  action()->setToolTip(tr("Choose the task, seed, reasoner, grounder and variant of a new episode"));
}

bool NewEpisodeReaction::start(const QString& task, quint64 seed, const BackendChoice& choice) {
  if (session_.busy()) return false;
  // apply() is false, storing nothing, while backends are still being made.
  return settings_.apply(choice, skillParamsFrom(QSettings(), session_.config().skills), [this, task, seed](bool ok) {
    if (!ok) return; // the log says why the backends could not be made
    // Queued behind the hand-over of the new backends, so the episode runs with them.
    toolBar_.setChoice(task, seed);
    session_.start(task, seed);
  });
}

} // namespace adarpg::widgets
