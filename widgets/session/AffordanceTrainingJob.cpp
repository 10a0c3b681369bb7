#include "widgets/session/AffordanceTrainingJob.h"

#include "widgets/session/JobThread.h"
#include "widgets/session/ThreadPriority.h"

#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartLibrary.h"
#include "core/affordance/PointNet2.h"
#include "core/common/Error.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <cstdio>
#include <exception>

namespace adarpg::widgets {
namespace {

/// Thrown from the trainer's progress report to end training early; never escapes run().
struct Cancelled {};

QString lossCsvOf(const QString& weightsFile) {
  const QFileInfo info(weightsFile);
  return info.absolutePath() + QLatin1Char('/') + info.completeBaseName() + QStringLiteral("_loss.csv");
}

/// rename() over an existing file is atomic on POSIX (QFile::rename refuses to overwrite).
bool replaceFile(const QString& from, const QString& to) {
  return std::rename(QFile::encodeName(from).constData(), QFile::encodeName(to).constData()) == 0;
}

} // namespace

AffordanceTrainingJob::AffordanceTrainingJob(QObject* parent) : QObject(parent), thread_(new JobThread(this)) {
  connect(thread_, &JobThread::ended, this, [this] { Q_EMIT runningChanged(false); });
}

AffordanceTrainingJob::~AffordanceTrainingJob() { thread_->stop(); }

bool AffordanceTrainingJob::running() const { return thread_->running(); }

QString AffordanceTrainingJob::partialPath(const QString& weightsFile) {
  return weightsFile + QStringLiteral(".training");
}

bool AffordanceTrainingJob::start(const TrainingRequest& request) {
  QString problem;
  if (running())
    problem = tr("a training is already running");
  else if (request.weightsFile.trimmed().isEmpty())
    problem = tr("no weights file was given");
  else if (request.epochs < 1 || request.batch < 1 || request.threads < 1 || request.views < 0 ||
           !(request.learningRate > 0))
    problem = tr("epochs, batch and threads must be positive, views not negative and the learning rate above 0");
  if (!problem.isEmpty()) {
    Q_EMIT failed(problem);
    return false;
  }
  thread_->start(QStringLiteral("affordance-training"),
                 [this, request](const std::atomic<bool>& cancelled) { run(request, cancelled); });
  Q_EMIT runningChanged(true);
  return true;
}

void AffordanceTrainingJob::cancel() { thread_->cancel(); }

// Runs on the job's thread; its signals reach the GUI queued.
void AffordanceTrainingJob::run(TrainingRequest rq, const std::atomic<bool>& stop) {
  const QString partial = partialPath(rq.weightsFile);
  const QString csv = lossCsvOf(rq.weightsFile), partialCsv = partialPath(csv);
  const auto discardPartial = [&] {
    QFile::remove(partial);
    QFile::remove(partialCsv);
  };
  yieldToGuiThread(kLongJobNice); // the window and the episode come first
  try {
    setComputeThreads(rq.threads);
    std::vector<LabelledPart> parts;
    std::string dataNote;
    if (!rq.dataDir.isEmpty()) {
      Q_EMIT phaseChanged(tr("reading the part set %1").arg(rq.dataDir));
      parts = loadDataset(rq.dataDir.toStdString());
      dataNote = "data=" + rq.dataDir.toStdString();
    } else {
      Q_EMIT phaseChanged(tr("generating the part set (%1 views a part)").arg(rq.views));
      PartLibraryOptions lo;
      lo.seed = rq.seed;
      lo.viewsPerPart = rq.views;
      lo.wholeObject = rq.wholeObject;
      parts = generatePartLibrary(lo);
      dataNote = "generated seed=" + std::to_string(rq.seed) + " views=" + std::to_string(rq.views) +
                 (rq.wholeObject ? " whole-object" : " part-only");
    }
    if (stop) throw Cancelled{};
    const int stepsPerEpoch = int((parts.size() + std::size_t(rq.batch) - 1) / std::size_t(rq.batch));
    const int totalSteps = stepsPerEpoch * rq.epochs;
    Q_EMIT dataReady(int(parts.size()), totalSteps);
    Q_EMIT phaseChanged(tr("training"));

    TrainingOptions o;
    o.epochs = rq.epochs;
    o.batch = rq.batch;
    o.points = rq.points;
    o.learningRate = float(rq.learningRate);
    o.seed = rq.seed;
    o.checkpoint = partial.toStdString();
    o.lossCsv = partialCsv.toStdString();
    o.note = "adarpg-console affordance training: " + dataNote + " batch=" + std::to_string(rq.batch) +
             " points=" + std::to_string(rq.points) + " lr=" + std::to_string(rq.learningRate) +
             " seed=" + std::to_string(rq.seed);
    // The trainer reports in lines ("epoch 2/8 step 10/31 loss 0.41 (...)", "epoch 2 mean
    // loss 0.39, checkpoint ..."); they are its only hook, so cancelling is asked there too.
    static const QRegularExpression stepLine(QStringLiteral("^epoch (\\d+)/\\d+ step (\\d+)/\\d+ loss (\\S+)"));
    static const QRegularExpression epochLine(QStringLiteral("^epoch (\\d+) mean loss ([^,\\s]+)"));
    o.progress = [&](const std::string& text) {
      const QString line = QString::fromStdString(text);
      if (const auto m = stepLine.match(line); m.hasMatch())
        Q_EMIT stepReported((m.captured(1).toInt() - 1) * stepsPerEpoch + m.captured(2).toInt(), totalSteps,
                            m.captured(3).toDouble());
      else if (const auto e = epochLine.match(line); e.hasMatch())
        Q_EMIT epochFinished(e.captured(1).toInt(), rq.epochs, e.captured(2).toDouble());
      if (stop) throw Cancelled{};
    };
    PointNet2 net(PointNet2Config{}, rq.seed);
    const TrainingResult r = trainAffordance(net, parts, o);
    if (stop) throw Cancelled{};
    if (!replaceFile(partial, rq.weightsFile)) {
      discardPartial();
      Q_EMIT failed(tr("cannot move the trained weights into place at %1").arg(rq.weightsFile));
      return;
    }
    if (!replaceFile(partialCsv, csv)) QFile::remove(partialCsv); // the weights are what counts
    Q_EMIT finished(rq.weightsFile, r.seconds);
  } catch (const Cancelled&) {
    discardPartial();
    Q_EMIT cancelled();
  } catch (const Error& e) {
    discardPartial();
    Q_EMIT failed(QStringLiteral("%1: %2").arg(QString::fromStdString(e.stage()), QString::fromUtf8(e.what())));
  } catch (const std::exception& e) {
    discardPartial();
    Q_EMIT failed(QString::fromUtf8(e.what()));
  }
}

} // namespace adarpg::widgets
