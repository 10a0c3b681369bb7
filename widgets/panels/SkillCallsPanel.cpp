#include "widgets/panels/SkillCallsPanel.h"
#include "core/skills/SkillApi.h"

#include <QEvent>
#include <QHeaderView>

namespace adarpg::widgets {

SkillCallsPanel::SkillCallsPanel(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("skillCallList"));
  setRootIsDecorated(false);
  setUniformRowHeights(true);
  setAlternatingRowColors(true);
  retranslate();
  header()->setStretchLastSection(true);
  for (int c = IndexColumn; c < NoteColumn; ++c) header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
}

void SkillCallsPanel::retranslate() {
  setHeaderLabels({tr("#"), tr("Line"), tr("Skill"), tr("Arguments"), tr("Result"), tr("Note")});
}

void SkillCallsPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QTreeWidget::changeEvent(event);
}

QString SkillCallsPanel::argumentsOf(const SkillCall& c) { return QString::fromStdString(adarpg::argumentsOf(c)); }

void SkillCallsPanel::append(const SkillEvent& e) {
  auto* item = new QTreeWidgetItem(this);
  item->setText(IndexColumn, QString::number(topLevelItemCount()));
  item->setText(LineColumn, QString::number(e.call.line));
  item->setText(SkillColumn, QString::fromStdString(e.call.name));
  item->setText(ArgsColumn, argumentsOf(e.call));
  // The feedback is what the policy saw, so it is shown as Python's literal.
  item->setText(ResultColumn, e.result ? QStringLiteral("True") : QStringLiteral("False"));
  item->setForeground(ResultColumn, e.result ? QColor(0x06, 0x7d, 0x17) : QColor(0xc0, 0x00, 0x00));
  item->setText(NoteColumn, QString::fromStdString(e.note));
  item->setToolTip(NoteColumn, item->text(NoteColumn));
  for (int c : {IndexColumn, LineColumn}) item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
  scrollToItem(item);
}

void SkillCallsPanel::showRecord(const EpisodeRecord& r) {
  if (static_cast<int>(r.skillEvents.size()) == topLevelItemCount()) return;
  clear();
  setUpdatesEnabled(false);
  for (const auto& e : r.skillEvents) append(e);
  setUpdatesEnabled(true);
}

} // namespace adarpg::widgets
