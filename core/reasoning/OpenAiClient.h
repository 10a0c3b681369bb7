#pragma once
/// A client of the OpenAI Chat Completions API, for OpenAI, Azure OpenAI and local
/// OpenAI-compatible servers (Ollama, vLLM, llama.cpp). One system and one user message, an
/// optional PNG image as a base64 data URL; retries as the official client does; every
/// failure becomes an LlmError with a message a user can act on. The key is sent in a header
/// and appears nowhere else: not in messages, logs or anything stored.
#include "core/reasoning/HttpTransport.h"
#include "core/reasoning/RetryPolicy.h"

#include <atomic>
#include <functional>
#include <memory>
#include <random>
#include <string>

namespace adarpg {

struct LlmSettings {
  std::string baseUrl = "https://api.openai.com/v1"; ///< "/chat/completions" is appended
  std::string model = "gpt-4o";
  double temperature = 0.0; ///< 0 keeps replies as repeatable as the server allows
  int maxTokens = 2048;
  double connectTimeoutS = 10;
  double requestTimeoutS = 120; ///< per attempt
  RetryPolicy retry;
  std::string apiKey; ///< empty: no key is sent (local servers)
};

struct ChatRequest {
  std::string stage = "llm"; ///< the pipeline stage named in errors
  std::string system;
  std::string user;
  std::string imagePng; ///< raw PNG bytes; empty for a text-only request
};

struct ChatReply {
  std::string content; ///< the assistant's text
  std::string model;   ///< the model the server says answered
  std::string finishReason;
  int promptTokens = -1;     ///< the reply's usage.prompt_tokens; -1 when it gives none
  int completionTokens = -1; ///< usage.completion_tokens; -1 when it gives none
};

class OpenAiClient {
public:
  explicit OpenAiClient(LlmSettings settings, std::shared_ptr<HttpTransport> transport = nullptr);

  const LlmSettings& settings() const { return s_; }
  /// The URL requests go to (query strings such as Azure's api-version are kept).
  std::string endpoint() const;

  /// The JSON body of `request`: a pure function of the request and the settings, so that
  /// its hash identifies the request in the response store.
  std::string requestBody(const ChatRequest& request) const;
  /// POSTs `body`, retrying what is worth retrying; returns the body of the 200 reply.
  std::string send(const std::string& body, const std::string& stage);
  /// Reads a 200 reply body; throws LlmError for a malformed, truncated or refused reply.
  ChatReply interpret(const std::string& body, const std::string& stage) const;
  ChatReply complete(const ChatRequest& request) {
    return interpret(send(requestBody(request), request.stage), request.stage);
  }

  /// Polled during transfers and waits; true aborts the call with LlmFailure::Cancelled.
  void setCancel(std::function<bool()> cancelled) { cancel_ = std::move(cancelled); }
  /// Attempts the last send() made (1 when the first succeeded).
  int lastAttempts() const { return attempts_; }

private:
  [[noreturn]] void failHttp(const HttpResponse& r, const std::string& stage, int attempts) const;
  [[noreturn]] void failTransport(const HttpResponse& r, const std::string& stage, int attempts) const;
  bool cancelled() const { return cancel_ && cancel_(); }
  std::string redact(std::string text) const;

  LlmSettings s_;
  std::shared_ptr<HttpTransport> transport_;
  std::function<bool()> cancel_;
  std::mt19937 jitter_{std::random_device{}()};
  int attempts_ = 0;
};

} // namespace adarpg
