#include "widgets/reactions/RerunReaction.h"

#include "widgets/panels/StageListPanel.h"
#include "widgets/session/EpisodeSession.h"
#include "widgets/session/SessionActivity.h"

#include <QAction>

namespace adarpg::widgets {

RerunReaction::RerunReaction(EpisodeSession& session, StageListPanel& stages, QWidget* parent)
    : Reaction("actionRerunFromStage", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R), // Ctrl+R is Reset
               parent, &session.activity()),
      session_(session), stages_(stages) {
  connect(&stages_, &QTreeWidget::itemSelectionChanged, this, &RerunReaction::updateState);
  retranslate();
  updateState();
}

void RerunReaction::act() {
  if (const auto stage = stages_.selectedStage()) session_.rerunFrom(*stage);
}

bool RerunReaction::mayAct() const {
  using Work = SessionActivity::Work;
  return !activity().busy(Work::Backends) && !activity().busy(Work::Episode) && activity().hasRecord() &&
         stages_.selectedStage().has_value();
}

void RerunReaction::retranslate() {
  action()->setText(tr("Re-run from selected stage"));
  action()->setIconText(tr("Re-run")); // the toolbar's; the menu names the stage
  action()->setToolTip(tr("Run the episode again in a fresh scene from the stage selected in the timeline; "
                          "earlier stages keep their recorded results"));
}

} // namespace adarpg::widgets
