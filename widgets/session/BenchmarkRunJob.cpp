#include "widgets/session/BenchmarkRunJob.h"

#include "widgets/session/ThreadPriority.h"

#include "core/common/Error.h"
#include "core/episode/BenchWorkers.h"
#include "core/episode/ContentHashes.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QThread>

#include <algorithm>
#include <exception>

namespace adarpg::widgets {

/// Shared with the run's thread: the cancel flag it polls and the pool's result it leaves.
struct BenchmarkRunJob::Shared {
  std::atomic<bool> cancel{false};
  WorkerPoolResult pool;
  QString error;
};

BenchmarkRunJob::BenchmarkRunJob(QObject* parent) : QObject(parent) {}

BenchmarkRunJob::~BenchmarkRunJob() {
  if (thread_) {
    cancel();
    thread_->wait(); // the pool kills its workers before it returns
  }
}

QString BenchmarkRunJob::workerProgram() {
  if (qEnvironmentVariableIsSet("ADARPG_BENCH_WORKER")) return qEnvironmentVariable("ADARPG_BENCH_WORKER");
  return QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("adarpg"));
}

bool BenchmarkRunJob::start(const BenchmarkRequest& request) {
  QString problem;
  std::vector<BenchJob> jobs;
  const QString program = request.program.isEmpty() ? workerProgram() : request.program;
  if (running_) {
    problem = tr("a benchmark is already running");
  } else if (request.workers < 1) {
    problem = tr("the number of workers must be positive");
  } else if (!QFileInfo(program).isExecutable()) {
    problem = tr("the adarpg binary that runs the episodes was not found: %1").arg(program);
  } else {
    try {
      jobs = benchJobs(request.settings);
    } catch (const std::exception& e) {
      problem = QString::fromUtf8(e.what());
    }
  }
  if (!problem.isEmpty()) {
    Q_EMIT failed(problem);
    return false;
  }

  result_ = BenchResult{};
  result_.settings = request.settings;
  result_.workers = request.workers;
  partial_ = false;
  total_ = int(jobs.size());
  shared_ = std::make_shared<Shared>();
  running_ = true;
  clock_.start();
  Q_EMIT runningChanged(true);

  const QStringList extra = {QStringLiteral("--variant"),  QString::fromStdString(request.settings.variant),
                             QStringLiteral("--reasoner"), QString::fromStdString(request.settings.reasoner),
                             QStringLiteral("--grounder"), QString::fromStdString(request.settings.grounder)};
  auto shared = shared_;
  thread_ = QThread::create(
      [this, shared, jobs, extra, program, workers = request.workers, timeoutS = request.settings.timeoutS] {
        // The workers inherit this nice value: the window is scheduled before them.
        yieldToGuiThread(kLongJobNice);
        WorkerPoolOptions o;
        o.program = program;
        o.extraArgs = extra;
        o.workers = workers;
        o.timeoutS = timeoutS;
        o.cancelled = [shared] { return shared->cancel.load(); };
        o.progress = [this, shared](const BenchOutcome& outcome, int done, int total) {
          QMetaObject::invokeMethod(
              this,
              [this, shared, outcome, done, total] {
                if (shared == shared_) addOutcome(outcome, done, total);
              },
              Qt::QueuedConnection);
        };
        try {
          shared->pool = runWorkerPool(jobs, o);
        } catch (const std::exception& e) {
          shared->error = QString::fromUtf8(e.what());
        }
      });
  thread_->setObjectName(QStringLiteral("benchmark-run"));
  thread_->setParent(this); // deleted with the job, after the destructor has waited for it
  // Queued after every progress report the thread posted, so end() sees all of them.
  connect(
      thread_, &QThread::finished, this, [this, shared] { end(shared); }, Qt::QueuedConnection);
  thread_->start();
  return true;
}

void BenchmarkRunJob::cancel() {
  if (shared_) shared_->cancel = true;
}

void BenchmarkRunJob::addOutcome(const BenchOutcome& outcome, int done, int total) {
  result_.outcomes.push_back(outcome);
  result_.wallS = double(clock_.nsecsElapsed()) / 1e9;
  Q_EMIT episodeFinished(outcome, done, total);
}

void BenchmarkRunJob::end(std::shared_ptr<Shared> shared) {
  thread_->wait();
  thread_->deleteLater();
  thread_ = nullptr;
  running_ = false;
  WorkerPoolResult& pool = shared->pool;
  result_.outcomes = std::move(pool.outcomes); // job order, as `adarpg bench` writes them
  result_.backends = std::move(pool.backends);
  addContentHashes(result_.backends); // the same keys `adarpg bench` adds
  result_.cpuS = pool.cpuS;
  result_.peakRssMbPerWorker = pool.peakRssMb;
  result_.wallS = double(clock_.nsecsElapsed()) / 1e9;
  partial_ = pool.cancelled;
  Q_EMIT runningChanged(false);
  if (!shared->error.isEmpty()) return Q_EMIT failed(shared->error);
  // A configuration every worker refused is the operator's error, not a 0% success rate
  // (the same rule as `adarpg bench`).
  const auto& out = result_.outcomes;
  const bool refused = !out.empty() && std::all_of(out.begin(), out.end(), [&](const BenchOutcome& e) {
    return !e.success && e.reason == out.front().reason &&
           (e.configError || e.reason.rfind("worker did not start", 0) == 0);
  });
  if (refused)
    return Q_EMIT failed(tr("every episode failed the same way: %1").arg(QString::fromStdString(out.front().reason)));
  if (partial_)
    Q_EMIT cancelled();
  else
    Q_EMIT finished();
}

} // namespace adarpg::widgets
