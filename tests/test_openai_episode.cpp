// A full bottle episode with --reasoner openai against a loopback server that answers like
// GPT-4o (a description, then prose and a fenced Python block), recorded; then the same
// episode replayed from the store with no server at all gives the identical record.
#include "tests/CancelAfter.h"
#include "tests/LoopbackLlmServer.h"

#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeJson.h"

#include <QDirIterator>
#include <QFile>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

using namespace adarpg;
using adarpg::test::LoopbackLlmServer;
using adarpg::test::ReceivedRequest;
using adarpg::test::ScriptedReply;

namespace {

const char* kKey = "sk-test-EPISODE-never-stored-9876543210";

const std::string
    kDescription = "PART: bottle cap\n"
                   "DESCRIPTION: The image shows a bottle standing upright on a table next to a robot arm. The "
                   "functional part is the screw cap on top of the bottle, a short cylinder that must be unscrewed "
                   "and lifted off. Ignore the robot arm and the bottle body below the cap.";

std::string policyReply() {
  QFile f(QStringLiteral(":/policies/bottle.py"));
  f.open(QIODevice::ReadOnly);
  return "The cap's turning direction and thread length are unknown, so the code tries a direction, "
         "switches if it fails, and pulls with a probability that grows with the turns.\n\n```python\n" +
         f.readAll().toStdString() + "```\n\nThis keeps every action bounded.";
}

// Like GPT-4o: the request with an image is the part description, the other one the code.
ScriptedReply answer(const ReceivedRequest& r) {
  const auto body = nlohmann::json::parse(r.body.toStdString(), nullptr, false);
  const bool withImage = r.body.contains("\"image_url\"");
  if (body.is_discarded()) return LoopbackLlmServer::error(400, "bad JSON", "invalid_request_error");
  return LoopbackLlmServer::ok(withImage ? kDescription : policyReply());
}

BackendChoice openAiChoice(const std::string& baseUrl, const std::string& mode, const QString& store) {
  BackendChoice c;
  c.reasoner = "openai";
  c.llm.baseUrl = baseUrl;
  c.llm.model = "gpt-4o";
  c.llm.mode = mode;
  c.llm.storeDir = store.toStdString();
  c.llm.timeoutS = 20;
  return c;
}

// The record minus what legitimately differs between two runs: timings, and the labels that
// say where the reasoner's answers came from.
nlohmann::json comparable(const EpisodeRecord& r) {
  nlohmann::json j = nlohmann::json::parse(episodeJson(r));
  j.erase("stages");
  j["backends"].erase("reasoner");
  j["backends"].erase("policy");
  j.erase("policy_source");
  for (auto& c : j["primitive_calls"]) c.erase("ms");
  for (auto& x : j["exchanges"]) {
    if (x.value("stage", "") != "ground") x.erase("backend");
    x.erase("latency_ms");
  }
  return j;
}

} // namespace

