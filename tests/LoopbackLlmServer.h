#pragma once
// A tiny OpenAI-compatible HTTP/1.1 server for tests: a QTcpServer on 127.0.0.1 (port 0)
// running in its own thread, answering each request from a script or a responder function.
#include <QByteArray>
#include <QString>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace adarpg::test {

struct ScriptedReply {
  int status = 200;
  std::vector<std::pair<QByteArray, QByteArray>> headers;
  QByteArray body;
  bool hang = false; ///< read the request and never answer (a timeout)
};

struct ReceivedRequest {
  QByteArray method, path;
  std::map<std::string, std::string> headers; ///< lower-case names
  QByteArray body;
};

class LoopbackLlmServer {
public:
  LoopbackLlmServer();
  ~LoopbackLlmServer();

  quint16 port() const;
  QString baseUrl() const; ///< http://127.0.0.1:<port>/v1

  /// Replies given in order, one per request; once used up the responder answers.
  void enqueue(ScriptedReply reply);
  void setResponder(std::function<ScriptedReply(const ReceivedRequest&)> responder);
  std::vector<ReceivedRequest> requests() const;

  /// A chat.completion object shaped like GPT-4o's.
  static QByteArray chatCompletion(const std::string& content, const std::string& finishReason = "stop",
                                   const std::string& refusal = {});
  static ScriptedReply ok(const std::string& content, const std::string& finishReason = "stop");
  static ScriptedReply error(int status, const std::string& message, const std::string& type,
                             const std::string& code = {});
  /// Reads the request and never answers (a timeout, or a wait to cancel).
  static ScriptedReply hanging();

  struct Impl;

private:
  std::unique_ptr<Impl> d;
};

} // namespace adarpg::test
