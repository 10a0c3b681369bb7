#include "widgets/dialogs/NewEpisodeDialog.h"

#include "widgets/dialogs/ChoiceCombo.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>
#include <QVBoxLayout>

#include <limits>

namespace adarpg::widgets {

NewEpisodeDialog::NewEpisodeDialog(const QStringList& tasks, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("newEpisodeDialog"));
  setWindowTitle(tr("New episode"));
  task_ = choiceCombo(QStringLiteral("newTaskCombo"), tasks, this);
  seed_ = new QSpinBox(this);
  seed_->setObjectName(QStringLiteral("newSeedSpin"));
  seed_->setRange(0, std::numeric_limits<int>::max());
  reasoner_ = choiceCombo(QStringLiteral("newReasonerCombo"), reasonerNames(), this);
  grounder_ = choiceCombo(QStringLiteral("newGrounderCombo"), grounderNames(), this);
  variant_ = choiceCombo(QStringLiteral("newVariantCombo"), variantNames(), this);
  variant_->setToolTip(tr("full and no-prompt score the part with the affordance model; no-affordance grasps "
                          "the part's centre"));

  auto* form = new QFormLayout;
  form->addRow(tr("Task"), task_);
  form->addRow(tr("Seed"), seed_);
  form->addRow(tr("Reasoner"), reasoner_);
  form->addRow(tr("Grounder and segmenter"), grounder_);
  form->addRow(tr("Variant"), variant_);
  auto* note = new QLabel(tr("The backends chosen here become the settings for later episodes; endpoints and "
                             "model files are in Settings."),
                          this);
  note->setWordWrap(true);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(note);
  layout->addWidget(buttons);
}

void NewEpisodeDialog::setValues(const QString& task, quint64 seed, const BackendChoice& c) {
  selectChoice(task_, task.toStdString());
  seed_->setValue(static_cast<int>(std::min<quint64>(seed, quint64(std::numeric_limits<int>::max()))));
  selectChoice(reasoner_, c.reasoner);
  selectChoice(grounder_, c.grounder);
  selectChoice(variant_, toString(c.variant));
}

QString NewEpisodeDialog::task() const { return task_->currentText(); }

quint64 NewEpisodeDialog::seed() const { return static_cast<quint64>(seed_->value()); }

BackendChoice NewEpisodeDialog::choice(BackendChoice base) const {
  base.reasoner = reasoner_->currentText().toStdString();
  base.grounder = grounder_->currentText().toStdString();
  base.variant = parseVariant(variant_->currentText().toStdString()); // the combo lists only valid names
  return base;
}

} // namespace adarpg::widgets
