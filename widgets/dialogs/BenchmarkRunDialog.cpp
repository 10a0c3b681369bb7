#include "widgets/dialogs/BenchmarkRunDialog.h"

#include "widgets/panels/BenchmarkPanel.h"
#include "widgets/session/BenchmarkRunJob.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFormLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QThread>
#include <QVBoxLayout>

#include <algorithm>

namespace adarpg::widgets {

BenchmarkRunDialog::BenchmarkRunDialog(const QStringList& tasks, QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("benchmarkRunDialog"));
  setModal(false);
  job_ = new BenchmarkRunJob(this);

  tasks_ = new QListWidget(this);
  tasks_->setObjectName(QStringLiteral("benchmarkTasks"));
  for (const QString& t : tasks) {
    auto* item = new QListWidgetItem(t, tasks_);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(Qt::Checked);
  }
  tasks_->setMaximumHeight(110);
  episodes_ = new QSpinBox(this);
  episodes_->setObjectName(QStringLiteral("benchmarkEpisodes"));
  episodes_->setRange(1, 10000);
  episodes_->setValue(10);
  workers_ = new QSpinBox(this);
  workers_->setObjectName(QStringLiteral("benchmarkWorkers"));
  workers_->setRange(1, 256);
  workers_->setValue(std::max(1, QThread::idealThreadCount()));
  variant_ = new QComboBox(this);
  variant_->setObjectName(QStringLiteral("benchmarkVariant"));
  variant_->addItems({QStringLiteral("full"), QStringLiteral("no-prompt"), QStringLiteral("no-affordance")});
  grounder_ = new QComboBox(this);
  grounder_->setObjectName(QStringLiteral("benchmarkGrounder"));
  grounder_->addItems(
      {QStringLiteral("embedded"), QStringLiteral("oracle"), QStringLiteral("torchscript"), QStringLiteral("http")});
  timeout_ = new QDoubleSpinBox(this);
  timeout_->setObjectName(QStringLiteral("benchmarkTimeout"));
  timeout_->setRange(1, 86400);
  timeout_->setDecimals(0);
  timeout_->setValue(300);

  form_ = new QFormLayout;
  form_->addRow(QString(), tasks_);
  form_->addRow(QString(), episodes_);
  form_->addRow(QString(), workers_);
  form_->addRow(QString(), variant_);
  form_->addRow(QString(), grounder_);
  form_->addRow(QString(), timeout_);

  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("benchmarkProgress"));
  progress_->setRange(0, 1);
  progress_->setValue(0);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("benchmarkStatus"));
  status_->setWordWrap(true);
  panel_ = new BenchmarkPanel(this);

  auto* buttons = new QDialogButtonBox(this);
  start_ = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
  start_->setObjectName(QStringLiteral("benchmarkStart"));
  cancel_ = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
  cancel_->setObjectName(QStringLiteral("benchmarkCancel"));
  save_ = buttons->addButton(QString(), QDialogButtonBox::ActionRole);
  save_->setObjectName(QStringLiteral("benchmarkSave"));
  auto* close = buttons->addButton(QDialogButtonBox::Close);
  connect(close, &QPushButton::clicked, this, &QDialog::hide); // the run goes on while hidden
  connect(start_, &QPushButton::clicked, this, &BenchmarkRunDialog::startRun);
  connect(cancel_, &QPushButton::clicked, this, &BenchmarkRunDialog::cancelRun);
  connect(save_, &QPushButton::clicked, this, [this] {
    const QString f = QFileDialog::getSaveFileName(this, tr("Save benchmark result"), QStringLiteral("bench.json"),
                                                   tr("Benchmark results (*.json);;All files (*)"));
    if (!f.isEmpty()) saveResult(f);
  });

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form_);
  layout->addWidget(progress_);
  layout->addWidget(status_);
  layout->addWidget(panel_, 1);
  layout->addWidget(buttons);
  resize(760, 820);

  connect(job_, &BenchmarkRunJob::episodeFinished, this, [this](const BenchOutcome& e, int done, int total) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    setStatus(tr("%1 of %2 episodes done; last: %3 seed %4, %5")
                  .arg(done)
                  .arg(total)
                  .arg(QString::fromStdString(e.task))
                  .arg(e.seed)
                  .arg(e.success ? tr("success") : tr("failed: %1").arg(QString::fromStdString(e.reason))));
    showProgress();
  });
  connect(job_, &BenchmarkRunJob::finished, this, [this] {
    progress_->setValue(progress_->maximum());
    showProgress();
    const QString text = tr("finished: %1 episodes in %2 s").arg(job_->total()).arg(job_->result().wallS, 0, 'f', 1);
    setStatus(text);
    Q_EMIT message(QStringLiteral("benchmark"), text);
  });
  connect(job_, &BenchmarkRunJob::cancelled, this, [this] {
    showProgress();
    const QString text = tr("cancelled: the workers were stopped; the table is partial, %1 of %2 episodes")
                             .arg(job_->result().outcomes.size())
                             .arg(job_->total());
    setStatus(text);
    Q_EMIT message(QStringLiteral("benchmark"), text);
  });
  connect(job_, &BenchmarkRunJob::failed, this, [this](const QString& m) {
    setStatus(tr("failed: %1").arg(m));
    Q_EMIT errorOccurred(QStringLiteral("benchmark"), m);
  });
  connect(job_, &BenchmarkRunJob::runningChanged, this, &BenchmarkRunDialog::updateButtons);

  retranslate();
  updateButtons();
  setStatus(tr("not started"));
}

