#include "widgets/panels/LossChart.h"

#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QLineSeries>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace adarpg::widgets {

LossChart::LossChart(QWidget* parent) : QWidget(parent) {
  setObjectName(QStringLiteral("lossChart"));
  chart_ = new QChart;
  chart_->legend()->setAlignment(Qt::AlignBottom);
  steps_ = new QLineSeries;
  epochs_ = new QLineSeries;
  epochs_->setPointsVisible(true);
  QPen light(QColor(120, 160, 220));
  light.setWidthF(1.0);
  steps_->setPen(light);
  QPen dark(QColor(20, 60, 140));
  dark.setWidthF(2.5);
  epochs_->setPen(dark);
  chart_->addSeries(steps_);
  chart_->addSeries(epochs_);
  x_ = new QValueAxis;
  y_ = new QValueAxis;
  x_->setLabelFormat(QStringLiteral("%d"));
  chart_->addAxis(x_, Qt::AlignBottom);
  chart_->addAxis(y_, Qt::AlignLeft);
  for (QLineSeries* s : {steps_, epochs_}) {
    s->attachAxis(x_);
    s->attachAxis(y_);
  }
  auto* view = new QChartView(chart_, this);
  view->setRenderHint(QPainter::Antialiasing);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view);
  clear(1);
  retranslate();
}

void LossChart::retranslate() {
  steps_->setName(tr("step loss"));
  epochs_->setName(tr("epoch mean"));
  x_->setTitleText(tr("optimiser step"));
  y_->setTitleText(tr("BCE loss"));
}

void LossChart::clear(int totalSteps) {
  steps_->clear();
  epochs_->clear();
  maxLoss_ = 0;
  x_->setRange(0, std::max(1, totalSteps));
  y_->setRange(0, 1);
}

void LossChart::grow(double loss) {
  if (!std::isfinite(loss) || loss <= maxLoss_) return;
  maxLoss_ = loss;
  y_->setRange(0, maxLoss_ * 1.1);
}

void LossChart::addStep(int step, double loss) {
  steps_->append(step, loss);
  grow(loss);
}

void LossChart::addEpoch(int step, double meanLoss) {
  epochs_->append(step, meanLoss);
  grow(meanLoss);
}

int LossChart::stepPoints() const { return steps_->count(); }
int LossChart::epochPoints() const { return epochs_->count(); }

void LossChart::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) retranslate();
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
