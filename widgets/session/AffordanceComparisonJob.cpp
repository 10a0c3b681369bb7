#include "widgets/session/AffordanceComparisonJob.h"

#include "widgets/session/JobThread.h"
#include "widgets/session/ThreadPriority.h"

#include "core/affordance/PartDataset.h"
#include "core/affordance/PartSetEvaluation.h"
#include "core/affordance/PointNet2.h"
#include "core/affordance/PointNetAffordance.h"
#include "core/common/Error.h"

#include <QElapsedTimer>

#include <atomic>
#include <exception>

namespace adarpg::widgets {

struct AffordanceComparisonJob::Run {
  ComparisonResult result;
  bool ok = false;
};

AffordanceComparisonJob::AffordanceComparisonJob(QObject* parent) : QObject(parent), thread_(new JobThread(this)) {
  // finished() comes from here, on the GUI thread, once the result is in.
  connect(thread_, &JobThread::ended, this, [this] {
    const bool ok = run_->ok;
    if (ok) result_ = run_->result;
    run_.reset();
    Q_EMIT runningChanged(false);
    if (ok) Q_EMIT finished();
  });
}

AffordanceComparisonJob::~AffordanceComparisonJob() { thread_->stop(); }

bool AffordanceComparisonJob::running() const { return thread_->running(); }

void AffordanceComparisonJob::cancel() { thread_->cancel(); }

bool AffordanceComparisonJob::start(const QString& current, const QString& retrained, const QString& heldOutDir,
                                    int threads) {
  QString problem;
  if (running())
    problem = tr("a comparison is already running");
  else if (retrained.trimmed().isEmpty())
    problem = tr("no retrained weights file was given");
  else if (heldOutDir.trimmed().isEmpty())
    problem = tr("choose a held-out part set folder (parts not trained on)");
  if (!problem.isEmpty()) {
    Q_EMIT failed(problem);
    return false;
  }
  run_ = std::make_shared<Run>();
  // Signals from the job's thread reach the GUI queued; `this` outlives the thread (the
  // destructor stops it).
  thread_->start(QStringLiteral("affordance-comparison"), [this, current, retrained, heldOutDir, threads,
                                                           run = run_](const std::atomic<bool>& stop) {
    yieldToGuiThread(kLongJobNice);
    QElapsedTimer clock;
    clock.start();
    ComparisonResult& r = run->result;
    r.current = current;
    r.retrained = retrained;
    r.heldOutDir = heldOutDir;
    try {
      setComputeThreads(threads);
      const std::vector<LabelledPart> set = loadDataset(heldOutDir.toStdString());
      if (set.empty()) throw Error("eval", "the held-out part set " + heldOutDir.toStdString() + " has no parts");
      PointNetAffordance a(current.isEmpty() ? std::string(kPartWeightsResource) : current.toStdString());
      PointNetAffordance b(retrained.toStdString());
      const int total = int(2 * set.size());
      int done = 0;
      const auto step = [&](std::size_t, std::size_t) {
        Q_EMIT progress(++done, total);
        return !stop.load();
      };
      const PartSetF1 fa = evaluatePartSet(set, a, nullptr, 0.5f, nullptr, step);
      const PartSetF1 fb = evaluatePartSet(set, b, nullptr, 0.5f, nullptr, step);
      for (const auto& [category, c] : fa.categories)
        r.rows.push_back(
            {QString::fromStdString(category), c.samples, c.counts.f1(), fb.categories.at(category).counts.f1()});
      r.rows.push_back({QStringLiteral("all"), fa.samples, fa.all.f1(), fb.all.f1()});
      r.seconds = double(clock.elapsed()) / 1000.0;
      run->ok = true;
    } catch (const Error& e) {
      if (stop)
        Q_EMIT cancelled();
      else
        Q_EMIT failed(QStringLiteral("%1: %2").arg(QString::fromStdString(e.stage()), QString::fromUtf8(e.what())));
    } catch (const std::exception& e) {
      Q_EMIT failed(QString::fromUtf8(e.what()));
    }
  });
  Q_EMIT runningChanged(true);
  return true;
}

} // namespace adarpg::widgets
