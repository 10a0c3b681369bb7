#pragma once
/// Episode > New episode with backends… (Ctrl+Shift+N): NewEpisodeDialog, filled from the
/// toolbar's task and seed and the stored backends; on OK the backends are made and stored as
/// Settings would (SettingsReaction::apply) and the episode starts. A backend that cannot be
/// made starts nothing and says why in the log.
#include <QObject>
#include <QStringList>

class QAction;
class QWidget;

namespace adarpg {
struct BackendChoice;
}

namespace adarpg::widgets {

class EpisodeSession;
class EpisodeToolBar;
class SettingsReaction;

class NewEpisodeReaction : public QObject {
  Q_OBJECT
public:
  NewEpisodeReaction(EpisodeToolBar& toolBar, SettingsReaction& settings, EpisodeSession& session,
                     QStringList tasks, QWidget* dialogParent);
  QAction* action() const { return action_; }
  void retranslate();

  /// What OK does: apply the backends (made off the GUI thread), then start `task` with `seed`
  /// once they stand. False when nothing can start now (an episode or backends are busy);
  /// backends that cannot be made start nothing, and the log says why.
  bool start(const QString& task, quint64 seed, const BackendChoice& choice);

private:
  EpisodeToolBar& toolBar_;
  SettingsReaction& settings_;
  EpisodeSession& session_;
  QStringList tasks_;
  QWidget* dialogParent_ = nullptr;
  QAction* action_ = nullptr;
};

} // namespace adarpg::widgets
