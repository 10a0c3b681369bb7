#pragma once
/// The "Re-run from selected stage" action (Ctrl+Shift+R): re-runs the shown episode from the
/// stage selected in the timeline, in a fresh scene, with the earlier stages' recorded
/// artifacts (StageRerun.h). Enabled when the worker is idle, a record is shown and a stage
/// is selected.
#include <QObject>

class QAction;

namespace adarpg::widgets {

class EpisodeSession;
class StageListPanel;

class RerunReaction : public QObject {
  Q_OBJECT
public:
  RerunReaction(EpisodeSession& session, StageListPanel& stages, QObject* parent);
  QAction* action() const { return action_; }
  void updateState();
  /// While held (backends being made) the action is off whatever the selection.
  void setHeld(bool held);
  void retranslate();

private:
  EpisodeSession& session_;
  StageListPanel& stages_;
  QAction* action_ = nullptr;
  bool held_ = false;
};

} // namespace adarpg::widgets