BenchmarkRunDialog::~BenchmarkRunDialog() = default;

BenchmarkRequest BenchmarkRunDialog::request() const {
  BenchmarkRequest r;
  for (int i = 0; i < tasks_->count(); ++i)
    if (tasks_->item(i)->checkState() == Qt::Checked) r.settings.tasks.push_back(tasks_->item(i)->text().toStdString());
  r.settings.episodes = episodes_->value();
  r.settings.variant = variant_->currentText().toStdString();
  r.settings.grounder = grounder_->currentText().toStdString();
  r.settings.timeoutS = timeout_->value();
  r.workers = workers_->value();
  return r;
}

void BenchmarkRunDialog::setRequest(const BenchmarkRequest& r) {
  const auto& want = r.settings.tasks;
  for (int i = 0; i < tasks_->count(); ++i) {
    const bool on = std::find(want.begin(), want.end(), tasks_->item(i)->text().toStdString()) != want.end();
    tasks_->item(i)->setCheckState(on ? Qt::Checked : Qt::Unchecked);
  }
  episodes_->setValue(r.settings.episodes);
  variant_->setCurrentText(QString::fromStdString(r.settings.variant));
  grounder_->setCurrentText(QString::fromStdString(r.settings.grounder));
  timeout_->setValue(r.settings.timeoutS);
  workers_->setValue(r.workers);
}

void BenchmarkRunDialog::startRun() {
  const BenchmarkRequest r = request();
  if (r.settings.tasks.empty()) {
    setStatus(tr("failed: no task is checked"));
    Q_EMIT errorOccurred(QStringLiteral("benchmark"), tr("no task is checked"));
    return;
  }
  if (!job_->start(r)) return; // failed() has said why
  progress_->setRange(0, job_->total());
  progress_->setValue(0);
  setStatus(tr("running %1 episodes on %2 workers…").arg(job_->total()).arg(r.workers));
  showProgress();
}

void BenchmarkRunDialog::cancelRun() {
  if (!job_->running()) return;
  job_->cancel();
  setStatus(tr("cancelling: stopping the workers…"));
}

void BenchmarkRunDialog::showProgress() {
  const BenchResult& r = job_->result();
  const int done = int(r.outcomes.size());
  QString origin;
  if (job_->running())
    origin = tr("running (%1 of %2 episodes)").arg(done).arg(job_->total());
  else if (job_->partial())
    origin = tr("partial result, cancelled (%1 of %2 episodes)").arg(done).arg(job_->total());
  else
    origin = tr("finished (%1 episodes)").arg(done);
  panel_->showResult(r, origin);
}

bool BenchmarkRunDialog::saveResult(const QString& path) {
  QSaveFile f(path);
  const QByteArray bytes = QByteArray::fromStdString(benchResultJson(job_->result(), 2) + "\n");
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    Q_EMIT errorOccurred(QStringLiteral("benchmark"), tr("cannot write %1: %2").arg(path, f.errorString()));
    return false;
  }
  Q_EMIT message(QStringLiteral("benchmark"), job_->partial() ? tr("partial result (%1 of %2 episodes) saved to %3")
                                                                    .arg(job_->result().outcomes.size())
                                                                    .arg(job_->total())
                                                                    .arg(path)
                                                              : tr("result saved to %1").arg(path));
  return true;
}

void BenchmarkRunDialog::updateButtons() {
  const bool running = job_->running();
  start_->setEnabled(!running);
  cancel_->setEnabled(running);
  save_->setEnabled(!running && !job_->result().outcomes.empty());
  for (QWidget* w : std::initializer_list<QWidget*>{tasks_, episodes_, workers_, variant_, grounder_, timeout_})
    w->setEnabled(!running);
}

void BenchmarkRunDialog::setStatus(const QString& text) {
  statusRaw_ = text;
  status_->setText(text);
}

QString BenchmarkRunDialog::statusText() const { return statusRaw_; }

void BenchmarkRunDialog::retranslate() {
  setWindowTitle(tr("Run benchmark"));
  const QString labels[] = {tr("Tasks"),   tr("Episodes per task"), tr("Workers"),
                            tr("Variant"), tr("Grounder"),          tr("Timeout per episode (s)")};
  for (int i = 0; i < form_->rowCount(); ++i)
    if (auto* item = form_->itemAt(i, QFormLayout::LabelRole))
      if (auto* label = qobject_cast<QLabel*>(item->widget())) label->setText(labels[i]);
  workers_->setToolTip(tr("Episode processes at a time (adarpg bench --workers)"));
  start_->setText(tr("&Run"));
  cancel_->setText(tr("&Cancel"));
  save_->setText(tr("&Save result…"));
}

void BenchmarkRunDialog::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QDialog::changeEvent(event);
}

} // namespace adarpg::widgets
