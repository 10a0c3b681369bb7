// Training the part affordance model, logic tier: deterministic runs that lower the loss, a
// diverged run that leaves the weights alone, the learning-rate schedule, the positive weight
// of the loss, and the F1 counts of evaluation.
#include "tests/AffordanceFixtures.h"
#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/PointNet2.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace adarpg;
using namespace adarpg::testfix;

class TestAffordanceTraining : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void trainingIsDeterministicAndLowersTheLoss() {
    const auto parts = fewParts(6);
    QTemporaryDir dir;
    auto run = [&](const QString& name) {
      PointNet2 net(PointNet2Config{}, 2);
      TrainingOptions t = quickTraining(3, 3, dir.filePath(name + ".pt"));
      t.learningRate = 3e-3f;
      t.lossCsv = dir.filePath(name + ".csv").toStdString();
      return trainAffordance(net, parts, t);
    };
    const TrainingResult a = run("a"), b = run("b");
    QCOMPARE(a.stepLoss, b.stepLoss);
    QVERIFY(QFile::exists(dir.filePath("a.pt")) && QFile::exists(dir.filePath("a.csv")));
    QVERIFY(a.epochLoss.back() < a.epochLoss.front());
  }

  void aDivergedTrainingLeavesTheWeightsFileAlone() {
    const auto parts = fewParts(6);
    QTemporaryDir dir;
    const std::string path = dir.filePath("good.pt").toStdString();
    PointNet2(PointNet2Config{}, 3).save(path, "good weights");
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    PointNet2 net(PointNet2Config{}, 2);
    TrainingOptions t = quickTraining(3, 3, QString::fromStdString(path));
    t.learningRate = 1e10f; // diverges within the first epoch
    const QString err = errorOf([&] { trainAffordance(net, parts, t); });
    QVERIFY2(err.contains("training stopped") && err.contains("good.pt"), qPrintable(err));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QCOMPARE(PointNet2::load(path).note(), std::string("good weights"));
  }

  void learningRateFallsByAHalfCosine() {
    QCOMPARE(scheduledLearningRate(0.01f, 0, 100), 0.01f);
    QVERIFY(std::abs(scheduledLearningRate(0.01f, 99, 100) - 0.0005f) < 1e-7f);
    QVERIFY(std::abs(scheduledLearningRate(0.01f, 50, 101) - 0.00525f) < 1e-6f); // halfway: the middle of the two
    for (int k = 1; k < 100; ++k)
      QVERIFY(scheduledLearningRate(0.01f, k, 100) < scheduledLearningRate(0.01f, k - 1, 100));
    QCOMPARE(scheduledLearningRate(0.01f, 0, 1), 0.01f); // one step: the base rate
  }

  void balancedPositiveWeight() {
    LabelledPart a, b;
    a.labels = {1, 0, 0, 0};
    b.labels = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0};
    // 3 positives, 13 negatives
    QCOMPARE(adarpg::balancedPositiveWeight({a, b}), float(std::sqrt(13.0 / 3.0)));
    LabelledPart none;
    none.labels = {0, 0};
    QCOMPARE(adarpg::balancedPositiveWeight({none}), 1.0f);
  }

  void positiveWeightChangesTheLoss() {
    const auto parts = fewParts(2);
    QTemporaryDir dir;
    auto run = [&](float w) {
      PointNet2 net(PointNet2Config{}, 2);
      TrainingOptions t = quickTraining(1, 2, dir.filePath("w.pt"));
      t.positiveWeight = w;
      return trainAffordance(net, parts, t);
    };
    const TrainingResult plain = run(1.0f), balanced = run(0.0f), heavy = run(5.0f);
    QCOMPARE(plain.positiveWeight, 1.0f);
    QCOMPARE(balanced.positiveWeight, adarpg::balancedPositiveWeight(parts));
    QVERIFY(balanced.positiveWeight > 1.0f);                  // positives are the minority
    QVERIFY(heavy.stepLoss.front() > plain.stepLoss.front()); // same net and batch, positives count 5 times
    QVERIFY(errorOf([&] { run(-1.0f); }).contains("positive weight"));
    PointNet2 net;
    const PartCloud c = sphere(1100, 4);
    QVERIFY(errorOf([&] {
              net.trainStep({c}, {std::vector<std::uint8_t>(c.size(), 0)}, 1e-3f, 0.0f);
            }).contains("positive weight"));
  }

  void f1Counts() {
    F1Counts c;
    c.add({0.9f, 0.8f, 0.1f, 0.7f}, {1, 0, 1, 1});
    QCOMPARE(c.tp, std::size_t(2));
    QCOMPARE(c.fp, std::size_t(1));
    QCOMPARE(c.fn, std::size_t(1));
    QCOMPARE(c.f1(), 4.0 / 6.0); // 2TP / (2TP + FP + FN)
    F1Counts m;
    const std::vector<std::uint8_t> mask{1, 0, 0, 0};
    m.add({0.9f, 0.8f, 0.1f, 0.7f}, {1, 0, 1, 1}, 0.5f, &mask);
    QCOMPARE(m.f1(), 1.0);
  }
};

QTEST_GUILESS_MAIN(TestAffordanceTraining)
#include "test_affordance_training.moc"
