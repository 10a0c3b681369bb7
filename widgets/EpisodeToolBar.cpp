#include "EpisodeToolBar.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSpinBox>
#include <QStyle>

#include <limits>

namespace adarpg::widgets {

EpisodeToolBar::EpisodeToolBar(const QStringList& tasks, QWidget* parent) : QToolBar(tr("Episode"), parent) {
  setObjectName(QStringLiteral("episodeToolBar"));
  setToolButtonStyle(Qt::ToolButtonTextBesideIcon);

  addWidget(new QLabel(tr("Task "), this));
  task_ = new QComboBox(this);
  task_->setObjectName(QStringLiteral("taskCombo"));
  task_->addItems(tasks);
  task_->setToolTip(tr("The task of the next episode"));
  addWidget(task_);

  addWidget(new QLabel(tr("  Seed "), this));
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("seedSpin"));
  seed_->setRange(0, std::numeric_limits<int>::max());
  seed_->setToolTip(tr("The seed of the next episode's scene and policy randomness"));
  addWidget(seed_);

  newEpisode_ = addAction(style()->standardIcon(QStyle::SP_FileIcon), tr("New episode"));
  newEpisode_->setObjectName(QStringLiteral("actionNewEpisode"));
  newEpisode_->setShortcut(QKeySequence::New);
  newEpisode_->setToolTip(tr("Build the scene of the chosen task and seed (%1)")
                              .arg(newEpisode_->shortcut().toString(QKeySequence::NativeText)));
  connect(newEpisode_, &QAction::triggered, this, [this] { Q_EMIT newEpisodeRequested(task(), seed()); });

  addSeparator();
  step_ = addAction(style()->standardIcon(QStyle::SP_MediaSkipForward), tr("Step"));
  step_->setObjectName(QStringLiteral("actionStep"));
  step_->setShortcut(Qt::Key_Space);
  step_->setToolTip(tr("Run the next stage (Space)"));

  run_ = addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("Run"));
  run_->setObjectName(QStringLiteral("actionRun"));
  run_->setShortcut(Qt::Key_F5);
  run_->setToolTip(tr("Run the remaining stages (F5)"));

  updateState(false, false, false);
}

QString EpisodeToolBar::task() const { return task_->currentText(); }

quint64 EpisodeToolBar::seed() const { return static_cast<quint64>(seed_->value()); }

void EpisodeToolBar::setChoice(const QString& task, quint64 seed) {
  const int i = task_->findText(task);
  if (i >= 0) task_->setCurrentIndex(i);
  seed_->setValue(static_cast<int>(std::min<quint64>(seed, static_cast<quint64>(seed_->maximum()))));
}

void EpisodeToolBar::updateState(bool busy, bool haveEpisode, bool finished) {
  newEpisode_->setEnabled(!busy && task_->count() > 0);
  task_->setEnabled(!busy);
  seed_->setEnabled(!busy);
  step_->setEnabled(!busy && haveEpisode && !finished);
  run_->setEnabled(!busy && haveEpisode && !finished);
}

} // namespace adarpg::widgets
