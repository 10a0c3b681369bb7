#include "core/reasoning/RetryPolicy.h"

#include <QDateTime>
#include <QString>

#include <algorithm>
#include <cmath>

namespace adarpg {
namespace {

const std::string* header(const HeaderMap& h, const char* name) {
  const auto it = h.find(name);
  return it == h.end() ? nullptr : &it->second;
}

bool parseNumber(const std::string& text, double* value) {
  bool ok = false;
  const double v = QString::fromStdString(text).trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

} // namespace

bool shouldRetryStatus(long status, const HeaderMap& headers, const std::string& errorCode) {
  if (errorCode == "insufficient_quota") return false; // waiting does not add credit
  if (const std::string* s = header(headers, "x-should-retry")) {
    if (*s == "true") return true;
    if (*s == "false") return false;
  }
  return status == 408 || status == 409 || status == 429 || status >= 500;
}

double retryAfterSeconds(const HeaderMap& headers) {
  double v = 0;
  if (const std::string* ms = header(headers, "retry-after-ms"); ms && parseNumber(*ms, &v)) return v / 1000.0;
  if (const std::string* s = header(headers, "retry-after")) {
    if (parseNumber(*s, &v)) return v;
    // An HTTP date, e.g. "Wed, 21 Oct 2015 07:28:00 GMT".
    const QDateTime when = QDateTime::fromString(QString::fromStdString(*s).trimmed(), Qt::RFC2822Date);
    if (when.isValid()) return QDateTime::currentDateTimeUtc().msecsTo(when) / 1000.0;
  }
  return -1;
}

double retryDelaySeconds(const HeaderMap& headers, int retriesDone, double unitRandom, const RetryPolicy& policy) {
  const double asked = retryAfterSeconds(headers);
  if (asked > 0 && asked <= policy.maxRetryAfterS) return asked;
  const double base = std::min(policy.initialDelayS * std::pow(2.0, std::clamp(retriesDone, 0, 1000)), policy.maxDelayS);
  const double jitter = 1.0 - 0.25 * std::clamp(unitRandom, 0.0, 1.0);
  return std::max(0.0, base * jitter);
}

} // namespace adarpg
