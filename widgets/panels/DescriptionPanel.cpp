#include "widgets/panels/DescriptionPanel.h"

#include <QEvent>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace adarpg::widgets {

DescriptionPanel::DescriptionPanel(QWidget* parent) : QWidget(parent) {
  edit_ = new QPlainTextEdit(this);
  edit_->setObjectName(QStringLiteral("descriptionEdit"));
  prompt_ = new QLabel(this);
  prompt_->setObjectName(QStringLiteral("groundingPromptLabel"));
  prompt_->setWordWrap(true);
  prompt_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  apply_ = new QPushButton(this);
  apply_->setObjectName(QStringLiteral("applyDescriptionButton"));
  apply_->setEnabled(false);
  connect(apply_, &QPushButton::clicked, this, [this] { Q_EMIT applyRequested(edit_->toPlainText()); });

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(edit_, 1);
  layout->addWidget(prompt_);
  layout->addWidget(apply_, 0, Qt::AlignRight);
  retranslate();
}

void DescriptionPanel::retranslate() {
  edit_->setPlaceholderText(tr("The reasoner's description of the part to act on appears here after "
                               "the describe stage. Edit it and apply to ground another part."));
  apply_->setText(tr("Apply and re-ground"));
  apply_->setToolTip(tr("Use this text as the grounding prompt; the next step grounds it again"));
  showPrompt();
}

void DescriptionPanel::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

void DescriptionPanel::showPrompt() {
  if (grounded_)
    prompt_->setText(tr("Grounded as \"%1\" (score %2).")
                         .arg(QString::fromStdString(grounded_->first))
                         .arg(grounded_->second, 0, 'f', 2));
  else
    prompt_->setText(prompted_ ? tr("Nothing grounded yet for this prompt.") : QString());
}

void DescriptionPanel::showRecord(const EpisodeRecord& r) {
  if (r.description.text != shown_) {
    shown_ = r.description.text;
    edit_->setPlainText(QString::fromStdString(shown_));
  }
  prompted_ = !r.groundingPrompt.empty();
  grounded_.reset();
  if (!r.boxes.empty()) grounded_.emplace(r.boxes.front().phrase, r.boxes.front().score);
  showPrompt();
}

void DescriptionPanel::setApplyEnabled(bool enabled) { apply_->setEnabled(enabled); }

QString DescriptionPanel::text() const { return edit_->toPlainText(); }

} // namespace adarpg::widgets
