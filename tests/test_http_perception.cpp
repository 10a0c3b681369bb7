// The Grounded-SAM HTTP backend with the real libcurl transport against a loopback server:
// the request it sends, boxes and masks it returns, retries on 5xx and timeouts, and clear
// errors on 4xx, refusals and malformed replies.
#include "tests/CancelAfter.h"
#include "tests/LoopbackLlmServer.h"

#include "core/common/Error.h"
#include "core/perception/HttpPerception.h"

#include <QBuffer>
#include <QImage>
#include <QtTest>

#include <nlohmann/json.hpp>

using namespace adarpg;
using adarpg::test::LoopbackLlmServer;
using adarpg::test::ScriptedReply;
using nlohmann::json;

namespace {

const int W = 64, H = 48;

Frame frame() {
  Frame f;
  f.width = W, f.height = H;
  f.rgb.resize(std::size_t(W) * H * 3);
  for (std::size_t i = 0; i < f.rgb.size(); ++i) f.rgb[i] = std::uint8_t((i * 7) % 251);
  f.depth.assign(std::size_t(W) * H, 0.5f);
  return f;
}

/// A mask PNG, white inside [x0, x1) x [y0, y1).
std::string maskPng(int x0, int y0, int x1, int y1, int w = W, int h = H) {
  QImage img(w, h, QImage::Format_Grayscale8);
  img.fill(0);
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) img.scanLine(v)[u] = 255;
  QByteArray png;
  QBuffer buf(&png);
  buf.open(QIODevice::WriteOnly);
  img.save(&buf, "PNG");
  return png.toBase64().toStdString();
}

ScriptedReply reply(const json& body, int status = 200) {
  ScriptedReply r;
  r.status = status;
  r.headers = {{"Content-Type", "application/json"}};
  r.body = QByteArray::fromStdString(body.dump());
  return r;
}

json twoDetections() {
  return {{"success", true},
          {"bboxes", {{30, 10, 50, 30}, {5, 5, 20, 40}}},
          {"masks", {maskPng(32, 12, 48, 28), maskPng(6, 6, 19, 39)}},
          {"phrases", {"knob", "handle"}},
          {"scores", {0.41, 0.87}}};
}

HttpPerceptionConfig configFor(const LoopbackLlmServer& s) {
  HttpPerceptionConfig c;
  c.url = "http://127.0.0.1:" + std::to_string(s.port()) + "/";
  c.token = "grounder-token-123";
  c.timeoutS = 5;
  c.retryDelayS = 0.05;
  return c;
}

QString errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return QString::fromStdString(e.stage() + ": " + e.what());
  }
  return {};
}

} // namespace

class TestHttpPerception : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void groundsAndSegments() {
    LoopbackLlmServer server;
    server.enqueue(reply(twoDetections()));
    auto client = std::make_shared<GroundedSamClient>(configFor(server));
    HttpGrounder grounder(client);
    HttpSegmenter segmenter(client);
    const Frame f = frame();
    const auto boxes = grounder.ground(f, "the lid handle");
    QCOMPARE(boxes.size(), std::size_t(2));
    QCOMPARE(boxes[0].phrase, std::string("handle")); // best score first
    QCOMPARE(boxes[0].score, 0.87);
    QCOMPARE(boxes[1].x0, 30.0);

    const auto reqs = server.requests();
    QCOMPARE(reqs.size(), std::size_t(1));
    QCOMPARE(reqs[0].method, QByteArray("POST"));
    QCOMPARE(reqs[0].path, QByteArray("/segment"));
    QCOMPARE(reqs[0].headers.at("authorization"), std::string("Bearer grounder-token-123"));
    const json body = json::parse(reqs[0].body.toStdString());
    QCOMPARE(body["text_prompt"].get<std::string>(), std::string("the lid handle"));
    QCOMPARE(body["box_threshold"].get<double>(), 0.35);
    QCOMPARE(body["text_threshold"].get<double>(), 0.25);
    QImage sent;
    QVERIFY(
        sent.loadFromData(QByteArray::fromBase64(QByteArray::fromStdString(body["image"].get<std::string>())), "PNG"));
    QCOMPARE(sent.size(), QSize(W, H));
    QCOMPARE(sent.pixelColor(1, 0).red(), int(f.rgb[3]));

