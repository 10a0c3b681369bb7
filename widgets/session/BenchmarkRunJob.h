#pragma once
/// A benchmark run from the console, off the GUI thread: the worker pool of `adarpg bench`
/// (core/episode/BenchWorkers: one `adarpg episode --json` process per episode, K at a time)
/// on a thread of its own. Every finished episode is added to result() at once, so a table can
/// fill while the run goes on; cancel() kills the running workers (with their children) and
/// keeps what had finished as a partial result.
#include "core/episode/BenchTable.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

class QThread;

namespace adarpg::widgets {

/// What to run: the options of `adarpg bench`.
struct BenchmarkRequest {
  BenchSettings settings; ///< tasks, episodes, variant, reasoner, grounder, timeout
  int workers = 1;
  QString program; ///< the adarpg binary; empty: workerProgram()
};

class BenchmarkRunJob : public QObject {
  Q_OBJECT
public:
  explicit BenchmarkRunJob(QObject* parent = nullptr);
  /// Cancels a running benchmark and waits for its workers to be killed.
  ~BenchmarkRunJob() override;

  /// The adarpg binary beside this program, or $ADARPG_BENCH_WORKER (as `adarpg bench`).
  static QString workerProgram();

  /// Starts the run; false (and failed()) when one is running, the request is invalid or the
  /// worker binary is missing.
  bool start(const BenchmarkRequest& request);
  /// Asks the run to stop: within 100 ms the running workers are killed, then cancelled().
  void cancel();
  bool running() const { return running_; }
  /// The episodes finished so far (all of them after finished()), with the run's settings.
  const BenchResult& result() const { return result_; }
  /// True when result() is partial: the run was cancelled before every episode finished.
  bool partial() const { return partial_; }
  int total() const { return total_; }

Q_SIGNALS:
  /// One more episode finished (`done` of `total`); result() holds it.
  void episodeFinished(const BenchOutcome& outcome, int done, int total);
  /// Every episode finished; result() is the whole run.
  void finished();
  /// Stopped by cancel(); result() holds the episodes that had finished.
  void cancelled();
  void failed(const QString& message);
  void runningChanged(bool running);

private:
  struct Shared;
  void addOutcome(const BenchOutcome& outcome, int done, int total);
  void end(std::shared_ptr<Shared> shared);

  QThread* thread_ = nullptr;
  std::shared_ptr<Shared> shared_;
  BenchResult result_;
  QElapsedTimer clock_;
  bool running_ = false;
  bool partial_ = false;
  int total_ = 0;
};

} // namespace adarpg::widgets
