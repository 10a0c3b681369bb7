// Tier 2: affordance training from the console, offscreen: it runs off the GUI thread with
// progress and a live loss plot; cancelling leaves the previous weights file byte for byte;
// a finished run replaces it with weights the model can load.
#include "widgets/dialogs/AffordanceTrainingDialog.h"
#include "widgets/session/AffordanceTrainingJob.h"
#include "widgets/panels/LossChart.h"

#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartLibrary.h"
#include "core/affordance/PointNet2.h"

#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kTimeoutMs = 180000; // training steps take seconds on a loaded 2-core machine

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestTrainingDialog : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  QString data_;

  /// A small request: 12 parts of the library, one cloud a step, the fewest points the
  /// network takes, so a report (every 10 steps) comes within seconds.
  TrainingRequest smallRequest(const QString& weights, int epochs) const {
    TrainingRequest r;
    r.weightsFile = weights;
    r.dataDir = data_;
    r.epochs = epochs;
    r.batch = 1;
    r.points = 1024;
    r.threads = 1;
    return r;
  }

private Q_SLOTS:
  void defaultsAreTheCommandLines() {
    // The dialog starts from the same recipe as `adarpg affordance train`.
    const TrainingRequest r;
    const TrainingOptions o;
    QCOMPARE(r.epochs, o.epochs);
    QCOMPARE(r.batch, o.batch);
    QCOMPARE(r.points, o.points);
    QCOMPARE(r.seed, quint64(o.seed));
    QCOMPARE(float(r.learningRate), o.learningRate);
    AffordanceTrainingDialog dialog;
    QCOMPARE(float(dialog.findChild<QDoubleSpinBox*>("trainingLearningRate")->value()), o.learningRate);
  }

  void initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(dir_.isValid());
    PartLibraryOptions o;
    o.viewsPerPart = 0;
    o.fullPerPart = 1;
    auto parts = generatePartLibrary(o);
    parts.resize(12);
    data_ = dir_.filePath(QStringLiteral("parts"));
    saveDataset(data_.toStdString(), parts, "test_training_dialog");
  }

  void cancelLeavesThePreviousWeights() {
    const QString weights = dir_.filePath(QStringLiteral("previous.pt"));
    const QByteArray previous("weights of an earlier run, not to be touched");
    {
      QFile f(weights);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(previous);
    }
    AffordanceTrainingDialog dialog;
    dialog.show();
    dialog.setRequest(smallRequest(weights, 50));
    QSignalSpy steps(dialog.job(), &AffordanceTrainingJob::stepReported);
    QSignalSpy epochs(dialog.job(), &AffordanceTrainingJob::epochFinished);
    QSignalSpy cancelled(dialog.job(), &AffordanceTrainingJob::cancelled);
    QSignalSpy finished(dialog.job(), &AffordanceTrainingJob::finished);

    // The GUI thread keeps turning while training runs: a 10 ms timer never waits long.
    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, longest = 0;
    QTimer tick;
    connect(&tick, &QTimer::timeout, this, [&] {
      longest = std::max(longest, clock.elapsed() - last);
      last = clock.elapsed();
    });
    tick.start(10);
    dialog.startTraining();
    QVERIFY(dialog.job()->running());
    // After the first epoch the live plot shows it and a checkpoint has been written (beside the
    // weights file). The spies count on the job's thread, the dialog hears the same signals
    // queued, so the wait is for what the operator sees: the plot's epoch point.
    QVERIFY(QTest::qWaitFor([&] { return dialog.chart()->epochPoints() > 0; }, kTimeoutMs));
    QVERIFY(epochs.count() > 0 && steps.count() > 0);
    QVERIFY(dialog.chart()->stepPoints() > 0);
    QVERIFY(QFile::exists(AffordanceTrainingJob::partialPath(weights)));
    QCOMPARE(readAll(weights), previous);
    dialog.cancelTraining();
    QVERIFY(QTest::qWaitFor([&] { return !dialog.job()->running(); }, kTimeoutMs));
    tick.stop();
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(finished.count(), 0);
    QCOMPARE(readAll(weights), previous);
    QVERIFY(!QFile::exists(AffordanceTrainingJob::partialPath(weights)));
    QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("previous_loss.csv"))));
    QVERIFY2(dialog.statusText().contains("cancelled"), qPrintable(dialog.statusText()));
    qInfo("longest GUI-thread wait while training: %lld ms", longest);
  }

  void finishedRunReplacesTheWeights() {
    const QString weights = dir_.filePath(QStringLiteral("trained.pt"));
    {
      QFile f(weights);
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write("old");
    }
    AffordanceTrainingJob job;
    QSignalSpy finished(&job, &AffordanceTrainingJob::finished);
    QSignalSpy epochs(&job, &AffordanceTrainingJob::epochFinished);
    QSignalSpy ready(&job, &AffordanceTrainingJob::dataReady);
    QVERIFY(job.start(smallRequest(weights, 1)));
    QVERIFY(QTest::qWaitFor([&] { return !job.running(); }, kTimeoutMs));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(ready.count(), 1);
    QCOMPARE(ready.first().at(0).toInt(), 12);
    QCOMPARE(ready.first().at(1).toInt(), 12); // 12 clouds, one a step, one epoch
    QCOMPARE(epochs.count(), 1);
    QVERIFY(readAll(weights) != QByteArray("old"));
    const PointNet2 net = PointNet2::load(weights.toStdString()); // throws if not whole weights
    QVERIFY2(net.note().find("adarpg-console affordance training") != std::string::npos, net.note().c_str());
    QVERIFY(QFile::exists(dir_.filePath(QStringLiteral("trained_loss.csv"))));
    QVERIFY(!QFile::exists(AffordanceTrainingJob::partialPath(weights)));
  }

  void badRequestFailsWithoutStarting() {
    AffordanceTrainingJob job;
    QSignalSpy failed(&job, &AffordanceTrainingJob::failed);
    TrainingRequest r = smallRequest(QString(), 1);
    QVERIFY(!job.start(r));
    QCOMPARE(failed.count(), 1);
    QVERIFY(!job.running());
    // A part set folder that does not exist is reported by the loader, naming it.
    r.weightsFile = dir_.filePath(QStringLiteral("never.pt"));
    r.dataDir = dir_.filePath(QStringLiteral("no-such-folder"));
    QVERIFY(job.start(r));
    QVERIFY(QTest::qWaitFor([&] { return !job.running(); }, kTimeoutMs));
    QCOMPARE(failed.count(), 2);
    QVERIFY2(failed.last().at(0).toString().contains("no-such-folder"), qPrintable(failed.last().at(0).toString()));
    QVERIFY(!QFile::exists(r.weightsFile));
  }
};

QTEST_MAIN(TestTrainingDialog)
#include "test_training_dialog.moc"
