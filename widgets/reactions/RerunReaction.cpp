#include "reactions/RerunReaction.h"

#include "session/EpisodeSession.h"
#include "panels/StageListPanel.h"

#include <QAction>

namespace adarpg::widgets {

RerunReaction::RerunReaction(EpisodeSession& session, StageListPanel& stages, QObject* parent)
    : QObject(parent), session_(session), stages_(stages) {
  action_ = new QAction(this);
  action_->setObjectName(QStringLiteral("actionRerunFromStage"));
  action_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R)); // Ctrl+R is Reset
  connect(action_, &QAction::triggered, this, [this] {
    if (held_) return;
    if (const auto stage = stages_.selectedStage()) session_.rerunFrom(*stage);
  });
  connect(&stages_, &QTreeWidget::itemSelectionChanged, this, &RerunReaction::updateState);
  retranslate();
  updateState();
}

void RerunReaction::updateState() {
  action_->setEnabled(!held_ && !session_.busy() && session_.hasRecord() && stages_.selectedStage().has_value());
}

void RerunReaction::setHeld(bool held) {
  held_ = held;
  updateState();
}

void RerunReaction::retranslate() {
  action_->setText(tr("Re-run from selected stage"));
  action_->setToolTip(tr("Run the episode again in a fresh scene from the stage selected in the timeline; "
                         "earlier stages keep their recorded results"));
}

} // namespace adarpg::widgets