    // The segmenter answers from the same reply, by the box it is given, asking nothing again.
    const Mask m = segmenter.segment(f, boxes[1]);
    QCOMPARE(m.count(), std::size_t(16 * 16));
    QVERIFY(m.data[std::size_t(20) * W + 40] == 1);
    Box narrowed = boxes[0];
    narrowed.y1 = 20; // an edited box narrows the mask
    QCOMPARE(segmenter.segment(f, narrowed).count(), std::size_t(13 * 14));
    QCOMPARE(server.requests().size(), std::size_t(1));
    QVERIFY(grounder.name().rfind("http:http://127.0.0.1:", 0) == 0);
  }

  void retriesServerErrors() {
    LoopbackLlmServer server;
    server.enqueue(reply({{"error", "CUDA out of memory"}}, 503));
    server.enqueue(reply({{"error", "busy"}}, 500));
    server.enqueue(reply(twoDetections()));
    GroundedSamClient client(configFor(server));
    QCOMPARE(client.detect(frame(), "cap").size(), std::size_t(2));
    QCOMPARE(server.requests().size(), std::size_t(3));
  }

  void givesUpAfterTheRetries() {
    LoopbackLlmServer server;
    for (int i = 0; i < 3; ++i) server.enqueue(reply({{"error", "CUDA out of memory"}}, 503));
    GroundedSamClient client(configFor(server));
    const QString e = errorOf([&] { client.detect(frame(), "cap"); });
    QVERIFY2(e.contains("3 attempts") && e.contains("HTTP 503") && e.contains("CUDA out of memory"), qPrintable(e));
  }

  void clientErrorsAreNotRetried() {
    LoopbackLlmServer server;
    server.enqueue(reply({{"detail", "invalid token"}}, 401));
    GroundedSamClient client(configFor(server));
    const QString e = errorOf([&] { client.detect(frame(), "cap"); });
    QVERIFY2(e.startsWith("ground:") && e.contains("HTTP 401") && e.contains("token") && e.contains("invalid token"),
             qPrintable(e));
    QCOMPARE(server.requests().size(), std::size_t(1));
  }

  void timeoutIsRetriedThenReported() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::hanging());
    server.enqueue(LoopbackLlmServer::hanging());
    HttpPerceptionConfig c = configFor(server);
    c.timeoutS = 0.5;
    c.maxRetries = 1;
    GroundedSamClient client(c);
    const QString e = errorOf([&] { client.detect(frame(), "cap"); });
    QVERIFY2(e.contains("timed out") && e.contains("2 attempts"), qPrintable(e));
  }

  // A cancel (the console's Stop, or its window closing) ends a request the server does not
  // answer, and the wait before a retry, at once rather than after the timeouts.
  void aCancelStopsTheRequestAndItsRetries() {
    LoopbackLlmServer server;
    server.enqueue(LoopbackLlmServer::hanging());
    HttpPerceptionConfig c = configFor(server);
    c.timeoutS = 30;
    c.maxRetries = 2;
    HttpGrounder grounder(std::make_shared<GroundedSamClient>(c));
    QElapsedTimer t;
    QString e;
    {
      const CancelAfter cancel(std::chrono::milliseconds(300));
      grounder.setCancel(cancel.cancelled());
      t.start();
      e = errorOf([&] { grounder.ground(frame(), "cap"); });
    }
    QVERIFY2(e.startsWith("ground: ") && e.contains("cancelled"), qPrintable(e));
    QVERIFY2(t.elapsed() < 3000, qPrintable(QString::number(t.elapsed())));

    // In the wait before a retry: a 500, then a cancel during the 20 s back-off.
    server.enqueue(LoopbackLlmServer::error(500, "busy", "server_error"));
    c.retryDelayS = 20;
    HttpGrounder backingOff(std::make_shared<GroundedSamClient>(c));
    {
      const CancelAfter cancel(std::chrono::milliseconds(300));
      backingOff.setCancel(cancel.cancelled());
      t.restart();
      e = errorOf([&] { backingOff.ground(frame(), "cap"); });
    }
    QVERIFY2(e.contains("cancelled"), qPrintable(e));
    QVERIFY2(t.elapsed() < 3000, qPrintable(QString::number(t.elapsed())));
    // The cancel taken back, the same grounder asks again and is answered.
    backingOff.setCancel({});
    server.enqueue(reply(twoDetections()));
    QCOMPARE(backingOff.ground(frame(), "cap").size(), std::size_t(2));
  }

  void refusalSaysWhy() {
    LoopbackLlmServer server;
    server.enqueue(reply({{"success", false}, {"error", "no object found for the prompt"}}));
    GroundedSamClient client(configFor(server));
    const QString e = errorOf([&] { client.detect(frame(), "cap"); });
    QVERIFY2(e.contains("no object found for the prompt"), qPrintable(e));
  }

  void malformedReplies_data() {
    QTest::addColumn<QByteArray>("body");
    QTest::addColumn<QString>("expected");
    json j = twoDetections();
    QTest::newRow("not json") << QByteArray("<html>bad gateway</html>") << "not JSON";
    j = twoDetections();
    j.erase("masks");
    QTest::newRow("no masks") << QByteArray::fromStdString(j.dump()) << "'masks' is missing";
    j = twoDetections();
    j["scores"] = {0.5};
    QTest::newRow("lengths") << QByteArray::fromStdString(j.dump()) << "differ in length";
    j = twoDetections();
    j["masks"][1] = maskPng(0, 0, 4, 4, 32, 24);
    QTest::newRow("mask size") << QByteArray::fromStdString(j.dump()) << "masks[1] is 32x24";
    j = twoDetections();
    j["masks"][0] = "not base64 !!";
    QTest::newRow("mask base64") << QByteArray::fromStdString(j.dump()) << "masks[0]";
    j = twoDetections();
    j["bboxes"][0] = {1, 2, 3};
    QTest::newRow("box") << QByteArray::fromStdString(j.dump()) << "bboxes[0] is not four numbers";
    j = twoDetections();
    j["bboxes"][1] = {500, 500, 600, 600};
    QTest::newRow("box outside") << QByteArray::fromStdString(j.dump()) << "bboxes[1] is empty or outside";
    j = twoDetections();
    j.erase("success");
    QTest::newRow("no success") << QByteArray::fromStdString(j.dump()) << "'success'";
  }
  void malformedReplies() {
    QFETCH(QByteArray, body);
    QFETCH(QString, expected);
    LoopbackLlmServer server;
    ScriptedReply r;
    r.body = body;
    server.enqueue(r);
    GroundedSamClient client(configFor(server));
    const QString e = errorOf([&] { client.detect(frame(), "cap"); });
    QVERIFY2(e.contains("malformed") && e.contains(expected), qPrintable(e));
    QCOMPARE(server.requests().size(), std::size_t(1));
  }

  void segmentingAnUngroundedFrameIsAnError() {
    LoopbackLlmServer server;
    auto client = std::make_shared<GroundedSamClient>(configFor(server));
    HttpSegmenter segmenter(client);
    Box b;
    b.x1 = 10, b.y1 = 10;
    const QString e = errorOf([&] { segmenter.segment(frame(), b); });
    QVERIFY2(e.startsWith("segment:") && e.contains("ground this frame"), qPrintable(e));
  }

  void badConfiguration() {
    HttpPerceptionConfig c;
    QVERIFY(errorOf([&] { GroundedSamClient x(c); }).contains("needs a URL"));
    c.url = "ftp://host";
    QVERIFY(errorOf([&] { GroundedSamClient x(c); }).contains("http://"));
  }
};

QTEST_GUILESS_MAIN(TestHttpPerception)
#include "test_http_perception.moc"
