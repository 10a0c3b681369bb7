#include "DescriptionPanel.h"

#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace adarpg::widgets {

DescriptionPanel::DescriptionPanel(QWidget* parent) : QWidget(parent) {
  edit_ = new QPlainTextEdit(this);
  edit_->setObjectName(QStringLiteral("descriptionEdit"));
  edit_->setPlaceholderText(tr("The reasoner's description of the part to act on appears here after "
                               "the describe stage. Edit it and apply to ground another part."));
  prompt_ = new QLabel(this);
  prompt_->setObjectName(QStringLiteral("groundingPromptLabel"));
  prompt_->setWordWrap(true);
  prompt_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  apply_ = new QPushButton(tr("Apply and re-ground"), this);
  apply_->setObjectName(QStringLiteral("applyDescriptionButton"));
  apply_->setToolTip(tr("Use this text as the grounding prompt; the next step grounds it again"));
  apply_->setEnabled(false);
  connect(apply_, &QPushButton::clicked, this, [this] { Q_EMIT applyRequested(edit_->toPlainText()); });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(edit_, 1);
  layout->addWidget(prompt_);
  layout->addWidget(apply_, 0, Qt::AlignRight);
}

void DescriptionPanel::showRecord(const EpisodeRecord& r) {
  if (r.description.text != shown_) {
    shown_ = r.description.text;
    edit_->setPlainText(QString::fromStdString(shown_));
  }
  if (r.boxes.empty())
    prompt_->setText(r.groundingPrompt.empty() ? QString() : tr("Nothing grounded yet for this prompt."));
  else
    prompt_->setText(tr("Grounded as \"%1\" (score %2).")
                         .arg(QString::fromStdString(r.boxes.front().phrase))
                         .arg(r.boxes.front().score, 0, 'f', 2));
}

void DescriptionPanel::setApplyEnabled(bool enabled) { apply_->setEnabled(enabled); }

QString DescriptionPanel::text() const { return edit_->toPlainText(); }

} // namespace adarpg::widgets
