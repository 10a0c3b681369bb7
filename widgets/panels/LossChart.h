#pragma once
/// A live plot of a training's loss (Qt Charts): the loss of every reported optimiser step,
/// and each epoch's mean drawn at the epoch's last step. Axes follow the data.
#include <QWidget>

class QChart;
class QLineSeries;
class QValueAxis;

namespace adarpg::widgets {

class LossChart : public QWidget {
  Q_OBJECT
public:
  explicit LossChart(QWidget* parent = nullptr);

  void clear(int totalSteps);
  void addStep(int step, double loss);
  void addEpoch(int step, double meanLoss);
  int stepPoints() const;
  int epochPoints() const;

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  void grow(double loss);

  QChart* chart_ = nullptr;
  QLineSeries* steps_ = nullptr;
  QLineSeries* epochs_ = nullptr;
  QValueAxis* x_ = nullptr;
  QValueAxis* y_ = nullptr;
  double maxLoss_ = 0;
};

} // namespace adarpg::widgets
