#include "widgets/dialogs/AffordanceTrainingDialog.h"

#include "widgets/session/AffordanceTrainingJob.h"
#include "widgets/panels/LossChart.h"
#include "widgets/session/SettingsKeys.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace adarpg::widgets {
namespace {

QSpinBox* spin(QWidget* parent, int lo, int hi, int value, const char* name) {
  auto* s = new QSpinBox(parent);
  s->setRange(lo, hi);
  s->setValue(value);
  s->setObjectName(QString::fromLatin1(name));
  return s;
}

QString defaultWeightsFile() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + QStringLiteral("/part_affordance.pt");
}

} // namespace

AffordanceTrainingDialog::AffordanceTrainingDialog(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("affordanceTrainingDialog"));
  setModal(false);
  job_ = new AffordanceTrainingJob(this);

  weights_ = new QLineEdit(this);
  weights_->setObjectName(QStringLiteral("trainingWeightsFile"));
  data_ = new QLineEdit(this);
  data_->setObjectName(QStringLiteral("trainingDataDir"));
  browseWeights_ = new QPushButton(this);
  browseData_ = new QPushButton(this);
  const TrainingRequest defaults;
  views_ = spin(this, 0, 64, defaults.views, "trainingViews");
  epochs_ = spin(this, 1, 1000, defaults.epochs, "trainingEpochs");
  batch_ = spin(this, 1, 512, defaults.batch, "trainingBatch");
  points_ = spin(this, 1024, 65536, defaults.points, "trainingPoints");
  seed_ = spin(this, 0, 1 << 30, int(defaults.seed), "trainingSeed");
  threads_ = spin(this, 1, 256, defaults.threads, "trainingThreads");
  lr_ = new QDoubleSpinBox(this);
  lr_->setObjectName(QStringLiteral("trainingLearningRate"));
  lr_->setDecimals(5);
  lr_->setRange(1e-5, 1.0);
  lr_->setSingleStep(1e-4);
  lr_->setValue(defaults.learningRate);
  wholeObject_ = new QCheckBox(this);
  wholeObject_->setObjectName(QStringLiteral("trainingWholeObject"));

  auto row = [this](QLineEdit* edit, QPushButton* browse) {
    auto* w = new QWidget(this);
    auto* h = new QHBoxLayout(w);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(edit, 1);
    h->addWidget(browse);
    return w;
  };
  form_ = new QFormLayout;
  form_->addRow(QString(), row(weights_, browseWeights_));
  form_->addRow(QString(), row(data_, browseData_));
  form_->addRow(QString(), views_);
  form_->addRow(QString(), wholeObject_);
  form_->addRow(QString(), epochs_);
  form_->addRow(QString(), batch_);
  form_->addRow(QString(), points_);
  form_->addRow(QString(), lr_);
  form_->addRow(QString(), seed_);
  form_->addRow(QString(), threads_);

  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("trainingProgress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("trainingStatus"));
  status_->setWordWrap(true);
  chart_ = new LossChart(this);
  chart_->setMinimumHeight(220);

  auto* buttons = new QDialogButtonBox(this);
  start_ = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
  start_->setObjectName(QStringLiteral("trainingStart"));
  cancel_ = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
  cancel_->setObjectName(QStringLiteral("trainingCancel"));
  auto* close = buttons->addButton(QDialogButtonBox::Close);
  connect(close, &QPushButton::clicked, this, &QDialog::hide); // training goes on while hidden
  connect(start_, &QPushButton::clicked, this, &AffordanceTrainingDialog::startTraining);
  connect(cancel_, &QPushButton::clicked, this, &AffordanceTrainingDialog::cancelTraining);
  connect(browseWeights_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Weights file"), weights_->text(),
                                                   tr("Weights (*.pt);;All files (*)"));
    if (!f.isEmpty()) weights_->setText(f);
  });
  connect(browseData_, &QPushButton::clicked, this, [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Part set folder"), data_->text());
    if (!d.isEmpty()) data_->setText(d);
  });

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(chart_, 1);
  layout->addWidget(buttons);
  resize(620, 720);

  connect(job_, &AffordanceTrainingJob::phaseChanged, this, [this](const QString& t) { setStatus(t); });
  connect(job_, &AffordanceTrainingJob::dataReady, this, [this](int samples, int total) {
    progress_->setRange(0, total);
    progress_->setValue(0);
    chart_->clear(total);
    setStatus(tr("training on %1 clouds, %2 steps").arg(samples).arg(total));
  });
  connect(job_, &AffordanceTrainingJob::stepReported, this, [this](int step, int total, double loss) {
    progress_->setValue(step);
    chart_->addStep(step, loss);
    setStatus(tr("step %1 of %2, loss %3").arg(step).arg(total).arg(loss, 0, 'f', 4));
  });
  connect(job_, &AffordanceTrainingJob::epochFinished, this, [this](int epoch, int epochs, double mean) {
    chart_->addEpoch(progress_->value(), mean);
    setStatus(tr("epoch %1 of %2 done, mean loss %3").arg(epoch).arg(epochs).arg(mean, 0, 'f', 4));
  });
  connect(job_, &AffordanceTrainingJob::finished, this, [this](const QString& file, double seconds) {
    progress_->setValue(progress_->maximum());
    setStatus(tr("trained in %1 s; weights written to %2").arg(seconds, 0, 'f', 0).arg(file));
    Q_EMIT trained(file);
  });
  connect(job_, &AffordanceTrainingJob::cancelled, this,
          [this] { setStatus(tr("cancelled; the weights file was left as it was")); });
  connect(job_, &AffordanceTrainingJob::failed, this, [this](const QString& message) {
    setStatus(tr("failed: %1").arg(message));
    Q_EMIT errorOccurred(QStringLiteral("train"), message);
  });
  connect(job_, &AffordanceTrainingJob::runningChanged, this, &AffordanceTrainingDialog::updateButtons);

  const QSettings s;
  weights_->setText(s.value(settings::kTrainingWeightsFile, defaultWeightsFile()).toString());
  data_->setText(s.value(settings::kTrainingDataDir).toString());
  retranslate();
  updateButtons();
  setStatus(tr("not started"));
}

