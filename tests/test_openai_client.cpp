// The OpenAI-compatible client with the real libcurl transport against a loopback server:
// success, retries (429 with Retry-After, 5xx), timeouts, malformed and truncated replies,
// quota, bad key, refusal, no code, cancellation; the response store keeps no key.
#include "tests/CancelAfter.h"
#include "tests/LoopbackLlmServer.h"

#include "core/reasoning/CodeBlocks.h"
#include "core/reasoning/LlmError.h"
#include "core/reasoning/OpenAiClient.h"
#include "core/geometry/FramePng.h"
#include "core/reasoning/OpenAiReasoner.h"
#include "core/reasoning/ResponseStore.h"
#include "core/reasoning/RetryPolicy.h"

#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include <nlohmann/json.hpp>

#include <atomic>
#include <thread>

using namespace adarpg;
using adarpg::test::LoopbackLlmServer;
using adarpg::test::ScriptedReply;

namespace {

const char* kKey = "sk-test-LOOPBACK-do-not-leak-0123456789";

LlmSettings settingsFor(const LoopbackLlmServer& server) {
  LlmSettings s;
  s.baseUrl = server.baseUrl().toStdString();
  s.model = "gpt-4o";
  s.apiKey = kKey;
  s.requestTimeoutS = 10;
  s.connectTimeoutS = 5;
  s.retry.initialDelayS = 0.05; // keep the backoff short; Retry-After is what is timed
  s.retry.maxDelayS = 0.2;
  return s;
}

ChatRequest textRequest() {
  ChatRequest r;
  r.stage = "describe";
  r.system = "You describe parts.";
  r.user = "open the bottle";
  return r;
}

Frame tinyFrame() {
  Frame f;
  f.width = 8;
  f.height = 6;
  f.rgb.assign(std::size_t(f.width) * f.height * 3, 120);
  return f;
}

// Runs `call` and returns the LlmError it throws (fails the test when it does not).
template <typename F>
std::optional<LlmError> failureOf(F call) {
  try {
    call();
  } catch (const LlmError& e) {
    return e;
  }
  return std::nullopt;
}

quint16 closedPort() {
  QTcpServer s;
  s.listen(QHostAddress::LocalHost, 0);
  const quint16 p = s.serverPort();
  s.close();
  return p;
}

const std::string
    kDescription = "PART: bottle cap\n"
                   "DESCRIPTION: A plastic bottle stands on the table next to a robot arm. The functional part is the "
                   "screw cap on top of the bottle, which must be turned and lifted off. Ignore the robot arm and the "
                   "bottle body.";

const std::string kCodeReply = "I will grasp the cap, turn it and pull once it gives.\n\n```python\n"
                               "grasped = grasp_part()\n"
                               "turns = 0\n"
                               "while grasped and turns < 3 and rotate_part(clockwise=False):\n"
                               "    turns += 1\n"
                               "log(f'turned {turns}')\n"
                               "```\n";

} // namespace

