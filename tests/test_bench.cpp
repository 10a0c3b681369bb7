// The benchmark's worker pool and tables: a worker that crashes, hangs, prints garbage or
// refuses its configuration becomes a failed episode with that reason, and the run completes;
// shard results merge into the whole run's table and refuse to merge when they do not belong.
#include "core/common/Error.h"
#include "core/episode/BenchTable.h"
#include "core/episode/BenchWorkers.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;

namespace {

// A stand-in for `adarpg episode --task T --seed S --json`: what it does depends on the seed.
const char* kWorker = R"sh(#!/bin/sh
seed=""
while [ $# -gt 0 ]; do [ "$1" = "--seed" ] && seed="$2"; shift; done
case "$seed" in
  0) echo '{"task":"bottle","success":true,"backends":{"grounder":"oracle"},"error":null}' ;;
  1) echo '{"task":"bottle","success":false,"error":null,"verdict":{"quantity":"cap lift (m)","threshold":0.025}}' ;;
  2) kill -SEGV $$ ;;
  3) sleep 30 ;;
  4) echo 'Traceback (most recent call last): not a record' ;;
  5) printf 'adarpg: config: unknown grounder \377\376\n' >&2; exit 2 ;;
esac
)sh";

BenchResult shard(int index, int count, const std::vector<int>& successes) {
  BenchResult r;
  r.settings.tasks = {"bottle"};
  r.settings.episodes = 4;
  r.settings.shardIndex = index;
  r.settings.shardCount = count;
  r.backends = {{"grounder", "oracle"}};
  for (const BenchJob& j : benchJobs(r.settings)) {
    BenchOutcome o;
    o.task = j.task;
    o.seed = j.seed;
    o.index = j.index;
    o.success = successes.at(std::size_t(j.index)) != 0;
    if (!o.success) o.reason = "cap lift (m) not above 0.025";
    r.outcomes.push_back(o);
  }
  r.shardsMerged = {index};
  return r;
}

} // namespace

class TestBench : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void everyWorkerFateIsAnOutcome() {
    QTemporaryDir dir;
    const QString program = dir.filePath("worker.sh");
    QFile f(program);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(kWorker);
    f.close();
    f.setPermissions(QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);

