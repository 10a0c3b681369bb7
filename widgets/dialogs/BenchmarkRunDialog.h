#pragma once
/// Tools > Run benchmark: the options of `adarpg bench` (tasks, episodes, workers, variant,
/// grounder), a progress bar, and the result table and bar chart (BenchmarkPanel), which fill
/// as episodes finish. The run is a BenchmarkRunJob (worker processes driven from a thread of
/// its own), so the window stays responsive; Cancel kills the workers and the episodes that
/// had finished stay shown, labelled as a partial result. Save writes the result as
/// `adarpg bench --out` does, so File > Open benchmark result and `bench merge` read it.
#include <QDialog>
#include <QStringList>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace adarpg::widgets {

class BenchmarkPanel;
class BenchmarkRunJob;
struct BenchmarkRequest;

class BenchmarkRunDialog : public QDialog {
  Q_OBJECT
public:
  /// `tasks`: the task names offered (all checked at first).
  explicit BenchmarkRunDialog(const QStringList& tasks, QWidget* parent = nullptr);
  ~BenchmarkRunDialog() override;

  BenchmarkRunJob* job() const { return job_; }
  BenchmarkPanel* panel() const { return panel_; }
  QProgressBar* progress() const { return progress_; }
  /// The request the fields describe.
  BenchmarkRequest request() const;
  /// Checks exactly `tasks` and sets the other fields (tests, scripted runs).
  void setRequest(const BenchmarkRequest& request);
  QString statusText() const;

public Q_SLOTS:
  void startRun();
  void cancelRun();
  /// Writes the shown result to `path` atomically; false (and errorOccurred) on failure.
  bool saveResult(const QString& path);

Q_SIGNALS:
  void errorOccurred(const QString& stage, const QString& message);
  /// A line for the log panel (finished, cancelled, saved).
  void message(const QString& stage, const QString& text);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  void setStatus(const QString& text);
  void updateButtons();
  /// Re-shows the job's result in the panel, labelled running, finished or partial.
  void showProgress();

  BenchmarkRunJob* job_ = nullptr;
  BenchmarkPanel* panel_ = nullptr;
  QListWidget* tasks_ = nullptr;
  QSpinBox* episodes_ = nullptr;
  QSpinBox* workers_ = nullptr;
  QComboBox* variant_ = nullptr;
  QComboBox* grounder_ = nullptr;
  QDoubleSpinBox* timeout_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* save_ = nullptr;
  QFormLayout* form_ = nullptr;
  QString statusRaw_;
};

} // namespace adarpg::widgets
