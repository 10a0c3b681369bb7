#pragma once
/// Training of the part affordance model from the console, off the GUI thread: the same
/// library calls as `adarpg affordance train` (generatePartLibrary or loadDataset, then
/// trainAffordance) on a thread of its own, reporting progress and losses as signals.
///
/// The weights file is replaced only when training has finished: the checkpoints go to a
/// file beside it, renamed over it at the end, so a cancelled or failed run leaves the
/// previous weights (and loss curve) exactly as they were.
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>

namespace adarpg::widgets {

class JobThread;

/// What to train: the options of `adarpg affordance train`, with its defaults (those of
/// TrainingOptions; test_training_dialog checks they agree).
struct TrainingRequest {
  QString weightsFile;      ///< replaced when training finishes; its "_loss.csv" beside it too
  QString dataDir;          ///< a part set of `affordance generate`; empty: generate one
  int views = 4;            ///< views per part when generating
  bool wholeObject = false; ///< the whole-object baseline's data
  int epochs = 8;
  int batch = 8;
  int points = 2048;
  double learningRate = 5e-3;
  quint64 seed = 1;
  int threads = 1; ///< libtorch and OpenBLAS threads (1: repeatable)
};

class AffordanceTrainingJob : public QObject {
  Q_OBJECT
public:
  explicit AffordanceTrainingJob(QObject* parent = nullptr);
  /// Cancels a running training and waits for its thread.
  ~AffordanceTrainingJob() override;

  /// Starts training; false (and failed()) when one is running or the request is invalid.
  bool start(const TrainingRequest& request);
  /// Asks the running training to stop. The trainer is asked at each of its progress reports
  /// (every 10 optimiser steps and at the end of every epoch; the data set is generated in
  /// one piece), so it stops at the next one; cancelled() follows.
  void cancel();
  bool running() const;
  /// The file the checkpoints go to while training (beside the weights file).
  static QString partialPath(const QString& weightsFile);

Q_SIGNALS:
  /// A phase in words ("generating the part set", "training"), for a status line.
  void phaseChanged(const QString& text);
  /// The data set is ready: `samples` clouds, `totalSteps` optimiser steps in all.
  void dataReady(int samples, int totalSteps);
  /// The loss of optimiser step `step` (1-based, counted over all epochs).
  void stepReported(int step, int totalSteps, double loss);
  void epochFinished(int epoch, int epochs, double meanLoss);
  /// Trained, and the weights file replaced.
  void finished(const QString& weightsFile, double seconds);
  void cancelled();
  void failed(const QString& message);
  /// After finished(), cancelled() or failed(): the job can start again.
  void runningChanged(bool running);

private:
  void run(TrainingRequest request, const std::atomic<bool>& stop);

  JobThread* thread_ = nullptr;
};

} // namespace adarpg::widgets
