#pragma once
/// The "Re-run from selected stage" action (Ctrl+Shift+R): re-runs the shown episode from the
/// stage selected in the timeline, in a fresh scene, with the earlier stages' recorded
/// artifacts (StageRerun.h). Enabled when the worker is idle, no backends are being made, a
/// record is shown and a stage is selected.
#include "widgets/reactions/Reaction.h"

namespace adarpg::widgets {

class EpisodeSession;
class StageListPanel;

class RerunReaction : public Reaction {
  Q_OBJECT
public:
  RerunReaction(EpisodeSession& session, StageListPanel& stages, QWidget* parent);
  void retranslate() override;

protected:
  void act() override;
  /// Backends being made hold it back too: the re-run would take the old ones.
  bool mayAct() const override;

private:
  EpisodeSession& session_;
  StageListPanel& stages_;
};

} // namespace adarpg::widgets
