#include "core/reasoning/OpenAiClient.h"
#include "core/common/JsonRead.h"
#include "core/reasoning/LlmError.h"

#include <QByteArray>
#include <QString>
#include <QUrl>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace adarpg {
namespace {

using json = nlohmann::json;

constexpr std::size_t kServerTextMax = 300;

std::string shortText(std::string s, std::size_t limit = kServerTextMax) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  if (s.size() > limit) s = s.substr(0, limit) + "...";
  return s;
}

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// Azure OpenAI takes the key in an "api-key" header rather than as a bearer token.
bool isAzureHost(const QString& host) {
  return host.endsWith(QLatin1String(".openai.azure.com")) ||
         host.endsWith(QLatin1String(".cognitiveservices.azure.com")) ||
         host.endsWith(QLatin1String(".services.ai.azure.com"));
}

/// What an error reply says, in the shapes servers use: OpenAI's {"error": {...}}, Ollama's
/// {"error": "..."}, FastAPI's {"detail": ...}, or plain text.
struct ServerError {
  std::string message, code;
};

ServerError readServerError(const std::string& body) {
  ServerError e;
  const json j = parseJsonOrDiscarded(body);
  if (j.is_discarded() || !j.is_object()) {
    e.message = body;
    return e;
  }
  const auto str = [](const json& v) { return v.is_string() ? v.get<std::string>() : (v.is_null() ? "" : v.dump()); };
  if (j.contains("error")) {
    const json& err = j["error"];
    if (err.is_object()) {
      if (err.contains("message")) e.message = str(err["message"]);
      if (err.contains("code") && err["code"].is_string()) e.code = err["code"].get<std::string>();
      if (e.code.empty() && err.contains("type") && err["type"].is_string()) e.code = err["type"].get<std::string>();
    } else {
      e.message = str(err);
    }
  } else if (j.contains("detail")) {
    e.message = str(j["detail"]);
  } else if (j.contains("message")) {
    e.message = str(j["message"]);
  } else {
    e.message = body;
  }
  return e;
}

std::string contentText(const json& content) {
  if (content.is_string()) return content.get<std::string>();
  std::string text;
  if (content.is_array()) // a list of parts: keep the text ones
    for (const json& part : content)
      if (part.is_object() && part.value("type", "") == "text" && part.contains("text") && part["text"].is_string())
        text += part["text"].get<std::string>();
  return text;
}

} // namespace

const char* toString(LlmFailure f) {
  switch (f) {
  case LlmFailure::MissingKey: return "missing key";
  case LlmFailure::BadKey: return "bad key";
  case LlmFailure::Forbidden: return "forbidden";
  case LlmFailure::NotFound: return "not found";
  case LlmFailure::BadRequest: return "bad request";
  case LlmFailure::Quota: return "quota";
  case LlmFailure::RateLimit: return "rate limit";
  case LlmFailure::Server: return "server error";
  case LlmFailure::Unreachable: return "unreachable";
  case LlmFailure::Timeout: return "timeout";
  case LlmFailure::Malformed: return "malformed reply";
  case LlmFailure::Truncated: return "truncated";
  case LlmFailure::Refusal: return "refusal";
  case LlmFailure::NoCode: return "no code";
  case LlmFailure::NotRecorded: return "not recorded";
  case LlmFailure::Cancelled: return "cancelled";
  case LlmFailure::Store: return "store";
  }
  return "?";
}

OpenAiClient::OpenAiClient(LlmSettings settings, std::shared_ptr<HttpTransport> transport)
    : s_(std::move(settings)), transport_(transport ? std::move(transport) : makeCurlTransport()) {}

std::string OpenAiClient::endpoint() const {
  // The path gets "/chat/completions"; a query (Azure's ?api-version=...) stays at the end.
  std::string base = s_.baseUrl, query;
  const auto q = base.find('?');
  if (q != std::string::npos) {
    query = base.substr(q);
    base.erase(q);
  }
  while (!base.empty() && base.back() == '/') base.pop_back();
  const std::string suffix = "/chat/completions";
  if (base.size() < suffix.size() || base.compare(base.size() - suffix.size(), suffix.size(), suffix) != 0)
    base += suffix;
  return base + query;
}

