#include "widgets/panels/BenchmarkPanel.h"
#include "core/common/FileRead.h"

#include "core/common/Error.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFontDatabase>
#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QValueAxis>
#include <QVBoxLayout>

#include <exception>

namespace adarpg::widgets {

BenchmarkPanel::BenchmarkPanel(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("benchmarkPanel"));
  origin_ = new QLabel(this);
  origin_->setObjectName(QStringLiteral("benchmarkOrigin"));
  origin_->setWordWrap(true);
  configuration_ = new QLabel(this);
  configuration_->setObjectName(QStringLiteral("benchmarkConfiguration"));
  configuration_->setWordWrap(true);
  configuration_->setTextInteractionFlags(Qt::TextSelectableByMouse); // hashes are copied into notes
  configuration_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  table_ = new QTableWidget(0, 7, this);
  table_->setObjectName(QStringLiteral("benchmarkTable"));
  table_->setHorizontalHeaderLabels({tr("Task"), tr("Episodes"), tr("Successes"), tr("Success rate"),
                                     tr("Std over repeats"), tr("Median wall (s)"), tr("Failures")});
  table_->verticalHeader()->hide();
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->horizontalHeader()->setStretchLastSection(true);

  chart_ = new QChart;
  chart_->setTitle(tr("Success rate per task"));
  chart_->legend()->hide();
  auto* view = new QChartView(chart_, this);
  view->setObjectName(QStringLiteral("benchmarkChart"));
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(220);

  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(view);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(origin_);
  layout->addWidget(configuration_);
  layout->addWidget(split, 1);
}

void BenchmarkPanel::showResult(const BenchResult& r, const QString& origin) {
  const auto summary = summarize(r);
  origin_->setText(tr("%1: %2 episodes per task, %3 workers, %4 s wall, variant %5")
                       .arg(origin)
                       .arg(r.settings.episodes)
                       .arg(r.workers)
                       .arg(r.wallS, 0, 'f', 1)
                       .arg(QString::fromStdString(r.settings.variant)));
  // Everything the result says it ran with, in full: the backend of every stage as the
  // workers reported it, the prompt, policy and weights hashes, a policy file's hash.
  QStringList config;
  for (const auto& [key, value] : r.backends)
    config << QStringLiteral("%1: %2").arg(QString::fromStdString(key), QString::fromStdString(value));
  if (!r.settings.policyFileSha256.empty())
    config << QStringLiteral("policy_file_sha256: %1").arg(QString::fromStdString(r.settings.policyFileSha256));
  configuration_->setText(config.isEmpty() ? tr("The result names no configuration.") : config.join(QLatin1Char('\n')));
  table_->setRowCount(0);
  chart_->removeAllSeries();
  for (QAbstractAxis* a : chart_->axes()) {
    chart_->removeAxis(a);
    delete a;
  }
  auto* series = new QBarSeries;
  rates_ = new QBarSet(tr("success rate"));
  QStringList tasks;
  for (const auto& [task, s] : summary) {
    const int row = table_->rowCount();
    table_->insertRow(row);
    QStringList failures;
    for (const auto& [reason, n] : s.failures)
      failures << QStringLiteral("%1 × %2").arg(n).arg(QString::fromStdString(reason));
    const QStringList cells = {QString::fromStdString(task),
                               QString::number(s.episodes),
                               QString::number(s.successes),
                               QString::number(s.rate, 'f', 3),
                               QString::number(s.std, 'f', 3),
                               QString::number(s.medianWallS, 'f', 1),
                               failures.isEmpty() ? QStringLiteral("-") : failures.join(QStringLiteral("; "))};
    for (int c = 0; c < cells.size(); ++c) table_->setItem(row, c, new QTableWidgetItem(cells[c]));
    tasks << QString::fromStdString(task);
    *rates_ << s.rate;
  }
  table_->resizeColumnsToContents();
  series->append(rates_);
  chart_->addSeries(series);
  auto* x = new QBarCategoryAxis;
  x->append(tasks);
  auto* y = new QValueAxis;
  y->setRange(0, 1); // a rate: the same scale for every result, so two runs compare by eye
  y->setTitleText(tr("success rate"));
  chart_->addAxis(x, Qt::AlignBottom);
  chart_->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
}

bool BenchmarkPanel::load(const QString& path, QString* error) {
  std::string text;
  try {
    text = readRegularFile(path.toStdString(), kMaxJsonFileBytes, "a benchmark result", "bench");
  } catch (const std::exception& e) { // "cannot read PATH: why"
    const std::string prefix = "cannot read " + path.toStdString() + ": ", what = e.what();
    if (error)
      *error = tr("cannot read %1: %2")
                   .arg(path, QString::fromStdString(what.substr(what.rfind(prefix, 0) == 0 ? prefix.size() : 0)));
    return false;
  }
  try {
    const BenchResult r = benchResultFromJson(text, path.toStdString());
    showResult(r, path);
    return true;
  } catch (const std::exception& e) {
    if (error) *error = QString::fromUtf8(e.what());
    return false;
  }
}

QString BenchmarkPanel::configurationText() const { return configuration_->text(); }

QList<double> BenchmarkPanel::barValues() const {
  QList<double> v;
  for (int i = 0; rates_ && i < rates_->count(); ++i) v << rates_->at(i);
  return v;
}

} // namespace adarpg::widgets
