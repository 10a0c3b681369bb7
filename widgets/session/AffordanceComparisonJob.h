#pragma once
/// Two part affordance weights files scored side by side on a held-out part set, off the GUI
/// thread: the same evaluation as `adarpg affordance eval --data DIR --weights A --weights B`
/// (evaluatePartSet), point F1 per category at threshold 0.5.
#include <QList>
#include <QObject>
#include <QString>

#include <memory>

namespace adarpg::widgets {

class JobThread;

/// One category of the held-out set: its parts and the F1 of each weights file.
struct ComparisonRow {
  QString category; ///< "all" for every part together
  int parts = 0;
  double current = 0, retrained = 0;
};

struct ComparisonResult {
  QString current;   ///< weights file in use (empty: the embedded ones)
  QString retrained; ///< the newly trained weights
  QString heldOutDir;
  QList<ComparisonRow> rows; ///< per category, by name, then "all"
  double seconds = 0;
};

class AffordanceComparisonJob : public QObject {
  Q_OBJECT
public:
  explicit AffordanceComparisonJob(QObject* parent = nullptr);
  /// Cancels a running comparison and waits for its thread.
  ~AffordanceComparisonJob() override;

  /// Starts scoring `heldOutDir` with `current` (empty: the embedded weights) and `retrained`;
  /// false (and failed()) while one runs or when a path is missing.
  bool start(const QString& current, const QString& retrained, const QString& heldOutDir, int threads = 1);
  /// Stops after the part being scored; cancelled() follows.
  void cancel();
  bool running() const;
  /// The last finished comparison (after finished()).
  const ComparisonResult& result() const { return result_; }

Q_SIGNALS:
  /// `done` of `total` scorings (each part once per weights file).
  void progress(int done, int total);
  /// The comparison is done; result() has it (after runningChanged(false)).
  void finished();
  void cancelled();
  void failed(const QString& message);
  void runningChanged(bool running);

private:
  struct Run;

  JobThread* thread_ = nullptr;
  std::shared_ptr<Run> run_; ///< the run going on: its result, written by the job's thread
  ComparisonResult result_;
};

} // namespace adarpg::widgets
