#include "widgets/panels/PolicyPanel.h"
#include "widgets/panels/PolicyEditor.h"
#include "widgets/views/StatusLine.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTextCursor>
#include <QVBoxLayout>

namespace adarpg::widgets {

PolicyPanel::PolicyPanel(QWidget* parent) : QWidget(parent) {
  editor_ = new PolicyEditor(this);
  origin_ = new StatusLine(QStringLiteral("policyOriginLabel"), 160, this);
  apply_ = new QPushButton(this);
  apply_->setObjectName(QStringLiteral("applyCodeButton"));
  apply_->setEnabled(false);
  connect(apply_, &QPushButton::clicked, this, [this] { Q_EMIT applyRequested(editor_->toPlainText()); });
  revert_ = new QPushButton(this);
  revert_->setObjectName(QStringLiteral("revertCodeButton"));
  revert_->setEnabled(false);
  connect(revert_, &QPushButton::clicked, this, &PolicyPanel::revertToGenerated);
  connect(editor_, &QPlainTextEdit::textChanged, this, &PolicyPanel::updateRevert);

  auto* bottom = new QHBoxLayout;
  bottom->addWidget(origin_, 1);
  bottom->addWidget(revert_);
  bottom->addWidget(apply_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(editor_, 1);
  layout->addLayout(bottom);
  retranslate();
}

void PolicyPanel::retranslate() {
  apply_->setText(tr("Apply code"));
  apply_->setToolTip(tr("Run this code at the execute stage instead of the generated plan"));
  revert_->setText(tr("Revert to generated"));
  revert_->setToolTip(tr("Put the code the reasoner wrote back in the editor (Ctrl+Z undoes it)"));
  if (shown_.empty())
    origin_->setLine({});
  else if (codeSource_ == "file")
    origin_->setLine(tr("From a policy file"));
  else if (codeSource_ == "operator")
    origin_->setLine(tr("Edited by the operator"));
  else
    origin_->setLine(tr("Written by the %1 reasoner")
                         .arg(policyBackend_.empty() ? tr("unknown") : QString::fromStdString(policyBackend_)));
}

void PolicyPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void PolicyPanel::showRecord(const EpisodeRecord& r) {
  // An operator's code is not "generated": the last generated code stays the one to revert to.
  if (!r.code.code.empty() && r.codeSource != "operator") generated_ = r.code.code;
  if (r.code.code != shown_) {
    shown_ = r.code.code;
    editor_->setPlainText(QString::fromStdString(shown_));
  }
  updateRevert();
  codeSource_ = r.codeSource;
  const auto it = r.backends.find("policy");
  policyBackend_ = it == r.backends.end() ? std::string() : it->second;
  retranslate();
  if (r.skillEvents.empty()) editor_->markExecutingLine(0);
  // The lines the run blamed, while the editor holds the code that ran (an edit clears them).
  if (editor_->toPlainText() == QString::fromStdString(shown_)) {
    bool ran = false;
    for (const StageTiming& t : r.timings) ran = ran || t.stage == Stage::Execute;
    editor_->setErrorMarks(ran && !r.policy.ok() ? r.policy.issues : std::vector<PolicyIssue>{});
  }
}

void PolicyPanel::setApplyEnabled(bool enabled) { apply_->setEnabled(enabled); }

void PolicyPanel::updateRevert() {
  revert_->setEnabled(!generated_.empty() && editor_->toPlainText() != QString::fromStdString(generated_));
}

void PolicyPanel::revertToGenerated() {
  if (generated_.empty()) return;
  // Through a cursor, not setPlainText(): that would clear the undo history.
  QTextCursor c(editor_->document());
  c.beginEditBlock();
  c.select(QTextCursor::Document);
  c.insertText(QString::fromStdString(generated_));
  c.endEditBlock();
}

} // namespace adarpg::widgets