AffordanceTrainingDialog::~AffordanceTrainingDialog() = default;

TrainingRequest AffordanceTrainingDialog::request() const {
  TrainingRequest r;
  r.weightsFile = weights_->text().trimmed();
  r.dataDir = data_->text().trimmed();
  r.views = views_->value();
  r.wholeObject = wholeObject_->isChecked();
  r.epochs = epochs_->value();
  r.batch = batch_->value();
  r.points = points_->value();
  r.learningRate = lr_->value();
  r.seed = quint64(seed_->value());
  r.threads = threads_->value();
  return r;
}

void AffordanceTrainingDialog::setRequest(const TrainingRequest& r) {
  weights_->setText(r.weightsFile);
  data_->setText(r.dataDir);
  views_->setValue(r.views);
  wholeObject_->setChecked(r.wholeObject);
  epochs_->setValue(r.epochs);
  batch_->setValue(r.batch);
  points_->setValue(r.points);
  lr_->setValue(r.learningRate);
  seed_->setValue(int(r.seed));
  threads_->setValue(r.threads);
}

void AffordanceTrainingDialog::startTraining() {
  const TrainingRequest r = request();
  QSettings s;
  s.setValue(settings::kTrainingWeightsFile, r.weightsFile);
  s.setValue(settings::kTrainingDataDir, r.dataDir);
  progress_->setRange(0, 0); // busy until the data set is ready
  chart_->clear(1);
  if (!job_->start(r)) progress_->setRange(0, 1);
}

void AffordanceTrainingDialog::cancelTraining() {
  if (!job_->running()) return;
  job_->cancel();
  setStatus(tr("cancelling at the trainer's next report…"));
}

void AffordanceTrainingDialog::updateButtons() {
  const bool running = job_->running();
  start_->setEnabled(!running);
  cancel_->setEnabled(running);
  for (QWidget* w : std::initializer_list<QWidget*>{weights_, data_, browseWeights_, browseData_, views_, wholeObject_,
                                                    epochs_, batch_, points_, lr_, seed_, threads_})
    w->setEnabled(!running);
  if (!running && progress_->maximum() == 0) progress_->setRange(0, 1);
}

void AffordanceTrainingDialog::setStatus(const QString& text) {
  statusRaw_ = text;
  status_->setText(text);
}

QString AffordanceTrainingDialog::statusText() const { return statusRaw_; }

void AffordanceTrainingDialog::retranslate() {
  setWindowTitle(tr("Train affordance model"));
  const QString labels[] = {
      tr("Weights file"), tr("Part set folder"), tr("Views per part"),   tr("Whole-object baseline"),
      tr("Epochs"),       tr("Batch"),           tr("Points per cloud"), tr("Learning rate"),
      tr("Seed"),         tr("Threads")};
  for (int i = 0; i < form_->rowCount(); ++i)
    if (auto* item = form_->itemAt(i, QFormLayout::LabelRole))
      if (auto* label = qobject_cast<QLabel*>(item->widget())) label->setText(labels[i]);
  data_->setPlaceholderText(tr("empty: generate the part set (as 'adarpg affordance generate')"));
  weights_->setToolTip(tr("Replaced only when training finishes; a cancelled run leaves it as it was."));
  wholeObject_->setText(tr("train on parts on their object bodies"));
  browseWeights_->setText(tr("Browse…"));
  browseData_->setText(tr("Browse…"));
  start_->setText(tr("&Start"));
  cancel_->setText(tr("&Cancel training"));
}

void AffordanceTrainingDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

} // namespace adarpg::widgets
