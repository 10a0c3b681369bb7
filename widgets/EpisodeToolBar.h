#pragma once
/// The episode toolbar and its actions: New episode (task, seed), Step (Space) and Run (F5).
#include <QToolBar>

class QAction;
class QComboBox;
class QSpinBox;

namespace adarpg::widgets {

class EpisodeToolBar : public QToolBar {
  Q_OBJECT
public:
  EpisodeToolBar(const QStringList& tasks, QWidget* parent = nullptr);

  QAction* newEpisodeAction() const { return newEpisode_; }
  QAction* stepAction() const { return step_; }
  QAction* runAction() const { return run_; }

  QString task() const;
  quint64 seed() const;
  /// Selects `task` (if offered) and `seed`.
  void setChoice(const QString& task, quint64 seed);

  /// Enables the actions that fit the state: nothing while busy; Step and Run only with an
  /// open, unfinished episode.
  void updateState(bool busy, bool haveEpisode, bool finished);

Q_SIGNALS:
  void newEpisodeRequested(const QString& task, quint64 seed);

private:
  QComboBox* task_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QAction* newEpisode_ = nullptr;
  QAction* step_ = nullptr;
  QAction* run_ = nullptr;
};

} // namespace adarpg::widgets
