#pragma once
/// The reasoner backed by a vision-language model behind an OpenAI-compatible server: the
/// part description from the camera image, the policy code from the general prompt. With a
/// response store it records replies, or replays them with no network at all. Its name says
/// where answers came from: "openai:<model>" or "replay:<model>".
#include "core/reasoning/OpenAiClient.h"
#include "core/reasoning/Prompts.h"
#include "core/reasoning/Reasoner.h"
#include "core/reasoning/ResponseStore.h"

#include <memory>
#include <optional>
#include <string>

namespace adarpg {

struct OpenAiReasonerConfig {
  LlmSettings llm;
  LlmMode mode = LlmMode::Live;
  std::string storeDir;  ///< needed for record and replay
  std::string promptDir; ///< edited prompts; empty: the embedded ones
};

class OpenAiReasoner : public Reasoner {
public:
  /// Throws adarpg::Error("config", ...) when a remote server needs a key that is missing,
  /// when record or replay has no store folder, or when a prompt cannot be read.
  explicit OpenAiReasoner(OpenAiReasonerConfig config, std::shared_ptr<HttpTransport> transport = nullptr);

  std::string name() const override;
  PartDescription describePart(const Frame& frame, const std::string& instruction) override;
  PolicyCode writePolicy(const std::string& instruction, const PartDescription& part) override;
  void setCancel(std::function<bool()> cancelled) override { client_.setCancel(std::move(cancelled)); }

  /// The text of the last reply (for showing the model's own words next to what was used).
  const std::string& lastReply() const { return last_.received; }
  ReasonerExchange lastExchange() const override { return last_; }

private:
  ChatReply ask(const ChatRequest& request);

  OpenAiReasonerConfig cfg_;
  PromptSet prompts_;
  OpenAiClient client_;
  std::optional<ResponseStore> store_;
  ReasonerExchange last_;
};

/// Splits a description reply ("PART: ...", "DESCRIPTION: ...") into its parts; a reply
/// without the labels is taken whole as the description.
PartDescription parsePartDescription(const std::string& reply);

} // namespace adarpg
