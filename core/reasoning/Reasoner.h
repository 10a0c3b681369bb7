#pragma once
/// The method's two language-model calls: describe the functional part, write the policy.
#include "core/geometry/Camera.h"
#include <functional>
#include <string>

namespace adarpg {

struct PartDescription {
  std::string text;     ///< at most three sentences; the grounding prompt
  std::string partName; ///< short name, e.g. "cap"
};

struct PolicyCode {
  std::string code; ///< Python source calling the skill API
};

/// The texts of one request to a reasoner and of its reply, as the episode record keeps them.
struct ReasonerExchange {
  std::string sent;      ///< system and user prompt; an image appears only by its size
  std::string received;  ///< the reply as the backend received it
  std::string model;     ///< the model the server says answered; empty when none did
  int promptTokens = -1; ///< tokens the server counted; -1 when it reported none
  int completionTokens = -1;
  double latencyMs = -1; ///< from sending the request to the parsed reply; -1 when not measured
};

class Reasoner {
public:
  virtual ~Reasoner() = default;
  virtual std::string name() const = 0;
  virtual PartDescription describePart(const Frame& frame, const std::string& instruction) = 0;
  virtual PolicyCode writePolicy(const std::string& instruction, const PartDescription& part) = 0;
  /// Polled while a call waits on something slow (a server); true abandons the call with an
  /// adarpg::Error. Reasoners that answer at once ignore it.
  virtual void setCancel(std::function<bool()> cancelled) { (void)cancelled; }
  /// The last request and reply in text; empty for a backend that exchanges no text.
  virtual ReasonerExchange lastExchange() const { return {}; }
};

} // namespace adarpg
