#pragma once
/// When and how long to wait before retrying a chat request, as the official OpenAI client
/// does: 408, 409, 429 and 5xx are retried (an explicit `x-should-retry` header wins), the
/// server's `retry-after-ms` then `Retry-After` is honoured when it is between 0 and 60 s,
/// otherwise the wait doubles from 0.5 s up to 8 s with up to 25% jitter off.
#include <map>
#include <string>

namespace adarpg {

struct RetryPolicy {
  int maxRetries = 2; ///< retries after the first attempt
  double initialDelayS = 0.5;
  double maxDelayS = 8.0;
  double maxRetryAfterS = 60; ///< a longer Retry-After falls back to the backoff
};

using HeaderMap = std::map<std::string, std::string>; ///< lower-case names

/// Whether an HTTP error status is worth retrying. `errorCode` is the `error.code` (or
/// `error.type`) of the reply body; `insufficient_quota` is never retried.
bool shouldRetryStatus(long status, const HeaderMap& headers, const std::string& errorCode);

/// The server's requested wait in seconds, or a negative value when it gave none usable.
double retryAfterSeconds(const HeaderMap& headers);

/// Seconds to wait before the retry that follows `retriesDone` retries; `unitRandom` in [0,1).
double retryDelaySeconds(const HeaderMap& headers, int retriesDone, double unitRandom, const RetryPolicy& policy);

} // namespace adarpg