std::string OpenAiClient::requestBody(const ChatRequest& r) const {
  json user;
  if (r.imagePng.empty()) {
    user = r.user; // plain text: every compatible server reads it
  } else {
    const QByteArray b64 = QByteArray::fromRawData(r.imagePng.data(), static_cast<qsizetype>(r.imagePng.size()))
                               .toBase64();
    user = json::array(
        {{{"type", "text"}, {"text", r.user}},
         {{"type", "image_url"}, {"image_url", {{"url", "data:image/png;base64," + b64.toStdString()}}}}});
  }
  json body = {
      {"model", s_.model},
      {"temperature", s_.temperature},
      {"max_tokens", s_.maxTokens},
      {"messages", json::array({{{"role", "system"}, {"content", r.system}}, {{"role", "user"}, {"content", user}}})}};
  return body.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string OpenAiClient::redact(std::string text) const {
  if (s_.apiKey.size() < 4) return text;
  for (std::size_t at; (at = text.find(s_.apiKey)) != std::string::npos;) text.replace(at, s_.apiKey.size(), "***");
  return text;
}

std::string OpenAiClient::send(const std::string& body, const std::string& stage) {
  HttpRequest req;
  req.url = endpoint();
  req.body = body;
  req.headers = {{"Content-Type", "application/json"}, {"Accept", "application/json"}};
  if (!s_.apiKey.empty()) {
    const bool azure = isAzureHost(QUrl(QString::fromStdString(req.url)).host().toLower());
    if (azure)
      req.headers.emplace_back("api-key", s_.apiKey);
    else
      req.headers.emplace_back("Authorization", "Bearer " + s_.apiKey);
  }
  req.connectTimeoutMs = static_cast<long>(std::ceil(s_.connectTimeoutS * 1000));
  req.timeoutMs = static_cast<long>(std::ceil(s_.requestTimeoutS * 1000));

  std::uniform_real_distribution<double> unit(0.0, 1.0);
  attempts_ = 0;
  for (int retries = 0;; ++retries) {
    if (cancelled()) throw LlmError(stage, LlmFailure::Cancelled, "the language-model call was cancelled");
    ++attempts_;
    const HttpResponse r = transport_->post(req, cancel_);
    if (r.failure == HttpResponse::Failure::Cancelled)
      throw LlmError(stage, LlmFailure::Cancelled, "the language-model call was cancelled");
    if (r.failure == HttpResponse::Failure::None && r.status >= 200 && r.status < 300) return r.body;

    bool retry = false;
    if (r.failure == HttpResponse::Failure::None)
      retry = shouldRetryStatus(r.status, r.headers, readServerError(r.body).code);
    else
      retry = r.failure == HttpResponse::Failure::Unreachable || r.failure == HttpResponse::Failure::Timeout;
    if (!retry || retries >= std::max(0, s_.retry.maxRetries)) {
      if (r.failure == HttpResponse::Failure::None) failHttp(r, stage, attempts_);
      failTransport(r, stage, attempts_);
    }
    if (!sleepUnlessCancelled(retryDelaySeconds(r.headers, retries, unit(jitter_), s_.retry), cancel_))
      throw LlmError(stage, LlmFailure::Cancelled, "the language-model call was cancelled");
  }
}

void OpenAiClient::failHttp(const HttpResponse& r, const std::string& stage, int attempts) const {
  const ServerError e = readServerError(r.body);
  const std::string status = "HTTP " + std::to_string(r.status);
  const std::string said = e.message.empty() ? std::string() : ": " + redact(shortText(e.message));
  const std::string tries = attempts > 1 ? " after " + std::to_string(attempts) + " attempts" : "";
  if (e.code == "insufficient_quota")
    throw LlmError(stage, LlmFailure::Quota,
                   "the account behind OPENAI_API_KEY has no quota left (insufficient_quota, " + status +
                       "); check its plan and billing" + said);
  switch (r.status) {
  case 401:
    throw LlmError(stage, LlmFailure::BadKey,
                   "the server rejected the API key (" + status + "); check OPENAI_API_KEY" + said);
  case 403:
    throw LlmError(stage, LlmFailure::Forbidden,
                   "access denied (" + status + "): the key may not be allowed to use model '" + s_.model +
                       "' or this endpoint" + said);
  case 404:
    throw LlmError(stage, LlmFailure::NotFound,
                   "not found (" + status + ") at " + endpoint() +
                       ": check --llm-base-url (most servers end in /v1) "
                       "and --llm-model '" +
                       s_.model + "'" + said);
  case 429:
    throw LlmError(stage, LlmFailure::RateLimit,
                   "rate limited (" + status + ")" + tries + "; wait and try again, or lower the request rate" + said);
  default: break;
  }
  if (r.status >= 500) throw LlmError(stage, LlmFailure::Server, "the server failed (" + status + ")" + tries + said);
  throw LlmError(stage, LlmFailure::BadRequest, "the server refused the request (" + status + ")" + tries + said);
}

void OpenAiClient::failTransport(const HttpResponse& r, const std::string& stage, int attempts) const {
  const QUrl u(QString::fromStdString(endpoint()));
  const std::string
      where = u.adjusted(QUrl::RemovePath | QUrl::RemoveQuery | QUrl::RemoveUserInfo).toString().toStdString();
  const std::string tries = " (" + std::to_string(attempts) + (attempts == 1 ? " attempt)" : " attempts)");
  const std::string why = redact(shortText(r.failureText));
  switch (r.failure) {
  case HttpResponse::Failure::Timeout:
    throw LlmError(stage, LlmFailure::Timeout,
                   "no reply from " + where + " within " + seconds(s_.requestTimeoutS) + tries +
                       "; raise --llm-timeout or check the server");
  case HttpResponse::Failure::Unreachable:
    throw LlmError(stage, LlmFailure::Unreachable,
                   "cannot reach " + where + tries + ": " + why + "; is the server running and --llm-base-url right?");
  case HttpResponse::Failure::TooLarge:
    throw LlmError(stage, LlmFailure::Malformed, "the reply from " + where + " is too large: " + why);
  default: throw LlmError(stage, LlmFailure::Unreachable, "the request to " + where + " failed: " + why);
  }
}

ChatReply OpenAiClient::interpret(const std::string& body, const std::string& stage) const {
  const json j = parseJsonOrDiscarded(body);
  if (j.is_discarded() || !j.is_object())
    throw LlmError(stage, LlmFailure::Malformed,
                   "the server's reply is not JSON: \"" + redact(shortText(body, 80)) + "\"");
  if (!j.contains("choices") || !j["choices"].is_array() || j["choices"].empty() || !j["choices"][0].is_object()) {
    const ServerError e = readServerError(body);
    throw LlmError(stage, LlmFailure::Malformed,
                   "the server's reply is not a chat completion (no choices)" +
                       (j.contains("error") ? ": " + redact(shortText(e.message)) : std::string()));
  }
  const json& choice = j["choices"][0];
  ChatReply reply;
  if (j.contains("model") && j["model"].is_string()) reply.model = j["model"].get<std::string>();
  if (choice.contains("finish_reason") && choice["finish_reason"].is_string())
    reply.finishReason = choice["finish_reason"].get<std::string>();
  const json message = choice.contains("message") && choice["message"].is_object() ? choice["message"] : json::object();
  if (message.contains("refusal") && message["refusal"].is_string() && !message["refusal"].get<std::string>().empty())
    throw LlmError(stage, LlmFailure::Refusal, "the model refused: " + shortText(message["refusal"].get<std::string>()));
  if (reply.finishReason == "length")
    throw LlmError(stage, LlmFailure::Truncated,
                   "the reply was cut off at the token limit (finish_reason: length, max tokens " +
                       std::to_string(s_.maxTokens) + "); raise --llm-max-tokens");
  if (reply.finishReason == "content_filter")
    throw LlmError(stage, LlmFailure::Refusal,
                   "the server's content filter stopped the reply (finish_reason: content_filter)");
  if (j.contains("usage") && j["usage"].is_object()) { // optional: some local servers send none
    const json& u = j["usage"];
    if (u.contains("prompt_tokens") && u["prompt_tokens"].is_number_integer())
      reply.promptTokens = u["prompt_tokens"].get<int>();
    if (u.contains("completion_tokens") && u["completion_tokens"].is_number_integer())
      reply.completionTokens = u["completion_tokens"].get<int>();
  }
  reply.content = message.contains("content") ? contentText(message["content"]) : std::string();
  if (reply.content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw LlmError(
        stage, LlmFailure::Malformed,
        "the reply has no text (finish_reason: " + (reply.finishReason.empty() ? "none" : reply.finishReason) + ")");
  return reply;
}

} // namespace adarpg
