#pragma once
/// The one HTTP operation the language-model client needs (a POST with a JSON body), behind
/// an interface so the client's retry and error logic does not depend on libcurl.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace adarpg {

struct HttpRequest {
  std::string url;
  std::vector<std::pair<std::string, std::string>> headers;
  std::string body;
  long connectTimeoutMs = 10000;
  long timeoutMs = 120000; ///< whole transfer
  std::size_t maxResponseBytes = 32u << 20;
};

struct HttpResponse {
  /// Why no HTTP status came back; None when the server answered (any status).
  enum class Failure { None, Unreachable, Timeout, Cancelled, TooLarge, Other };
  Failure failure = Failure::None;
  std::string failureText; ///< the transport's own words, for the message
  long status = 0;
  std::map<std::string, std::string> headers; ///< names in lower case; the last value wins
  std::string body;
};

class HttpTransport {
public:
  virtual ~HttpTransport() = default;
  /// Sends `request`; `cancelled` is polled during the transfer and aborts it when true.
  virtual HttpResponse post(const HttpRequest& request, const std::function<bool()>& cancelled) = 0;
};

/// The libcurl transport (HTTP/1.1 and HTTPS, no redirects, proxies bypassed for loopback).
std::shared_ptr<HttpTransport> makeCurlTransport();

/// True when `url` names this machine (localhost, 127.0.0.0/8, ::1).
bool isLoopbackUrl(const std::string& url);

/// Waits `seconds` (the back-off before a retry), polling `cancelled` every 20 ms; false as
/// soon as it returns true. An empty function cancels nothing.
bool sleepUnlessCancelled(double seconds, const std::function<bool()>& cancelled);

} // namespace adarpg
