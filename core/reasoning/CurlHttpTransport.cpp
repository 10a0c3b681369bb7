// libcurl behind HttpTransport. Curl headers stay in this file.
#include "core/reasoning/HttpTransport.h"

#include <QElapsedTimer>
#include <QStringList>
#include <QThread>
#include <QUrl>

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>

namespace adarpg {
namespace {

/// Far more than any real reply's headers (curl refuses a single header over 100 KiB).
constexpr std::size_t kMaxHeaderBytes = std::size_t(1) << 20;

struct Transfer {
  HttpResponse* response;
  std::size_t maxBytes;
  bool tooLarge = false;
  const std::function<bool()>* cancelled;
  bool wasCancelled = false;
  std::size_t headerBytes = 0; ///< bounded too: a server could send headers without end
};

std::size_t onBody(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t n = size * count;
  if (t->response->body.size() + n > t->maxBytes) {
    t->tooLarge = true;
    return 0; // a short count makes curl stop with CURLE_WRITE_ERROR
  }
  t->response->body.append(data, n);
  return n;
}

std::string trimmed(std::string s) {
  const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
  s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
  return s;
}

std::size_t onHeader(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t n = size * count;
  t->headerBytes += n;
  if (t->headerBytes > kMaxHeaderBytes) {
    t->tooLarge = true;
    return 0; // as for the body: curl stops
  }
  const std::string line(data, n);
  if (line.rfind("HTTP/", 0) == 0) {
    t->response->headers.clear(); // a new status line (after 100 Continue): start over
    return n;
  }
  const auto colon = line.find(':');
  if (colon == std::string::npos) return n;
  std::string name = trimmed(line.substr(0, colon));
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return std::tolower(c); });
  t->response->headers[name] = trimmed(line.substr(colon + 1));
  return n;
}

int onProgress(void* user, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
  auto* t = static_cast<Transfer*>(user);
  if (*t->cancelled && (*t->cancelled)()) {
    t->wasCancelled = true;
    return 1;
  }
  return 0;
}

HttpResponse::Failure classify(CURLcode code) {
  switch (code) {
  case CURLE_COULDNT_RESOLVE_HOST:
  case CURLE_COULDNT_RESOLVE_PROXY:
  case CURLE_COULDNT_CONNECT:
  case CURLE_SSL_CONNECT_ERROR:
  case CURLE_SEND_ERROR:
  case CURLE_RECV_ERROR:
  case CURLE_GOT_NOTHING:
  case CURLE_PARTIAL_FILE: return HttpResponse::Failure::Unreachable;
  case CURLE_OPERATION_TIMEDOUT: return HttpResponse::Failure::Timeout;
  default: return HttpResponse::Failure::Other;
  }
}

class CurlTransport : public HttpTransport {
public:
  CurlTransport() {
    static std::once_flag once;
    std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
  }

  HttpResponse post(const HttpRequest& req, const std::function<bool()>& cancelled) override {
    HttpResponse response;
    CURL* curl = curl_easy_init();
    if (!curl) {
      response.failure = HttpResponse::Failure::Other;
      response.failureText = "libcurl could not start a transfer";
      return response;
    }
    curl_slist* headers = nullptr;
    for (const auto& [name, value] : req.headers) headers = curl_slist_append(headers, (name + ": " + value).c_str());
    // Without this curl waits for "100 Continue" before sending a large body.
    headers = curl_slist_append(headers, "Expect:");

    Transfer t{&response, req.maxResponseBytes, false, &cancelled, false, 0};
    char errorText[CURL_ERROR_SIZE] = {0};
    curl_easy_setopt(curl, CURLOPT_URL, req.url.c_str());
    curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
    curl_easy_setopt(curl, CURLOPT_FOLLOWLOCATION, 0L); // a redirect would carry the key elsewhere
    curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl, CURLOPT_POST, 1L);
    curl_easy_setopt(curl, CURLOPT_POSTFIELDS, req.body.data());
    curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(req.body.size()));
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(curl, CURLOPT_USERAGENT, "adarpg/0.1");
    curl_easy_setopt(curl, CURLOPT_ACCEPT_ENCODING, "");
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS, std::max(1L, req.connectTimeoutMs));
    curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, std::max(1L, req.timeoutMs));
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, onBody);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &t);
    curl_easy_setopt(curl, CURLOPT_HEADERFUNCTION, onHeader);
    curl_easy_setopt(curl, CURLOPT_HEADERDATA, &t);
    curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
    curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, onProgress);
    curl_easy_setopt(curl, CURLOPT_XFERINFODATA, &t);
    curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errorText);
    // A proxy from the environment must not see traffic meant for this machine.
    if (isLoopbackUrl(req.url)) curl_easy_setopt(curl, CURLOPT_PROXY, "");

    const CURLcode code = curl_easy_perform(curl);
    if (code == CURLE_OK) {
      curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &response.status);
    } else if (t.wasCancelled) {
      response.failure = HttpResponse::Failure::Cancelled;
      response.failureText = "cancelled";
    } else if (t.tooLarge) {
      response.failure = HttpResponse::Failure::TooLarge;
      response.failureText = t.headerBytes > kMaxHeaderBytes
                                 ? "the reply's headers are larger than " + std::to_string(kMaxHeaderBytes >> 20) +
                                       " MiB"
                                 : "the reply is larger than " + std::to_string(req.maxResponseBytes >> 20) + " MiB";
    } else {
      response.failure = classify(code);
      response.failureText = errorText[0] ? errorText : curl_easy_strerror(code);
    }
    if (response.failure != HttpResponse::Failure::None) response.body.clear();
    curl_slist_free_all(headers);
    curl_easy_cleanup(curl);
    return response;
  }
};

} // namespace

std::shared_ptr<HttpTransport> makeCurlTransport() { return std::make_shared<CurlTransport>(); }

bool sleepUnlessCancelled(double seconds, const std::function<bool()>& cancelled) {
  const auto stop = [&] { return cancelled && cancelled(); };
  QElapsedTimer t;
  t.start();
  const qint64 total = static_cast<qint64>(std::ceil(std::max(0.0, seconds) * 1000.0));
  while (t.elapsed() < total) {
    if (stop()) return false;
    QThread::msleep(static_cast<unsigned long>(std::min<qint64>(20, total - t.elapsed() + 1)));
  }
  return !stop();
}

bool isLoopbackUrl(const std::string& url) {
  const QUrl u(QString::fromStdString(url));
  if (!u.isValid()) return false;
  const QString host = u.host().toLower();
  if (host == QLatin1String("localhost") || host == QLatin1String("::1") || host == QLatin1String("0:0:0:0:0:0:0:1"))
    return true;
  // 127.0.0.0/8, written as a plain dotted quad (QUrl normalises other IPv4 spellings).
  const QStringList parts = host.split(QLatin1Char('.'));
  if (parts.size() != 4 || parts.front() != QLatin1String("127")) return false;
  for (const QString& p : parts) {
    bool ok = false;
    const int v = p.toInt(&ok);
    if (!ok || v < 0 || v > 255) return false;
  }
  return true;
}

} // namespace adarpg
