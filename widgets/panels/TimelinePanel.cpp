#include "widgets/panels/TimelinePanel.h"

#include "widgets/panels/SkillCallsPanel.h"
#include "widgets/panels/StageListPanel.h"

#include <QLabel>
#include <QSplitter>
#include <QVBoxLayout>

namespace adarpg::widgets {

TimelinePanel::TimelinePanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("timelinePanel"));
  auto* split = new QSplitter(Qt::Vertical, this);
  stages_ = new StageListPanel(split);
  calls_ = new SkillCallsPanel(split);
  split->addWidget(stages_);
  split->addWidget(calls_);
  split->setStretchFactor(0, 0);
  split->setStretchFactor(1, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);
  moment_ = new QLabel(this);
  moment_->setObjectName(QStringLiteral("momentLabel"));
  moment_->setWordWrap(true);
  moment_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  moment_->hide();
  layout->addWidget(moment_);

  connect(stages_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    const int i = stages_->indexOfTopLevelItem(item);
    if (i >= 0 && i < static_cast<int>(allStages().size()))
      Q_EMIT stageActivated(allStages()[static_cast<std::size_t>(i)]);
  });
  connect(calls_, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
    const int i = calls_->indexOfTopLevelItem(item);
    if (i >= 0) Q_EMIT skillCallActivated(i, item->text(SkillCallsPanel::LineColumn).toInt());
  });
}

void TimelinePanel::showMoment(const QString& text) {
  moment_->setText(text);
  moment_->setVisible(!text.isEmpty());
}

QString TimelinePanel::momentText() const { return moment_->text(); }

} // namespace adarpg::widgets
