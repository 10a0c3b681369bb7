#include "widgets/dialogs/AffordanceComparisonDialog.h"

#include "widgets/session/AffordanceComparisonJob.h"
#include "widgets/session/SettingsKeys.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QTableWidget>
#include <QVBoxLayout>

namespace adarpg::widgets {

AffordanceComparisonDialog::AffordanceComparisonDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("affordanceComparisonDialog"));
  setWindowTitle(tr("Compare affordance weights"));
  setModal(false);
  job_ = new AffordanceComparisonJob(this);
  current_ = new QLineEdit(this);
  current_->setObjectName(QStringLiteral("comparisonCurrent"));
  current_->setPlaceholderText(tr("the embedded weights"));
  retrained_ = new QLineEdit(this);
  retrained_->setObjectName(QStringLiteral("comparisonRetrained"));
  heldOut_ = new QLineEdit(this);
  heldOut_->setObjectName(QStringLiteral("comparisonHeldOut"));
  heldOut_->setPlaceholderText(tr("a part set not trained on"));
  heldOut_->setText(QSettings().value(settings::kComparisonHeldOutDir).toString());
  auto* browse = new QPushButton(tr("Browse…"), this);
  auto* heldOutRow = new QHBoxLayout;
  heldOutRow->addWidget(heldOut_, 1);
  heldOutRow->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Weights in use"), current_);
  form->addRow(tr("Retrained weights"), retrained_);
  form->addRow(tr("Held-out parts"), heldOutRow);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel(tr("not compared yet"), this);
  status_->setObjectName(QStringLiteral("comparisonStatus"));
  status_->setWordWrap(true);
  table_ = new QTableWidget(0, 5, this);
  table_->setObjectName(QStringLiteral("comparisonTable"));
  table_->setHorizontalHeaderLabels({tr("Category"), tr("Parts"), tr("F1 in use"), tr("F1 retrained"), tr("Change")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);

  auto* buttons = new QDialogButtonBox(this);
  compare_ = buttons->addButton(tr("Co&mpare"), QDialogButtonBox::ActionRole);
  compare_->setObjectName(QStringLiteral("comparisonStart"));
  cancel_ = buttons->addButton(tr("&Cancel comparison"), QDialogButtonBox::ActionRole);
  cancel_->setObjectName(QStringLiteral("comparisonCancel"));
  use_ = buttons->addButton(tr("&Use for next episode"), QDialogButtonBox::ActionRole);
  use_->setObjectName(QStringLiteral("comparisonUse"));
  use_->setToolTip(tr("Make the retrained weights the part affordance weights of the episodes started from now on"));
  auto* close = buttons->addButton(QDialogButtonBox::Close);
  connect(close, &QPushButton::clicked, this, &QDialog::hide);
  connect(compare_, &QPushButton::clicked, this, &AffordanceComparisonDialog::compare);
  connect(cancel_, &QPushButton::clicked, this, &AffordanceComparisonDialog::cancelComparison);
  connect(use_, &QPushButton::clicked, this, &AffordanceComparisonDialog::useRetrained);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Held-out part set"), heldOut_->text());
    if (!d.isEmpty()) heldOut_->setText(d);
  });
  for (QLineEdit* e : {current_, retrained_, heldOut_})
    connect(e, &QLineEdit::textChanged, this, [this] {
      compared_ = false; // the table no longer says what the fields name
      updateButtons();
    });

  connect(job_, &AffordanceComparisonJob::progress, this, [this](int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    status_->setText(tr("scoring %1 of %2").arg(done).arg(total));
  });
  connect(job_, &AffordanceComparisonJob::finished, this, &AffordanceComparisonDialog::showResult);
  connect(job_, &AffordanceComparisonJob::cancelled, this, [this] { status_->setText(tr("cancelled")); });
  connect(job_, &AffordanceComparisonJob::failed, this,
          [this](const QString& m) { status_->setText(tr("failed: %1").arg(m)); });
  connect(job_, &AffordanceComparisonJob::runningChanged, this, &AffordanceComparisonDialog::updateButtons);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(table_, 1);
  layout->addWidget(buttons);
  resize(640, 480);
  updateButtons();
}

AffordanceComparisonDialog::~AffordanceComparisonDialog() = default;

void AffordanceComparisonDialog::setWeights(const QString& current, const QString& retrained) {
  current_->setText(current);
  retrained_->setText(retrained);
}

void AffordanceComparisonDialog::setHeldOutDir(const QString& dir) { heldOut_->setText(dir); }
QString AffordanceComparisonDialog::heldOutDir() const { return heldOut_->text().trimmed(); }
QString AffordanceComparisonDialog::statusText() const { return status_->text(); }

void AffordanceComparisonDialog::compare() {
  if (!heldOutDir().isEmpty()) QSettings().setValue(settings::kComparisonHeldOutDir, heldOutDir());
  table_->setRowCount(0);
  compared_ = false;
  progress_->setRange(0, 0); // busy until the set is read
  if (job_->start(current_->text().trimmed(), retrained_->text().trimmed(), heldOutDir()))
    status_->setText(tr("reading %1").arg(heldOutDir()));
  else
    progress_->setRange(0, 1);
}

void AffordanceComparisonDialog::cancelComparison() {
  if (job_->running()) job_->cancel();
}

void AffordanceComparisonDialog::showResult() {
  const ComparisonResult& r = job_->result();
  table_->setRowCount(int(r.rows.size()));
  for (int i = 0; i < r.rows.size(); ++i) {
    const ComparisonRow& row = r.rows[i];
    const QString cells[5] = {row.category, QString::number(row.parts), QString::number(row.current, 'f', 3),
                              QString::number(row.retrained, 'f', 3),
                              QString::asprintf("%+.3f", row.retrained - row.current)};
    for (int c = 0; c < 5; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c > 0) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (c == 4 && row.retrained != row.current)
        item->setForeground(row.retrained > row.current ? QColor(40, 150, 60) : QColor(200, 60, 60));
      table_->setItem(i, c, item);
    }
  }
  const ComparisonRow& all = r.rows.back();
  status_->setText(tr("%1 held-out parts in %2 s: F1 %3 in use, %4 retrained")
                       .arg(all.parts)
                       .arg(r.seconds, 0, 'f', 1)
                       .arg(all.current, 0, 'f', 3)
                       .arg(all.retrained, 0, 'f', 3));
  progress_->setRange(0, 1);
  progress_->setValue(1);
  compared_ = true;
  updateButtons();
}

void AffordanceComparisonDialog::useRetrained() {
  const QString weights = retrained_->text().trimmed();
  if (weights.isEmpty()) return;
  QSettings().setValue(settings::kAffordanceWeights, weights);
  current_->setText(weights);
  status_->setText(tr("episodes started from now on use %1").arg(weights));
  Q_EMIT useForNextEpisode(weights);
}

void AffordanceComparisonDialog::updateButtons() {
  const bool running = job_->running();
  compare_->setEnabled(!running);
  cancel_->setEnabled(running);
  // Chosen after seeing how they compare, and only weights other than those in use.
  use_->setEnabled(!running && compared_ && retrained_->text().trimmed() != current_->text().trimmed());
  for (QLineEdit* e : {current_, retrained_, heldOut_}) e->setEnabled(!running);
}

} // namespace adarpg::widgets
