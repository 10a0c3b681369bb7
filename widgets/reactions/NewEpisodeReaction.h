#pragma once
/// Episode > New episode with backends… (Ctrl+Shift+N): NewEpisodeDialog, filled from the
/// toolbar's task and seed and the stored backends; on OK the backends are made and stored as
/// Settings would (SettingsReaction::apply) and the episode starts. A backend that cannot be
/// made starts nothing and says why in the log.
#include "widgets/reactions/Reaction.h"

#include <QStringList>

namespace adarpg {
struct BackendChoice;
}

namespace adarpg::widgets {

class EpisodeSession;
class EpisodeToolBar;
class SettingsReaction;

class NewEpisodeReaction : public Reaction {
  Q_OBJECT
public:
  NewEpisodeReaction(EpisodeToolBar& toolBar, SettingsReaction& settings, EpisodeSession& session, QStringList tasks,
                     QWidget* dialogParent);
  void retranslate() override;

  /// What OK does: apply the backends (made off the GUI thread), then start `task` with `seed`
  /// once they stand. False when nothing can start now (an episode or backends are busy);
  /// backends that cannot be made start nothing, and the log says why.
  bool start(const QString& task, quint64 seed, const BackendChoice& choice);

protected:
  /// Shows the dialog.
  void act() override;
  /// Offered exactly when the toolbar's New episode is: while nothing holds a start back.
  bool mayAct() const override;

private:
  EpisodeToolBar& toolBar_;
  SettingsReaction& settings_;
  EpisodeSession& session_;
  QStringList tasks_;
};

} // namespace adarpg::widgets
