// Tier 2: a benchmark result file (the JSON of `adarpg bench --json`) shown as a table and a
// Qt Charts bar chart, offscreen; a file that is not a result goes to the caller's log.
// Tools > Run benchmark runs real episodes in `adarpg episode` worker processes (the adarpg
// binary beside this test): the table fills as they finish, and a cancel kills the workers and
// keeps the partial result.
#include "widgets/panels/BenchmarkPanel.h"
#include "widgets/reactions/BenchmarkReaction.h"
#include "widgets/dialogs/BenchmarkRunDialog.h"
#include "widgets/session/BenchmarkRunJob.h"
#include "core/episode/ContentHashes.h"

#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFile>
#include <QLabel>
#include <QProgressBar>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QWidget>

#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

BenchOutcome outcome(const std::string& task, std::uint64_t seed, int index, bool success, double wall) {
  BenchOutcome o;
  o.task = task;
  o.seed = seed;
  o.index = index;
  o.success = success;
  o.reason = success ? "" : "judge: cap not lifted";
  o.wallS = wall;
  return o;
}

QString writeResult(const QTemporaryDir& dir) {
  BenchResult r;
  r.settings.tasks = {"bottle", "pen"};
  r.settings.episodes = 4;
  r.settings.repeats = 2;
  r.workers = 2;
  r.wallS = 12.5;
  r.backends = {{"grounder", "oracle"}, {"reasoner", "offline"}, {"weights_sha256", "ab12cd"}};
  int i = 0;
  for (std::uint64_t s = 0; s < 4; ++s) r.outcomes.push_back(outcome("bottle", s, i++, s != 2, 3.0 + s));
  for (std::uint64_t s = 0; s < 4; ++s) r.outcomes.push_back(outcome("pen", s, i++, s == 0, 2.0));
  const QString path = dir.filePath(QStringLiteral("result.json"));
  std::ofstream(path.toStdString()) << benchResultJson(r, 2);
  return path;
}

/// Processes whose parent is this test (the bench workers it started and has not reaped).
QStringList childProcesses() {
  QStringList found;
  for (const QString& pid : QDir(QStringLiteral("/proc")).entryList(QDir::Dirs)) {
    QFile stat(QStringLiteral("/proc/%1/stat").arg(pid));
    if (!stat.open(QIODevice::ReadOnly)) continue;
    const QByteArray text = stat.readAll();
    // pid (comm) state ppid ...: comm may hold spaces, so read after the last ')'.
    const QList<QByteArray> fields = text.mid(text.lastIndexOf(')') + 2).split(' ');
    if (fields.size() > 1 && fields[1].toLongLong() == qint64(::getpid())) found << pid;
  }
  return found;
}

BenchmarkRequest tinyBench() {
  BenchmarkRequest r;
  r.settings.tasks = {"bottle"};
  r.settings.episodes = 2;
  r.settings.variant = "no-affordance";
  r.settings.grounder = "oracle";
  r.settings.timeoutS = 300;
  r.workers = 1; // the second episode starts only after the first: cancel lands on it
  return r;
}

} // namespace

