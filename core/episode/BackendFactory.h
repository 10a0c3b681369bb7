#pragma once
/// Builds the stage backends an episode uses from their names (CLI flags or settings).
#include "core/episode/Episode.h"
#include <string>

namespace adarpg {

/// The language-model reasoner's settings. The key is not here: it is read from the
/// environment variable OPENAI_API_KEY when the backends are made, and kept nowhere else.
struct LlmChoice {
  std::string baseUrl; ///< empty: $OPENAI_BASE_URL, else https://api.openai.com/v1
  std::string model = "gpt-4o";
  std::string mode = "live"; ///< live, record or replay
  std::string storeDir;      ///< response store for record and replay
  std::string promptDir;     ///< edited prompts; empty: the embedded ones
  double timeoutS = 120;     ///< per attempt
  int maxRetries = 2;
  int maxTokens = 2048;
  double temperature = 0;
};

/// The Grounded-SAM server of grounder "http". Its bearer token is not here: it is read from
/// the environment variable ADARPG_GROUNDER_TOKEN when the backends are made.
struct GrounderServerChoice {
  std::string url;      ///< e.g. http://gpu-box:8000; empty: $ADARPG_GROUNDER_URL
  double timeoutS = 30; ///< per attempt
  int maxRetries = 2;
};

/// The model files of grounder "torchscript" (see docs/perception.md). An empty
/// path is read from the environment variable named beside it when the backends are made.
struct TorchScriptChoice {
  std::string samEncoder;    ///< $ADARPG_SAM_ENCODER
  std::string samDecoder;    ///< $ADARPG_SAM_DECODER
  std::string groundingDino; ///< $ADARPG_GROUNDING_DINO
  std::string bertVocab;     ///< $ADARPG_BERT_VOCAB
  double boxThreshold = 0.35;
  double textThreshold = 0.25;
  int threads = 0; ///< torch intra-op threads; 0 leaves the process setting alone
};

struct BackendChoice {
  std::string reasoner = "offline";
  std::string grounder = "embedded";
  Variant variant = Variant::Full;
  std::string python;            ///< interpreter for the policy sandbox; empty: python3 on PATH
  LlmChoice llm;                 ///< used by reasoner "openai"
  GrounderServerChoice server;   ///< used by grounder "http"
  TorchScriptChoice torchscript; ///< used by grounder "torchscript"
  /// Part affordance weights for variants full and no-prompt; empty: the embedded ones.
  std::string affordanceWeights;
};

/// Throws adarpg::Error("config", ...) naming the backend when it is unknown or not
/// available in this build; never substitutes another backend silently.
Backends makeBackends(const BackendChoice& choice);

/// The grounder and segmenter of `choice.grounder` alone (perception eval and bench).
struct PerceptionBackends {
  std::shared_ptr<Grounder> grounder;
  std::shared_ptr<Segmenter> segmenter;
};
PerceptionBackends makePerception(const BackendChoice& choice);

} // namespace adarpg
