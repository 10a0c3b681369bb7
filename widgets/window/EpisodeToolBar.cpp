#include "widgets/window/EpisodeToolBar.h"

#include "widgets/window/ConsoleIcons.h"

#include <QAction>
#include <QComboBox>
#include <QEvent>
#include <QLabel>
#include <QSpinBox>
#include <QStyle>

#include <limits>

namespace adarpg::widgets {

EpisodeToolBar::EpisodeToolBar(const QStringList& tasks, QWidget* parent) : QToolBar(parent) {
  setObjectName(QStringLiteral("episodeToolBar"));
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);

  taskLabel_ = new QLabel(this);
  addWidget(taskLabel_);
  task_ = new QComboBox(this);
  task_->setObjectName(QStringLiteral("taskCombo"));
  task_->addItems(tasks);
  addWidget(task_);

  seedLabel_ = new QLabel(this);
  addWidget(seedLabel_);
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("seedSpin"));
  seed_->setRange(0, std::numeric_limits<int>::max());
  addWidget(seed_);

  const auto action = [this](const char* icon, QStyle::StandardPixmap fallback, const char* name) {
    QAction* a = addAction(consoleIcon(QString::fromLatin1(icon), fallback, style()), QString());
    a->setObjectName(QString::fromLatin1(name));
    return a;
  };
  newEpisode_ = action("new-episode", QStyle::SP_FileIcon, "actionNewEpisode");
  newEpisode_->setShortcut(QKeySequence::New);
  connect(newEpisode_, &QAction::triggered, this, [this] { Q_EMIT newEpisodeRequested(task(), seed()); });

  addSeparator();
  step_ = action("step", QStyle::SP_MediaSkipForward, "actionStep");
  step_->setShortcuts({QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_F10)});
  run_ = action("run", QStyle::SP_MediaPlay, "actionRun");
  run_->setShortcut(Qt::Key_F5);
  pause_ = action("pause", QStyle::SP_MediaPause, "actionPause");
  pause_->setShortcut(Qt::Key_F6);
  stop_ = action("stop", QStyle::SP_MediaStop, "actionStop");
  stop_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  reset_ = action("reset", QStyle::SP_BrowserReload, "actionReset");
  reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(reset_, &QAction::triggered, this, [this] { Q_EMIT resetRequested(task(), seed()); });

  retranslate();
  updateState(false, false, false, false);
}

void EpisodeToolBar::retranslate() {
  setWindowTitle(tr("Episode"));
  taskLabel_->setText(tr("Task "));
  task_->setToolTip(tr("The task of the next episode"));
  seedLabel_->setText(tr("  Seed "));
  seed_->setToolTip(tr("The seed of the next episode's scene and policy randomness"));
  const auto keys = [](QAction* a) { return a->shortcut().toString(QKeySequence::NativeText); };
  newEpisode_->setText(tr("New episode"));
  newEpisode_->setToolTip(tr("Build the scene of the chosen task and seed (%1)").arg(keys(newEpisode_)));
  step_->setText(tr("Step"));
  step_->setToolTip(tr("Run the next stage, or the next skill call while the policy executes (Space or F10)"));
  run_->setText(tr("Run"));
  run_->setToolTip(tr("Run the remaining stages (F5)"));
  pause_->setText(tr("Pause"));
  pause_->setToolTip(tr("Stop running after the current stage (%1)").arg(keys(pause_)));
  stop_->setText(tr("Stop"));
  stop_->setToolTip(tr("Cancel the running stage now; Step then judges the episode (%1)").arg(keys(stop_)));
  reset_->setText(tr("Reset"));
  reset_->setToolTip(tr("Start the chosen task and seed again from the first stage (%1)").arg(keys(reset_)));
}

QString EpisodeToolBar::task() const { return task_->currentText(); }

quint64 EpisodeToolBar::seed() const { return static_cast<quint64>(seed_->value()); }

void EpisodeToolBar::setChoice(const QString& task, quint64 seed) {
  const int i = task_->findText(task);
  if (i >= 0) task_->setCurrentIndex(i);
  seed_->setValue(static_cast<int>(std::min<quint64>(seed, static_cast<quint64>(seed_->maximum()))));
}

void EpisodeToolBar::updateState(bool busy, bool running, bool haveEpisode, bool finished, bool callWaiting) {
  newEpisode_->setEnabled(!busy && task_->count() > 0);
  reset_->setEnabled(!busy && task_->count() > 0);
  task_->setEnabled(!busy);
  seed_->setEnabled(!busy);
  step_->setEnabled((!busy && haveEpisode && !finished) || callWaiting);
  run_->setEnabled((!busy && haveEpisode && !finished) || callWaiting);
  pause_->setEnabled(running && haveEpisode);
  stop_->setEnabled(running && haveEpisode);
}

void EpisodeToolBar::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QToolBar::changeEvent(event);
}

} // namespace adarpg::widgets
