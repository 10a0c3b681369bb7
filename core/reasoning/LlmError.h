#pragma once
/// A failure of a language-model call, with its kind so callers (and tests) can tell a bad
/// key from a rate limit without parsing the message.
#include "core/common/Error.h"

namespace adarpg {

enum class LlmFailure {
  MissingKey,  ///< no OPENAI_API_KEY for a remote server
  BadKey,      ///< 401
  Forbidden,   ///< 403
  NotFound,    ///< 404: wrong base URL or model
  BadRequest,  ///< other 4xx
  Quota,       ///< insufficient_quota: billing, not a rate limit
  RateLimit,   ///< 429 after the retries
  Server,      ///< 5xx after the retries
  Unreachable, ///< no connection
  Timeout,
  Malformed,   ///< the reply is not a chat completion
  Truncated,   ///< finish_reason "length"
  Refusal,     ///< the model refused, or a content filter stopped it
  NoCode,      ///< the reply has no fenced code block
  NotRecorded, ///< replay found no stored reply for the request
  Cancelled,
  Store, ///< the response store cannot be read or written
};

const char* toString(LlmFailure f);

class LlmError : public Error {
public:
  LlmError(std::string stage, LlmFailure failure, const std::string& message)
      : Error(std::move(stage), message), failure_(failure) {}
  LlmFailure failure() const { return failure_; }
  /// True when the model answered and the answer was unusable (the episode ran and failed);
  /// false when no answer could be had at all (the episode could not run).
  bool modelAnswered() const {
    return failure_ == LlmFailure::Malformed || failure_ == LlmFailure::Truncated || failure_ == LlmFailure::Refusal ||
           failure_ == LlmFailure::NoCode;
  }

private:
  LlmFailure failure_;
};

} // namespace adarpg
