#pragma once
/// The episode toolbar and its actions: New episode (task, seed), Step (Space, F10), Run (F5),
/// Pause (F6: stop after the running stage), Stop (Shift+F5: cancel now) and Reset (Ctrl+R:
/// the same task and seed from the start).
#include <QToolBar>

class QAction;
class QComboBox;
class QSpinBox;

class QLabel;

namespace adarpg::widgets {

class EpisodeToolBar : public QToolBar {
  Q_OBJECT
public:
  EpisodeToolBar(const QStringList& tasks, QWidget* parent = nullptr);

  QAction* newEpisodeAction() const { return newEpisode_; }
  QAction* stepAction() const { return step_; }
  QAction* runAction() const { return run_; }
  QAction* pauseAction() const { return pause_; }
  QAction* stopAction() const { return stop_; }
  QAction* resetAction() const { return reset_; }

  QString task() const;
  quint64 seed() const;
  /// Selects `task` (if offered) and `seed`.
  void setChoice(const QString& task, quint64 seed);

  /// Enables the actions that fit the state: nothing while busy; Step and Run only with an
  /// open, unfinished episode, or while a skill call waits in step mode (`callWaiting`).
  /// `busy`: nothing may start (an episode stage, a folder being read, backends being made);
  /// `running`: an episode stage runs, which Pause and Stop act on.
  void updateState(bool busy, bool running, bool haveEpisode, bool finished, bool callWaiting = false);

protected:
  void changeEvent(QEvent* event) override;

Q_SIGNALS:
  void newEpisodeRequested(const QString& task, quint64 seed);
  /// Reset: the episode of the current choice again, from its first stage.
  void resetRequested(const QString& task, quint64 seed);

private:
  QComboBox* task_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QAction* newEpisode_ = nullptr;
  QAction* step_ = nullptr;
  QAction* run_ = nullptr;
  QAction* pause_ = nullptr;
  QAction* stop_ = nullptr;
  QAction* reset_ = nullptr;
  QLabel* taskLabel_ = nullptr;
  QLabel* seedLabel_ = nullptr;
  void retranslate();
};

} // namespace adarpg::widgets
