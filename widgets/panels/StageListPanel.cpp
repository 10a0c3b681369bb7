#include "widgets/panels/StageListPanel.h"

#include <QCoreApplication>
#include <QEvent>
#include <QHeaderView>

#include <algorithm>

namespace adarpg::widgets {
namespace {

int indexOf(Stage s) {
  const auto& all = allStages();
  return static_cast<int>(std::find(all.begin(), all.end(), s) - all.begin());
}

} // namespace

StageListPanel::StageListPanel(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("stageList"));
  setRootIsDecorated(false);
  setSelectionMode(QAbstractItemView::SingleSelection); // the stage to re-run from
  for (Stage s : allStages()) {
    auto* item = new QTreeWidgetItem(this);
    item->setData(StageColumn, Qt::ToolTipRole, QString::fromUtf8(toString(s)));
    item->setTextAlignment(TimeColumn, Qt::AlignRight | Qt::AlignVCenter);
  }
  statuses_.assign(allStages().size(), Status::None);
  retranslate();
  header()->setSectionResizeMode(StageColumn, QHeaderView::ResizeToContents);
  header()->setSectionResizeMode(StatusColumn, QHeaderView::Stretch);
  header()->setSectionResizeMode(TimeColumn, QHeaderView::ResizeToContents);
  header()->setStretchLastSection(false);
}

QString StageListPanel::title(Stage stage) {
  // The paper's stage names; the command line and the records keep the English identifiers.
  switch (stage) {
  case Stage::Capture: return tr("capture");
  case Stage::Describe: return tr("describe");
  case Stage::Ground: return tr("ground");
  case Stage::Segment: return tr("segment");
  case Stage::Lift: return tr("lift");
  case Stage::Afford: return tr("afford");
  case Stage::Plan: return tr("plan");
  case Stage::Execute: return tr("execute");
  case Stage::Judge: return tr("judge");
  case Stage::Done: return tr("done");
  }
  return QString::fromUtf8(toString(stage));
}

QString StageListPanel::statusText(Status status) {
  switch (status) {
  case Status::None: return {};
  case Status::Next: return tr("next");
  case Status::Running: return tr("running");
  case Status::Failed: return tr("failed");
  case Status::Done: return tr("done");
  case Status::Skipped: return tr("skipped");
  }
  return {};
}

void StageListPanel::retranslate() {
  setHeaderLabels({tr("Stage"), tr("Status"), tr("ms")});
  const auto& all = allStages();
  for (std::size_t i = 0; i < all.size(); ++i) {
    QTreeWidgetItem* item = topLevelItem(static_cast<int>(i));
    item->setText(StageColumn, title(all[i]));
    item->setText(StatusColumn, statusText(statuses_[i]));
  }
}

void StageListPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QTreeWidget::changeEvent(event);
}

void StageListPanel::setStatus(Stage stage, Status status, const QColor& colour) {
  auto* item = itemOf(stage);
  if (!item) return;
  statuses_[static_cast<std::size_t>(indexOf(stage))] = status;
  item->setText(StatusColumn, statusText(status));
  item->setForeground(StatusColumn, colour);
}

QTreeWidgetItem* StageListPanel::itemOf(Stage stage) const {
  const int i = indexOf(stage);
  return i < topLevelItemCount() ? topLevelItem(i) : nullptr;
}

std::optional<Stage> StageListPanel::selectedStage() const {
  const auto items = selectedItems();
  if (items.isEmpty()) return std::nullopt;
  const int i = indexOfTopLevelItem(items.front());
  if (i < 0 || i >= static_cast<int>(allStages().size())) return std::nullopt;
  return allStages()[static_cast<std::size_t>(i)];
}

void StageListPanel::selectStage(Stage stage) {
  if (auto* item = itemOf(stage)) setCurrentItem(item);
}

QString StageListPanel::statusOf(Stage stage) const {
  const auto* item = itemOf(stage);
  return item ? item->text(StatusColumn) : QString();
}

void StageListPanel::markRunning(Stage stage) {
  setStatus(stage, Status::Running, palette().color(QPalette::Highlight));
}

void StageListPanel::showRecord(const EpisodeRecord& r, Stage next, bool haveEpisode) {
  const int nextIndex = next == Stage::Done ? indexOf(Stage::Done) : indexOf(next);
  for (Stage s : allStages()) {
    auto* item = itemOf(s);
    // Timings accumulate over re-runs; the latest one is the stage's current result.
    const StageTiming* timing = nullptr;
    for (const auto& t : r.timings)
      if (t.stage == s) timing = &t;
    const int i = indexOf(s);
    Status status = Status::None;
    QColor colour = palette().color(QPalette::Text);
    if (!haveEpisode) {
      // an empty list
    } else if (s == next) {
      status = Status::Next;
      colour = palette().color(QPalette::Link);
    } else if (!r.error.empty() && r.errorStage == toString(s)) {
      status = Status::Failed;
      colour = QColor(0xc0, 0x00, 0x00);
    } else if (i < nextIndex || next == Stage::Done) {
      // Before the next stage without a timing: a failure sent the episode past it.
      status = timing ? Status::Done : Status::Skipped;
      if (!timing) colour = palette().color(QPalette::PlaceholderText);
    }
    setStatus(s, status, colour);
    // A time shown for a stage that will run again would be stale.
    const bool current = timing && haveEpisode && (i < nextIndex || next == Stage::Done || status == Status::Failed);
    item->setText(TimeColumn, current ? QString::number(timing->ms, 'f', 1) : QString());
  }
}

} // namespace adarpg::widgets
