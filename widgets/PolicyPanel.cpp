#include "PolicyPanel.h"
#include "PolicyEditor.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTextCursor>
#include <QVBoxLayout>

namespace adarpg::widgets {

PolicyPanel::PolicyPanel(QWidget* parent) : QWidget(parent) {
  editor_ = new PolicyEditor(this);
  origin_ = new QLabel(this);
  origin_->setObjectName(QStringLiteral("policyOriginLabel"));
  apply_ = new QPushButton(tr("Apply code"), this);
  apply_->setObjectName(QStringLiteral("applyCodeButton"));
  apply_->setToolTip(tr("Run this code at the execute stage instead of the generated plan"));
  apply_->setEnabled(false);
  connect(apply_, &QPushButton::clicked, this, [this] { Q_EMIT applyRequested(editor_->toPlainText()); });
  revert_ = new QPushButton(tr("Revert to generated"), this);
  revert_->setObjectName(QStringLiteral("revertCodeButton"));
  revert_->setToolTip(tr("Put the code the reasoner wrote back in the editor (Ctrl+Z undoes it)"));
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
}

void PolicyPanel::showRecord(const EpisodeRecord& r) {
  // An operator's code is not "generated": the last generated code stays the one to revert to.
  if (!r.code.code.empty() && r.codeSource != "operator") generated_ = r.code.code;
  if (r.code.code != shown_) {
    shown_ = r.code.code;
    editor_->setPlainText(QString::fromStdString(shown_));
  }
  updateRevert();
  if (r.code.code.empty()) origin_->clear();
  else if (r.codeSource == "file") origin_->setText(tr("From a policy file"));
  else if (r.codeSource == "operator") origin_->setText(tr("Edited by the operator"));
  else {
    const auto it = r.backends.find("policy");
    origin_->setText(tr("Written by the %1 reasoner")
                         .arg(it == r.backends.end() ? tr("unknown") : QString::fromStdString(it->second)));
  }
  if (r.skillEvents.empty()) editor_->markExecutingLine(0);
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
