#include "tests/LoopbackLlmServer.h"

#include <QHostAddress>
#include <QPointer>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>

#include <nlohmann/json.hpp>

#include <deque>
#include <future>
#include <mutex>

namespace adarpg::test {

struct LoopbackLlmServer::Impl : public QThread {
  mutable std::mutex mutex;
  std::deque<ScriptedReply> script;
  std::function<ScriptedReply(const ReceivedRequest&)> responder;
  std::vector<ReceivedRequest> received;
  std::promise<quint16> ready;
  quint16 port = 0;

  ScriptedReply next(const ReceivedRequest& r) {
    std::function<ScriptedReply(const ReceivedRequest&)> f;
    {
      const std::lock_guard<std::mutex> lock(mutex);
      received.push_back(r);
      if (!script.empty()) {
        ScriptedReply s = script.front();
        script.pop_front();
        return s;
      }
      f = responder;
    }
    if (f) return f(r);
    return error(500, "the test server has no reply scripted", "server_error");
  }

  // Answers one complete request on `socket`, if its buffer holds one.
  void serve(QTcpSocket* socket, QByteArray& buffer) {
    const int end = buffer.indexOf("\r\n\r\n");
    if (end < 0) return;
    ReceivedRequest r;
    const QList<QByteArray> lines = buffer.left(end).split('\n');
    const QList<QByteArray> first = lines.value(0).trimmed().split(' ');
    r.method = first.value(0);
    r.path = first.value(1);
    qsizetype length = 0;
    for (int i = 1; i < lines.size(); ++i) {
      const int colon = lines[i].indexOf(':');
      if (colon < 0) continue;
      const QByteArray name = lines[i].left(colon).trimmed().toLower();
      const QByteArray value = lines[i].mid(colon + 1).trimmed();
      r.headers[name.toStdString()] = value.toStdString();
      if (name == "content-length") length = value.toLongLong();
    }
    if (buffer.size() < end + 4 + length) return; // the body is still coming
    r.body = buffer.mid(end + 4, length);
    buffer.clear();
    const ScriptedReply reply = next(r);
    if (reply.hang) return; // keep the connection open, say nothing
    QByteArray out = "HTTP/1.1 " + QByteArray::number(reply.status) + " Status\r\n";
    out += "Content-Type: application/json\r\nConnection: close\r\n";
    for (const auto& [name, value] : reply.headers) out += name + ": " + value + "\r\n";
    out += "Content-Length: " + QByteArray::number(reply.body.size()) + "\r\n\r\n" + reply.body;
    socket->write(out);
    socket->disconnectFromHost();
  }

  void run() override {
    QTcpServer server;
    if (!server.listen(QHostAddress::LocalHost, 0)) {
      ready.set_value(0);
      return;
    }
    QObject::connect(&server, &QTcpServer::newConnection, &server, [this, &server] {
      while (QTcpSocket* socket = server.nextPendingConnection()) {
        auto buffer = std::make_shared<QByteArray>();
        QObject::connect(socket, &QTcpSocket::readyRead, socket, [this, socket, buffer] {
          buffer->append(socket->readAll());
          serve(socket, *buffer);
        });
        QObject::connect(socket, &QTcpSocket::disconnected, socket, &QObject::deleteLater);
      }
    });
    ready.set_value(server.serverPort());
    exec();
  }
};

LoopbackLlmServer::LoopbackLlmServer() : d(std::make_unique<Impl>()) {
  auto started = d->ready.get_future();
  d->start();
  d->port = started.get();
}

LoopbackLlmServer::~LoopbackLlmServer() {
  d->quit();
  d->wait();
}

quint16 LoopbackLlmServer::port() const { return d->port; }

QString LoopbackLlmServer::baseUrl() const { return QStringLiteral("http://127.0.0.1:%1/v1").arg(d->port); }

void LoopbackLlmServer::enqueue(ScriptedReply reply) {
  const std::lock_guard<std::mutex> lock(d->mutex);
  d->script.push_back(std::move(reply));
}

void LoopbackLlmServer::setResponder(std::function<ScriptedReply(const ReceivedRequest&)> responder) {
  const std::lock_guard<std::mutex> lock(d->mutex);
  d->responder = std::move(responder);
}

std::vector<ReceivedRequest> LoopbackLlmServer::requests() const {
  const std::lock_guard<std::mutex> lock(d->mutex);
  return d->received;
}

QByteArray LoopbackLlmServer::chatCompletion(const std::string& content, const std::string& finishReason,
                                             const std::string& refusal) {
  using nlohmann::json;
  const json message = {{"role", "assistant"},
                        {"content", refusal.empty() ? json(content) : json(nullptr)},
                        {"refusal", refusal.empty() ? json(nullptr) : json(refusal)}};
  const json j = {
      {"id", "chatcmpl-loopback0001"},
      {"object", "chat.completion"},
      {"created", 1733000000},
      {"model", "gpt-4o-2024-08-06"},
      {"choices",
       json::array({{{"index", 0}, {"message", message}, {"logprobs", nullptr}, {"finish_reason", finishReason}}})},
      {"usage", {{"prompt_tokens", 1200}, {"completion_tokens", 300}, {"total_tokens", 1500}}},
      {"system_fingerprint", "fp_loopback"}};
  return QByteArray::fromStdString(j.dump());
}

ScriptedReply LoopbackLlmServer::ok(const std::string& content, const std::string& finishReason) {
  ScriptedReply r;
  r.body = chatCompletion(content, finishReason);
  return r;
}

ScriptedReply LoopbackLlmServer::hanging() {
  ScriptedReply r;
  r.hang = true;
  return r;
}

ScriptedReply LoopbackLlmServer::error(int status, const std::string& message, const std::string& type,
                                       const std::string& code) {
  using nlohmann::json;
  ScriptedReply r;
  r.status = status;
  r.body = QByteArray::fromStdString(json{
      {"error",
       {{"message", message}, {"type", type}, {"param", nullptr}, {"code", code.empty() ? json(nullptr) : json(code)}}}}
                                         .dump());
  return r;
}

} // namespace adarpg::test