class TestOpenAiEpisode : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void initTestCase() { qputenv("OPENAI_API_KEY", kKey); }
  void cleanupTestCase() { qunsetenv("OPENAI_API_KEY"); }

  void recordThenReplayTheSameEpisode() {
    QTemporaryDir store;
    QVERIFY(store.isValid());
    EpisodeConfig cfg;
    cfg.seed = 0;

    nlohmann::json recorded;
    {
      LoopbackLlmServer server;
      server.setResponder(answer);
      sim::SimScene scene("bottle", 0);
      Episode ep(scene, makeBackends(openAiChoice(server.baseUrl().toStdString(), "record", store.path())), cfg);
      ep.runToEnd();
      const EpisodeRecord& r = ep.record();
      QVERIFY2(r.error.empty(), (r.errorStage + ": " + r.error).c_str());
      QCOMPARE(r.backends.at("reasoner"), std::string("openai:gpt-4o"));
      QCOMPARE(r.codeSource, std::string("openai:gpt-4o"));
      QVERIFY(QString::fromStdString(r.description.text).startsWith("The image shows a bottle"));
      QCOMPARE(r.description.partName, std::string("bottle cap"));
      QVERIFY(QString::fromStdString(r.code.code).startsWith("# Adaptive bottle opening"));
      QVERIFY(!r.skillEvents.empty());
      QVERIFY2(r.success(), episodeJson(r, 1).c_str());
      const auto reqs = server.requests();
      QCOMPARE(int(reqs.size()), 2);
      QCOMPARE(reqs[0].headers.at("authorization"), std::string("Bearer ") + kKey);
      QVERIFY(reqs[0].body.contains("data:image/png;base64,"));
      QVERIFY(!reqs[1].body.contains("image_url"));
      // Who answered and what it cost, from the reply's model and usage fields.
      int withUsage = 0;
      for (const TextExchange& x : r.exchanges) {
        if (x.stage != "describe" && x.stage != "plan") continue;
        ++withUsage;
        QCOMPARE(x.model, std::string("gpt-4o-2024-08-06"));
        QCOMPARE(x.promptTokens, 1200);
        QCOMPARE(x.completionTokens, 300);
        QVERIFY(x.latencyMs >= 0);
      }
      QCOMPARE(withUsage, 2);
      const nlohmann::json j = nlohmann::json::parse(episodeJson(r));
      QCOMPARE(j["exchanges"][0].value("prompt_tokens", -1), 1200);
      const EpisodeRecord back = episodeFromJson(episodeJson(r)); // a record folder keeps them
      QCOMPARE(back.exchanges.front().completionTokens, 300);
      QCOMPARE(back.exchanges.front().model, std::string("gpt-4o-2024-08-06"));
      recorded = comparable(r);
    }

    int files = 0;
    for (QDirIterator it(store.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext(); ++files) {
      QFile f(it.next());
      QVERIFY(f.open(QIODevice::ReadOnly));
      QVERIFY2(!f.readAll().contains(kKey), "the key was stored");
    }
    QCOMPARE(files, 2);

    // Replay: the server is gone, and the port given points at nothing.
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    const std::string nowhere = "http://127.0.0.1:" + std::to_string(probe.serverPort()) + "/v1";
    probe.close();
    sim::SimScene scene("bottle", 0);
    Episode ep(scene, makeBackends(openAiChoice(nowhere, "replay", store.path())), cfg);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QVERIFY2(r.error.empty(), (r.errorStage + ": " + r.error).c_str());
    QCOMPARE(r.backends.at("reasoner"), std::string("replay:gpt-4o"));
    const nlohmann::json replayed = comparable(r);
    if (replayed != recorded) {
      qWarning("recorded: %s", recorded.dump(1).c_str());
      qWarning("replayed: %s", replayed.dump(1).c_str());
    }
    QVERIFY2(replayed == recorded, "the replayed episode differs from the recorded one");
    qInfo("record and replay: identical records (%d skill calls, success %s)", int(r.skillEvents.size()),
          r.success() ? "yes" : "no");
  }

  void noAnswerMeansTheEpisodeCouldNotRun() {
    // An unreachable server gives no plan at all: the episode could not run (the CLI exits non-zero).
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost, 0);
    const std::string nowhere = "http://127.0.0.1:" + std::to_string(probe.serverPort()) + "/v1";
    probe.close();
    BackendChoice c = openAiChoice(nowhere, "live", {});
    c.llm.maxRetries = 0;
    sim::SimScene scene("bottle", 0);
    Episode down(scene, makeBackends(c), EpisodeConfig{});
    down.runToEnd();
    QCOMPARE(QString::fromStdString(down.record().errorStage), QString("describe"));
    QVERIFY(down.record().infrastructureFailure);

    // A model that answers without code has answered: the episode ran, and failed.
    LoopbackLlmServer server;
    server.setResponder([](const ReceivedRequest& r) {
      return LoopbackLlmServer::ok(r.body.contains("\"image_url\"") ? kDescription : std::string("I would turn it."));
    });
    sim::SimScene scene2("bottle", 0);
    Episode noCode(scene2, makeBackends(openAiChoice(server.baseUrl().toStdString(), "live", {})), EpisodeConfig{});
    noCode.runToEnd();
    QCOMPARE(QString::fromStdString(noCode.record().errorStage), QString("plan"));
    QVERIFY(!noCode.record().infrastructureFailure);
    QVERIFY(noCode.record().verdict.has_value() && !noCode.record().success());
  }

  // The episode's cancel (the console's Stop, its window closing) reaches the language-model
  // call: a server that never answers does not hold the describe stage for its timeouts.
  void aCancelEndsAWaitingModelCall() {
    LoopbackLlmServer server;
    server.setResponder([](const ReceivedRequest&) { return LoopbackLlmServer::hanging(); });
    BackendChoice c = openAiChoice(server.baseUrl().toStdString(), "live", {});
    c.llm.timeoutS = 60;
    c.llm.maxRetries = 2;
    sim::SimScene scene("bottle", 0);
    Episode episode(scene, makeBackends(c), EpisodeConfig{});
    QVERIFY(episode.step()); // capture
    QElapsedTimer t;
    {
      const CancelAfter cancel(std::chrono::milliseconds(300));
      episode.setCancel(cancel.cancelled());
      t.start();
      episode.step(); // describe, cancelled
    }
    QVERIFY2(t.elapsed() < 5000, qPrintable(QString::number(t.elapsed())));
    QCOMPARE(QString::fromStdString(episode.record().errorStage), QString("describe"));
    QVERIFY2(QString::fromStdString(episode.record().error).contains("cancelled"), episode.record().error.c_str());
  }

  void configurationErrorsAreClear() {
    qunsetenv("OPENAI_API_KEY");
    BackendChoice c = openAiChoice("https://api.openai.com/v1", "live", {});
    try {
      makeBackends(c);
      QFAIL("a missing key for a remote server was accepted");
    } catch (const Error& e) {
      QVERIFY2(QString(e.what()).contains("OPENAI_API_KEY"), e.what());
    }
    c = openAiChoice("http://127.0.0.1:9/v1", "replay", {});
    QVERIFY_THROWS_EXCEPTION(Error, makeBackends(c)); // replay without a store
    c = openAiChoice("http://127.0.0.1:9/v1", "sometimes", {});
    QVERIFY_THROWS_EXCEPTION(Error, makeBackends(c));
    qputenv("OPENAI_API_KEY", kKey);
  }
};

QTEST_GUILESS_MAIN(TestOpenAiEpisode)
#include "test_openai_episode.moc"