    std::vector<BenchJob> jobs;
    for (int s = 0; s < 6; ++s) jobs.push_back({"bottle", std::uint64_t(s), s});
    WorkerPoolOptions o;
    o.program = program;
    o.workers = 3;
    o.timeoutS = 1.5;
    int reported = 0;
    o.progress = [&](const BenchOutcome&, int done, int total) {
      QCOMPARE(total, 6);
      reported = done;
    };
    const WorkerPoolResult r = runWorkerPool(jobs, o);
    QCOMPARE(reported, 6);
    QCOMPARE(int(r.outcomes.size()), 6);
    QVERIFY(r.outcomes[0].success);
    QCOMPARE(QString::fromStdString(r.outcomes[0].reason), QString());
    QCOMPARE(r.backends.at("grounder"), std::string("oracle"));
    QVERIFY(!r.outcomes[1].success);
    QCOMPARE(QString::fromStdString(r.outcomes[1].reason), QStringLiteral("cap lift (m) not above 0.025"));
    QCOMPARE(QString::fromStdString(r.outcomes[2].reason), QStringLiteral("worker crashed"));
    QVERIFY2(QString::fromStdString(r.outcomes[3].reason).startsWith("timeout"), r.outcomes[3].reason.c_str());
    QVERIFY(r.outcomes[3].wallS < 10); // killed, not waited for
    QVERIFY2(QString::fromStdString(r.outcomes[4].reason).startsWith("garbled"), r.outcomes[4].reason.c_str());
    QVERIFY(r.outcomes[5].configError);
    QVERIFY2(QString::fromStdString(r.outcomes[5].reason).contains("unknown grounder"), r.outcomes[5].reason.c_str());
    for (const auto& out : r.outcomes) QCOMPARE(out.task, std::string("bottle"));
    // Bytes that are not UTF-8 in a worker's words still make a result that saves.
    BenchResult table;
    table.settings.tasks = {"bottle"};
    table.settings.episodes = 6;
    table.outcomes = r.outcomes;
    QVERIFY(QByteArray::fromStdString(benchResultJson(table)).contains("unknown grounder"));
  }

  void aWorkerThatCannotStartIsAnOutcomeToo() {
    WorkerPoolOptions o;
    o.program = "/nonexistent/adarpg";
    const WorkerPoolResult r = runWorkerPool({{"bottle", 0, 0}}, o);
    QCOMPARE(int(r.outcomes.size()), 1);
    QVERIFY(!r.outcomes[0].success);
    QVERIFY2(QString::fromStdString(r.outcomes[0].reason).startsWith("worker did not start"),
             r.outcomes[0].reason.c_str());
  }

  void shardsMergeIntoTheWholeTable() {
    const std::vector<int> wins = {1, 0, 1, 1};
    const BenchResult merged = mergeBenchResults({shard(1, 2, wins), shard(0, 2, wins)});
    const auto table = summarize(merged);
    QCOMPARE(table.at("bottle").episodes, 4);
    QCOMPARE(table.at("bottle").successes, 3);
    QCOMPARE(table.at("bottle").rate, 0.75);
    QCOMPARE(table.at("bottle").failures.at("cap lift (m) not above 0.025"), 1);
    // The JSON form reads back to the same table.
    const BenchResult again = benchResultFromJson(benchResultJson(merged), "merged.json");
    QCOMPARE(summarize(again).at("bottle").successes, 3);
  }

  void shardsThatDoNotBelongTogetherAreRefused() {
    const std::vector<int> wins = {1, 1, 1, 1};
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins)}));                    // shard 1 missing
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), shard(0, 2, wins)})); // twice
    BenchResult other = shard(1, 2, wins);
    other.settings.variant = "no-prompt";
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), other}));
    QVERIFY_THROWS_EXCEPTION(Error, benchResultFromJson("{\"not\": \"a result\"", "broken.json"));
    // A shard's episodes must be its own, each once: edited or repeated lists would change the rates.
    BenchResult emptied = shard(1, 2, wins);
    emptied.outcomes.clear();
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), emptied}));
    BenchResult doubled = shard(1, 2, wins);
    doubled.outcomes.push_back(doubled.outcomes.front());
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), doubled}));
    BenchResult relabelled = shard(0, 2, wins);
    relabelled.settings.shardIndex = 1;
    relabelled.shardsMerged = {1};
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), relabelled}));
    BenchResult reseeded = shard(1, 2, wins);
    reseeded.outcomes.front().seed = 7;
    QVERIFY_THROWS_EXCEPTION(Error, mergeBenchResults({shard(0, 2, wins), reseeded}));
  }

  void moreShardsThanEpisodesStillMerge() {
    // 4 episodes over 6 shards: shards 4 and 5 run nothing and name no backend.
    const std::vector<int> wins = {1, 0, 1, 1};
    std::vector<BenchResult> shards;
    for (int i = 0; i < 6; ++i) {
      shards.push_back(shard(i, 6, wins));
      if (shards.back().outcomes.empty()) shards.back().backends.clear();
    }
    QVERIFY(shards[4].outcomes.empty() && shards[5].outcomes.empty());
    const auto table = summarize(mergeBenchResults(shards));
    QCOMPARE(table.at("bottle").episodes, 4);
    QCOMPARE(table.at("bottle").successes, 3);
  }

  void repeatsSplitTheSeedsIntoGroups() {
    QCOMPARE(repeatGroup(0, 10, 2), 0);
    QCOMPARE(repeatGroup(9, 10, 2), 1);
    BenchSettings s;
    s.tasks = {"bottle"};
    s.episodes = 3;
    s.repeats = 4;
    QVERIFY_THROWS_EXCEPTION(Error, benchJobs(s));
  }
};

QTEST_GUILESS_MAIN(TestBench)
#include "test_bench.moc"