class TestOpenAiClient : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void success() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::ok("PART: cap\nDESCRIPTION: The cap."));
    OpenAiClient client(settingsFor(server));
    ChatRequest r = textRequest();
    const std::string png = framePng(tinyFrame(), "describe");
    r.imagePng = png;
    const ChatReply reply = client.complete(r);
    QCOMPARE(reply.content, std::string("PART: cap\nDESCRIPTION: The cap."));
    QCOMPARE(reply.model, std::string("gpt-4o-2024-08-06"));
    QCOMPARE(client.lastAttempts(), 1);

    const auto reqs = server.requests();
    QCOMPARE(int(reqs.size()), 1);
    QCOMPARE(reqs[0].method, QByteArray("POST"));
    QCOMPARE(reqs[0].path, QByteArray("/v1/chat/completions"));
    QCOMPARE(reqs[0].headers.at("authorization"), std::string("Bearer ") + kKey);
    QCOMPARE(reqs[0].headers.at("content-type"), std::string("application/json"));
    const auto body = nlohmann::json::parse(reqs[0].body.toStdString());
    QCOMPARE(body["model"].get<std::string>(), std::string("gpt-4o"));
    QCOMPARE(body["temperature"].get<double>(), 0.0);
    QCOMPARE(body["max_tokens"].get<int>(), 2048);
    QCOMPARE(body["messages"][0]["role"].get<std::string>(), std::string("system"));
    QCOMPARE(body["messages"][0]["content"].get<std::string>(), r.system);
    const auto& parts = body["messages"][1]["content"];
    QCOMPARE(parts[0]["type"].get<std::string>(), std::string("text"));
    QCOMPARE(parts[0]["text"].get<std::string>(), r.user);
    QCOMPARE(parts[1]["type"].get<std::string>(), std::string("image_url"));
    const std::string url = parts[1]["image_url"]["url"].get<std::string>();
    const std::string prefix = "data:image/png;base64,";
    QVERIFY(url.rfind(prefix, 0) == 0);
    QCOMPARE(QByteArray::fromBase64(QByteArray::fromStdString(url.substr(prefix.size()))).toStdString(), png);
    QVERIFY(png.rfind("\x89PNG", 0) == 0);
  }

  void rateLimitWithRetryAfterThenSuccess() {
    LoopbackLlmServer server;
    ScriptedReply limited = LoopbackLlmServer::error(429, "Rate limit reached for gpt-4o", "requests",
                                                     "rate_limit_exceeded");
    limited.headers = {{"Retry-After", "1"}};
    server.enqueue(limited);
    server.enqueue(LoopbackLlmServer::ok("fine"));
    OpenAiClient client(settingsFor(server));
    QElapsedTimer t;
    t.start();
    QCOMPARE(client.complete(textRequest()).content, std::string("fine"));
    QCOMPARE(client.lastAttempts(), 2);
    QVERIFY2(t.elapsed() >= 950, "Retry-After: 1 was not honoured");
    QVERIFY(t.elapsed() < 5000);
  }

  void retryAfterMsComesFirst() {
    LoopbackLlmServer server;
    ScriptedReply limited = LoopbackLlmServer::error(429, "slow down", "requests", "rate_limit_exceeded");
    limited.headers = {{"retry-after-ms", "150"}, {"Retry-After", "30"}};
    server.enqueue(limited);
    server.enqueue(LoopbackLlmServer::ok("fine"));
    OpenAiClient client(settingsFor(server));
    QElapsedTimer t;
    t.start();
    QCOMPARE(client.complete(textRequest()).content, std::string("fine"));
    QVERIFY(t.elapsed() >= 140);
    QVERIFY2(t.elapsed() < 5000, "retry-after-ms should win over Retry-After");
  }

  void serverErrorThenSuccess() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::error(500, "The server had an error", "server_error"));
    server.enqueue(LoopbackLlmServer::ok("fine"));
    OpenAiClient client(settingsFor(server));
    QCOMPARE(client.complete(textRequest()).content, std::string("fine"));
    QCOMPARE(client.lastAttempts(), 2);
  }

  void retriesAreBounded() {
    LoopbackLlmServer server;
    for (int i = 0; i < 3; ++i) server.enqueue(LoopbackLlmServer::error(503, "overloaded", "server_error"));
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Server);
    QCOMPARE(client.lastAttempts(), 3); // the first try and two retries
    QCOMPARE(int(server.requests().size()), 3);
    QVERIFY2(QString(e->what()).contains("HTTP 503") && QString(e->what()).contains("3 attempts"), e->what());
    QCOMPARE(e->stage(), std::string("describe"));

    // A rate limit that never lifts ends as a rate-limit error, not as a server error.
    ScriptedReply limited = LoopbackLlmServer::error(429, "Rate limit reached", "requests", "rate_limit_exceeded");
    limited.headers = {{"retry-after-ms", "20"}};
    for (int i = 0; i < 3; ++i) server.enqueue(limited);
    const auto e2 = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e2);
    QCOMPARE(e2->failure(), LlmFailure::RateLimit);
    QVERIFY2(QString(e2->what()).contains("rate limited (HTTP 429) after 3 attempts"), e2->what());
  }

  void timeout() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::hanging());
    server.enqueue(LoopbackLlmServer::hanging());
    LlmSettings s = settingsFor(server);
    s.requestTimeoutS = 0.5;
    s.retry.maxRetries = 1;
    OpenAiClient client(s);
    QElapsedTimer t;
    t.start();
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Timeout);
    QCOMPARE(client.lastAttempts(), 2); // timeouts are retried like the official client does
    QVERIFY(t.elapsed() < 5000);
    QVERIFY2(QString(e->what()).contains("no reply") && QString(e->what()).contains("--llm-timeout"), e->what());
  }

  void malformedJson() {
    LoopbackLlmServer server;
    ScriptedReply bad;
    bad.body = "{\"id\": \"chatcmpl-1\", \"choices\": [";
    server.enqueue(bad);
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Malformed);
    QCOMPARE(client.lastAttempts(), 1);
    QVERIFY2(QString(e->what()).contains("not JSON"), e->what());

    ScriptedReply notChat;
    notChat.body = "{\"object\": \"list\", \"data\": []}";
    server.enqueue(notChat);
    const auto e2 = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e2 && e2->failure() == LlmFailure::Malformed);
  }

  void insufficientQuotaIsNotRetried() {
    LoopbackLlmServer server;
    server.enqueue(
        LoopbackLlmServer::error(429, "You exceeded your current quota, please check your plan and billing details.",
                                 "insufficient_quota", "insufficient_quota"));
    server.enqueue(LoopbackLlmServer::ok("must not be reached"));
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Quota);
    QCOMPARE(int(server.requests().size()), 1);
    QVERIFY2(QString(e->what()).contains("quota") && QString(e->what()).contains("billing"), e->what());
  }

  void badKeyIsNotRetried() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::error(
        401, std::string("Incorrect API key provided: ") + kKey + ". You can find your API key at ...",
        "invalid_request_error", "invalid_api_key"));
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::BadKey);
    QCOMPARE(int(server.requests().size()), 1);
    QVERIFY2(QString(e->what()).contains("OPENAI_API_KEY"), e->what());
    QVERIFY2(!QString(e->what()).contains(kKey), "the key appeared in the message");
  }

  void clientErrorsAreNotRetried_data() {
    QTest::addColumn<int>("status");
    QTest::addColumn<int>("failure");
    QTest::newRow("400") << 400 << int(LlmFailure::BadRequest);
    QTest::newRow("403") << 403 << int(LlmFailure::Forbidden);
    QTest::newRow("404") << 404 << int(LlmFailure::NotFound);
  }
  void clientErrorsAreNotRetried() {
    QFETCH(int, status);
    QFETCH(int, failure);
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::error(status, "no", "invalid_request_error"));
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(int(e->failure()), failure);
    QCOMPARE(int(server.requests().size()), 1);
  }

  void truncatedReply() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::ok("```python\ngrasp_part()\nwhile rot", "length"));
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Truncated);
    QVERIFY2(QString(e->what()).contains("finish_reason: length"), e->what());
  }

  void refusal() {
    LoopbackLlmServer server;
    ScriptedReply r;
    r.body = LoopbackLlmServer::chatCompletion({}, "stop", "I'm sorry, I can't help with that.");
    server.enqueue(r);
    OpenAiClient client(settingsFor(server));
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Refusal);
    QVERIFY2(QString(e->what()).contains("refused"), e->what());
  }

  void unreachable() {
    LlmSettings s;
    s.baseUrl = "http://127.0.0.1:" + std::to_string(closedPort()) + "/v1";
    s.retry.maxRetries = 1;
    s.retry.initialDelayS = 0.01;
    OpenAiClient client(s);
    const auto e = failureOf([&] { client.complete(textRequest()); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Unreachable);
    QCOMPARE(client.lastAttempts(), 2);
    QVERIFY2(QString(e->what()).contains("cannot reach http://127.0.0.1:"), e->what());
  }

  void replyWithoutCodeBlock() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::ok("To open the bottle, grasp the cap and turn it until it comes off."));
    OpenAiReasonerConfig cfg;
    cfg.llm = settingsFor(server);
    OpenAiReasoner reasoner(cfg);
    const auto e = failureOf([&] { reasoner.writePolicy("open the bottle", {"the cap", "cap"}); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::NoCode);
    QCOMPARE(e->stage(), std::string("plan"));
    QVERIFY2(QString(e->what()).contains("no fenced Python code block"), e->what());
  }

  void cancellationDuringTransfer() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::hanging());
    LlmSettings s = settingsFor(server);
    s.requestTimeoutS = 30;
    OpenAiClient client(s);
    QElapsedTimer t;
    std::optional<LlmError> e;
    {
      const CancelAfter cancel(std::chrono::milliseconds(300));
      client.setCancel(cancel.cancelled());
      t.start();
      e = failureOf([&] { client.complete(textRequest()); });
    }
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::Cancelled);
    QVERIFY2(t.elapsed() < 3000, "cancelling took too long");
  }

  void cancellationDuringBackoff() {
    LoopbackLlmServer server;
    ScriptedReply limited = LoopbackLlmServer::error(429, "slow down", "requests", "rate_limit_exceeded");
    limited.headers = {{"Retry-After", "20"}};
    server.enqueue(limited);
    OpenAiClient client(settingsFor(server));
    QElapsedTimer t;
    std::optional<LlmError> e;
    {
      const CancelAfter cancel(std::chrono::milliseconds(300));
      client.setCancel(cancel.cancelled());
      t.start();
      e = failureOf([&] { client.complete(textRequest()); });
    }
    QVERIFY(e && e->failure() == LlmFailure::Cancelled);
    QVERIFY(t.elapsed() < 3000);
    QCOMPARE(int(server.requests().size()), 1);
  }

  void recordThenReplayKeepsNoKey() {
    QTemporaryDir store;
    QVERIFY(store.isValid());
    std::string description, code;
    {
      LoopbackLlmServer server;
      server.enqueue(LoopbackLlmServer::ok(kDescription));
      server.enqueue(LoopbackLlmServer::ok(kCodeReply));
      OpenAiReasonerConfig cfg;
      cfg.llm = settingsFor(server);
      cfg.mode = LlmMode::Record;
      cfg.storeDir = store.path().toStdString();
      OpenAiReasoner reasoner(cfg);
      QCOMPARE(reasoner.name(), std::string("openai:gpt-4o"));
      const PartDescription d = reasoner.describePart(tinyFrame(), "open the bottle");
      QCOMPARE(d.partName, std::string("bottle cap"));
      QVERIFY(QString::fromStdString(d.text).startsWith("A plastic bottle"));
      QVERIFY(!QString::fromStdString(d.text).contains("PART"));
      const PolicyCode c = reasoner.writePolicy("open the bottle", d);
      QVERIFY(QString::fromStdString(c.code).startsWith("grasped = grasp_part()\n"));
      QVERIFY(!QString::fromStdString(c.code).contains("```"));
      description = d.text;
      code = c.code;
      QCOMPARE(int(server.requests().size()), 2);
      // The code request carries the description and the instruction.
      const std::string second = server.requests()[1].body.toStdString();
      QVERIFY(second.find("open the bottle") != std::string::npos);
      QVERIFY(second.find("screw cap on top") != std::string::npos);
    }
    // Every stored file: no key, no header, images only by hash.
    int files = 0;
    for (QDirIterator it(store.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
      QFile f(it.next());
      QVERIFY(f.open(QIODevice::ReadOnly));
      const QByteArray text = f.readAll();
      QVERIFY2(!text.contains(kKey), "the key was stored");
      QVERIFY2(!text.contains("sk-test"), "part of the key was stored");
      QVERIFY(!text.toLower().contains("authorization"));
      QVERIFY(!text.contains("iVBORw0KGgo")); // the base64 PNG signature: no image bytes
      ++files;
    }
    QCOMPARE(files, 2);

    // Replay: no server at all (a closed port), identical answers.
    OpenAiReasonerConfig cfg;
    cfg.llm.baseUrl = "http://127.0.0.1:" + std::to_string(closedPort()) + "/v1";
    cfg.llm.model = "gpt-4o";
    cfg.llm.apiKey = kKey; // must not change the request and so the key of the reply
    cfg.mode = LlmMode::Replay;
    cfg.storeDir = store.path().toStdString();
    OpenAiReasoner replay(cfg);
    QCOMPARE(replay.name(), std::string("replay:gpt-4o"));
    const PartDescription d = replay.describePart(tinyFrame(), "open the bottle");
    QCOMPARE(d.text, description);
    QCOMPARE(replay.writePolicy("open the bottle", d).code, code);

    // A request never recorded is refused, not sent.
    const auto e = failureOf([&] { replay.describePart(tinyFrame(), "open the safe"); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::NotRecorded);
    QVERIFY2(QString(e->what()).contains("--llm-mode record"), e->what());
  }

  void missingKeyForARemoteServer() {
    OpenAiReasonerConfig cfg;
    cfg.llm.baseUrl = "https://api.openai.com/v1"; // never contacted: the constructor refuses
    const auto e = failureOf([&] { OpenAiReasoner r(cfg); });
    QVERIFY(e);
    QCOMPARE(e->failure(), LlmFailure::MissingKey);
    QVERIFY2(QString(e->what()).contains("OPENAI_API_KEY"), e->what());
    cfg.llm.baseUrl = "http://localhost:11434/v1"; // a local server needs no key
    OpenAiReasoner local(cfg);
    cfg.mode = LlmMode::Replay; // nor does replaying, but it needs a store
    QVERIFY_THROWS_EXCEPTION(Error, OpenAiReasoner{cfg});
  }

  void retryRules() {
    const HeaderMap none;
    for (long s : {408L, 409L, 429L, 500L, 502L, 503L, 504L}) QVERIFY(shouldRetryStatus(s, none, ""));
    for (long s : {400L, 401L, 403L, 404L, 422L}) QVERIFY(!shouldRetryStatus(s, none, ""));
    QVERIFY(!shouldRetryStatus(429, none, "insufficient_quota"));
    QVERIFY(!shouldRetryStatus(500, {{"x-should-retry", "false"}}, ""));
    QVERIFY(shouldRetryStatus(400, {{"x-should-retry", "true"}}, ""));

    RetryPolicy p;
    QCOMPARE(retryDelaySeconds(none, 0, 0.0, p), 0.5);
    QCOMPARE(retryDelaySeconds(none, 0, 1.0, p), 0.375);
    QCOMPARE(retryDelaySeconds(none, 2, 0.0, p), 2.0);
    QCOMPARE(retryDelaySeconds(none, 10, 0.0, p), 8.0);
    QCOMPARE(retryDelaySeconds({{"retry-after", "3"}}, 0, 0.5, p), 3.0);
    QCOMPARE(retryDelaySeconds({{"retry-after-ms", "250"}, {"retry-after", "3"}}, 0, 0.5, p), 0.25);
    QCOMPARE(retryDelaySeconds({{"retry-after", "600"}}, 0, 0.0, p), 0.5); // too long: backoff
    QCOMPARE(retryDelaySeconds({{"retry-after", "soon"}}, 1, 0.0, p), 1.0);
    const QString inTenSeconds = QDateTime::currentDateTimeUtc().addSecs(10).toString(Qt::RFC2822Date);
    const double fromDate = retryAfterSeconds({{"retry-after", inTenSeconds.toStdString()}});
    QVERIFY2(fromDate > 8 && fromDate <= 10.5, qPrintable(QString::number(fromDate)));
  }

  void endpoints() {
    LlmSettings s;
    s.baseUrl = "http://localhost:11434/v1/";
    QCOMPARE(OpenAiClient(s).endpoint(), std::string("http://localhost:11434/v1/chat/completions"));
    s.baseUrl = "https://res.openai.azure.com/openai/deployments/gpt4o?api-version=2024-10-21";
    QCOMPARE(
        OpenAiClient(s).endpoint(),
        std::string("https://res.openai.azure.com/openai/deployments/gpt4o/chat/completions?api-version=2024-10-21"));
    s.baseUrl = "http://127.0.0.1:8000/v1/chat/completions";
    QCOMPARE(OpenAiClient(s).endpoint(), std::string("http://127.0.0.1:8000/v1/chat/completions"));
    QVERIFY(isLoopbackUrl("http://127.0.0.1:8000/v1"));
    QVERIFY(isLoopbackUrl("http://127.3.2.1/v1"));
    QVERIFY(isLoopbackUrl("http://localhost:11434/v1"));
    QVERIFY(isLoopbackUrl("http://[::1]:8080/v1"));
    QVERIFY(!isLoopbackUrl("https://api.openai.com/v1"));
    QVERIFY(!isLoopbackUrl("http://127.0.0.1.example.com/v1"));
    QVERIFY(!isLoopbackUrl("http://10.0.0.1/v1"));
  }

  void codeBlocks() {
    QCOMPARE(*extractPythonCode("Plan:\n```python\nx = 1\n```\n"), std::string("x = 1\n"));
    QCOMPARE(*extractPythonCode("```py\nx = 2\n```"), std::string("x = 2\n"));
    QCOMPARE(*extractPythonCode("~~~python\nx = 3\n~~~\n"), std::string("x = 3\n"));
    QCOMPARE(*extractPythonCode("```\nx = 4\n```\n"), std::string("x = 4\n"));
    QCOMPARE(*extractPythonCode("```json\n{}\n```\n```python\nx = 5\n```\n"), std::string("x = 5\n"));
    QCOMPARE(*extractPythonCode("```python\na = 1\n```\ntext\n```python\nb = 2\nc = 3\n```\n"),
             std::string("b = 2\nc = 3\n"));
    QCOMPARE(*extractPythonCode("```python\r\nx = 6\r\n```\r\n"), std::string("x = 6\n"));
    QCOMPARE(*extractPythonCode("````python\ns = '```'\n````\n"), std::string("s = '```'\n"));
    QCOMPARE(*extractPythonCode("```python\nx = 7\n"), std::string("x = 7\n")); // left open
    QVERIFY(!extractPythonCode("grasp the cap and turn it"));
    QVERIFY(!extractPythonCode("```json\n{\"a\": 1}\n```"));
    QVERIFY(!extractPythonCode("```python\n\n```"));
  }

  void partDescriptions() {
    PartDescription d = parsePartDescription(
        "**PART:** lid handle\n**DESCRIPTION:** The upper handle.\nNot the pot's.");
    QCOMPARE(d.partName, std::string("lid handle"));
    QCOMPARE(d.text, std::string("The upper handle. Not the pot's."));
    d = parsePartDescription("The cap on top of the bottle.");
    QCOMPARE(d.text, std::string("The cap on top of the bottle."));
    QCOMPARE(d.partName, std::string("part"));
  }
};

QTEST_GUILESS_MAIN(TestOpenAiClient)
#include "test_openai_client.moc"
