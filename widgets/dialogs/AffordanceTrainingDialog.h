#pragma once
/// Tools > Train affordance model: the options of `adarpg affordance train`, a progress bar,
/// a live Qt Charts plot of the loss (every reported step and each epoch's mean) and Start /
/// Cancel. Training runs in an AffordanceTrainingJob, so the window stays responsive; the
/// dialog is not modal and may be closed while training goes on.
#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace adarpg::widgets {

class AffordanceTrainingJob;
class LossChart;
struct TrainingRequest;

class AffordanceTrainingDialog : public QDialog {
  Q_OBJECT
public:
  explicit AffordanceTrainingDialog(QWidget* parent = nullptr);
  ~AffordanceTrainingDialog() override;

  AffordanceTrainingJob* job() const { return job_; }
  LossChart* chart() const { return chart_; }
  /// The request the fields describe.
  TrainingRequest request() const;
  /// Fills the fields from `request` (tests, and the settings of the last run).
  void setRequest(const TrainingRequest& request);
  QString statusText() const;

public Q_SLOTS:
  void startTraining();
  void cancelTraining();

Q_SIGNALS:
  /// A failure, for the log panel.
  void errorOccurred(const QString& stage, const QString& message);
  /// Weights were written (a line for the log panel).
  void trained(const QString& weightsFile);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  void setStatus(const QString& text);
  void updateButtons();

  AffordanceTrainingJob* job_ = nullptr;
  LossChart* chart_ = nullptr;
  QLineEdit* weights_ = nullptr;
  QLineEdit* data_ = nullptr;
  QSpinBox* views_ = nullptr;
  QSpinBox* epochs_ = nullptr;
  QSpinBox* batch_ = nullptr;
  QSpinBox* points_ = nullptr;
  QDoubleSpinBox* lr_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QSpinBox* threads_ = nullptr;
  QCheckBox* wholeObject_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* browseWeights_ = nullptr;
  QPushButton* browseData_ = nullptr;
  QFormLayout* form_ = nullptr;
  QString statusRaw_;
};

} // namespace adarpg::widgets
