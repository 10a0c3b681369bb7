#pragma once
/// The method's two language-model calls: describe the functional part, write the policy.
#include "core/geometry/Camera.h"
#include "core/robot/Environment.h"
#include <functional>
#include <string>
#include <vector>

namespace adarpg {

struct PartDescription {
  std::string text;     ///< at most three sentences; the grounding prompt
  std::string partName; ///< short name, e.g. "cap"
};

struct PolicyCode {
  std::string code; ///< Python source calling the skill API
  /// Which of a stand-in's embedded policies this is ("general", "task:door"); empty for code
  /// a language model wrote.
  std::string policy;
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
  /// The scene the next calls are about: its task name and its declared parts (what a model
  /// would see in the image). Reasoners that only read the instruction and the frame ignore it.
  virtual void setScene(const std::string& task, const std::vector<DeclaredPart>& parts) {
    (void)task;
    (void)parts;
  }
  /// The last request and reply in text; empty for a backend that exchanges no text.
  virtual ReasonerExchange lastExchange() const { return {}; }
};

} // namespace adarpg
