#include "widgets/reactions/AnnotatePartReaction.h"

#include <QAction>
#include <QKeySequence>

namespace adarpg::widgets {

AnnotatePartReaction::AnnotatePartReaction(QWidget* dialogParent)
    : Reaction("actionAnnotatePart", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), dialogParent, nullptr) {
  retranslate();
  updateState();
}

void AnnotatePartReaction::setRecord(std::shared_ptr<const EpisodeRecord> record) {
  record_ = std::move(record);
  updateState();
}

bool AnnotatePartReaction::mayAct() const { return record_ && record_->cloud.size() > 0; }

void AnnotatePartReaction::act() {
  const QString what = QStringLiteral("episode:%1:seed=%2").arg(QString::fromStdString(record_->task)).arg(record_->seed);
  Q_EMIT annotateRequested(record_->cloud, what);
}

void AnnotatePartReaction::retranslate() {
  action()->setText(tr("&Annotate this part"));
  updateState();
}

void AnnotatePartReaction::updateState() {
  Reaction::updateState();
  const QString keys = action()->shortcut().toString(QKeySequence::NativeText);
  if (!mayAct()) {
    action()->setToolTip(tr("No part cloud yet: step the episode through the lift stage (or open a record folder) "
                            "to annotate its part (%1)")
                             .arg(keys));
    return;
  }
  const PartCloud& c = record_->cloud;
  action()->setToolTip((c.normals.size() == c.size()
                            ? tr("Open this part cloud (%1 points, with normals) in the Annotate workspace to fit its "
                                 "box (%2)")
                            : tr("Open this part cloud (%1 points) in the Annotate workspace to fit its box (%2)"))
                           .arg(c.size())
                           .arg(keys));
}

} // namespace adarpg::widgets
