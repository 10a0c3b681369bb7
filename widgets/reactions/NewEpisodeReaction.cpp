#include "reactions/NewEpisodeReaction.h"

#include "session/ConsoleSettings.h"
#include "session/EpisodeSession.h"
#include "window/EpisodeToolBar.h"
#include "dialogs/NewEpisodeDialog.h"
#include "reactions/SettingsReaction.h"

#include <QAction>
#include <QSettings>

namespace adarpg::widgets {

NewEpisodeReaction::NewEpisodeReaction(EpisodeToolBar& toolBar, SettingsReaction& settings, EpisodeSession& session,
                                       QStringList tasks, QWidget* dialogParent)
    : QObject(dialogParent), toolBar_(toolBar), settings_(settings), session_(session), tasks_(std::move(tasks)),
      dialogParent_(dialogParent) {
  action_ = new QAction(this);
  action_->setObjectName(QStringLiteral("actionNewEpisodeWithBackends"));
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
  // Offered exactly when the toolbar's New episode is.
  QAction* plain = toolBar_.newEpisodeAction();
  connect(plain, &QAction::changed, this, [this, plain] { action_->setEnabled(plain->isEnabled()); });
  action_->setEnabled(plain->isEnabled());
  connect(action_, &QAction::triggered, this, [this] {
    NewEpisodeDialog dialog(tasks_, dialogParent_);
    const BackendChoice stored = backendChoiceFrom(QSettings());
    dialog.setValues(toolBar_.task(), toolBar_.seed(), stored);
    if (dialog.exec() == QDialog::Accepted) start(dialog.task(), dialog.seed(), dialog.choice(stored));
  });
  retranslate();
}

void NewEpisodeReaction::retranslate() {
  action_->setText(tr("New episode with &backends…"));
  action_->setToolTip(tr("Choose the task, seed, reasoner, grounder and variant of a new episode"));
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