class TestBenchmarkPanel : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void showsTheTableAndTheRates() {
    QTemporaryDir dir;
    BenchmarkPanel panel;
    QString error;
    QVERIFY2(panel.load(writeResult(dir), &error), qPrintable(error));
    QTableWidget* t = panel.table();
    QCOMPARE(t->rowCount(), 2);
    QCOMPARE(t->item(0, BenchmarkPanel::TaskColumn)->text(), QStringLiteral("bottle"));
    QCOMPARE(t->item(0, BenchmarkPanel::SuccessesColumn)->text(), QStringLiteral("3"));
    QCOMPARE(t->item(0, BenchmarkPanel::RateColumn)->text(), QStringLiteral("0.750"));
    QVERIFY(t->item(0, BenchmarkPanel::FailuresColumn)->text().contains("cap not lifted"));
    QCOMPARE(t->item(1, BenchmarkPanel::RateColumn)->text(), QStringLiteral("0.250"));
    QCOMPARE(panel.barValues(), QList<double>({0.75, 0.25}));
    // The configuration the file names, in full, as `adarpg bench --json` wrote it.
    QCOMPARE(panel.configurationText(), QStringLiteral("grounder: oracle\nreasoner: offline\nweights_sha256: ab12cd"));
    panel.resize(700, 500);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
  }

  void aBadFileIsReportedAndChangesNothing() {
    QTemporaryDir dir;
    QWidget parent;
    BenchmarkReaction reaction(&parent);
    QVERIFY(reaction.openResult(writeResult(dir)));
    const QString bad = dir.filePath(QStringLiteral("bad.json"));
    std::ofstream(bad.toStdString()) << "{\"not\": \"a result\"}";
    QSignalSpy failed(&reaction, &BenchmarkReaction::errorOccurred);
    QVERIFY(!reaction.openResult(bad));
    QCOMPARE(failed.count(), 1);
    QVERIFY2(failed.at(0).at(1).toString().contains("bad.json"), qPrintable(failed.at(0).at(1).toString()));
    QCOMPARE(reaction.panel()->table()->rowCount(), 2); // the shown result stays
    QVERIFY(!reaction.openResult(dir.filePath(QStringLiteral("missing.json"))));
    QVERIFY(failed.at(1).at(1).toString().contains("missing.json"));
  }

  void aRunFillsTheTableAndCancelKeepsThePartialResult() {
    QVERIFY2(QFileInfo(BenchmarkRunJob::workerProgram()).isExecutable(), qPrintable(BenchmarkRunJob::workerProgram()));
    BenchmarkRunDialog dialog({"bottle", "pen"});
    dialog.setRequest(tinyBench());
    QCOMPARE(dialog.request().settings.tasks, std::vector<std::string>{"bottle"});
    QSignalSpy episodes(dialog.job(), &BenchmarkRunJob::episodeFinished);
    QSignalSpy cancelled(dialog.job(), &BenchmarkRunJob::cancelled);
    QSignalSpy finished(dialog.job(), &BenchmarkRunJob::finished);
    QSignalSpy failed(dialog.job(), &BenchmarkRunJob::failed);
    dialog.show();
    dialog.startRun();
    QVERIFY(dialog.job()->running());
    QCOMPARE(dialog.progress()->maximum(), 2);

    // The first episode fills the table while the second runs.
    QVERIFY2(episodes.wait(240000), qPrintable(dialog.statusText()));
    QVERIFY(dialog.job()->running());
    QCOMPARE(dialog.progress()->value(), 1);
    QCOMPARE(dialog.panel()->table()->rowCount(), 1);
    QCOMPARE(dialog.panel()->table()->item(0, BenchmarkPanel::EpisodesColumn)->text(), QStringLiteral("1"));
    QCOMPARE(dialog.panel()->barValues().size(), 1);
    QVERIFY(dialog.findChild<QLabel*>("benchmarkOrigin")->text().contains("running"));

    dialog.cancelRun();
    QVERIFY2(cancelled.wait(20000), qPrintable(dialog.statusText()));
    QCOMPARE(finished.count(), 0);
    QCOMPARE(failed.count(), 0);
    QCOMPARE(episodes.count(), 1);
    QVERIFY(dialog.job()->partial());
    QCOMPARE(dialog.job()->result().outcomes.size(), std::size_t(1));
    QCOMPARE(dialog.job()->result().outcomes[0].seed, std::uint64_t(0));
    QVERIFY(!dialog.job()->result().backends.empty()); // read from the worker's record
    // The exact configuration, as `adarpg bench` gives it: every stage's backend and the
    // hashes of the embedded prompts, policies and weights.
    const auto& backends = dialog.job()->result().backends;
    QCOMPARE(backends.at("grounder"), std::string("oracle"));
    const std::string prompts = resourceTreeHash(":/prompts");
    QVERIFY(prompts.size() == 64);
    QCOMPARE(backends.at("prompts_sha256"), prompts);
    QCOMPARE(backends.at("policies_sha256"), resourceTreeHash(":/policies"));
    QVERIFY(backends.count("weights_sha256"));
    const QString shown = dialog.panel()->configurationText();
    QVERIFY2(shown.contains(QStringLiteral("prompts_sha256: %1").arg(QString::fromStdString(prompts))) &&
                 shown.contains("grounder: oracle"),
             qPrintable(shown));
    QVERIFY(dialog.findChild<QLabel*>("benchmarkOrigin")->text().contains("partial"));
    QVERIFY(dialog.statusText().contains("partial"));
    QCOMPARE(dialog.panel()->table()->rowCount(), 1);
    QCOMPARE(childProcesses(), QStringList()); // the running worker was killed and reaped

    // The partial result saves as a result file the console and `bench merge` read.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("partial.json"));
    QVERIFY(dialog.saveResult(path));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const BenchResult back = benchResultFromJson(f.readAll().toStdString(), path.toStdString());
    QCOMPARE(back.outcomes.size(), std::size_t(1));
    QCOMPARE(back.settings.episodes, 2);
    QCOMPARE(back.backends.at("prompts_sha256"), prompts);
  }

  void aConfigurationEveryWorkerRefusesIsAnError() {
    BenchmarkRunDialog dialog({"bottle"});
    BenchmarkRequest r = tinyBench();
    r.settings.grounder = "no-such-grounder";
    dialog.findChild<QComboBox*>("benchmarkGrounder")->addItem("no-such-grounder");
    dialog.setRequest(r);
    QSignalSpy errors(&dialog, &BenchmarkRunDialog::errorOccurred);
    dialog.startRun();
    QVERIFY(errors.wait(120000));
    QVERIFY2(errors.at(0).at(1).toString().contains("no-such-grounder"), qPrintable(errors.at(0).at(1).toString()));
    QVERIFY(!dialog.job()->running());
  }

  void aMissingWorkerBinaryIsReported() {
    BenchmarkRunJob job;
    QSignalSpy failed(&job, &BenchmarkRunJob::failed);
    BenchmarkRequest r = tinyBench();
    r.program = QStringLiteral("/nonexistent/adarpg");
    QVERIFY(!job.start(r));
    QCOMPARE(failed.count(), 1);
    QVERIFY(failed.at(0).at(0).toString().contains("/nonexistent/adarpg"));
    QVERIFY(!job.running());
  }
};

QTEST_MAIN(TestBenchmarkPanel)
#include "test_benchmark_panel.moc"
