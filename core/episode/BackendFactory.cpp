#include "core/episode/BackendFactory.h"
#include "core/affordance/PointNetAffordance.h"
#include "core/common/Error.h"
#include "core/perception/EmbeddedPerception.h"
#include "core/perception/HttpPerception.h"
#include "core/perception/OraclePerception.h"
#include "core/perception/TorchScriptPerception.h"
#include "core/reasoning/OfflineReasoner.h"
#include "core/reasoning/OpenAiReasoner.h"

#include <QString>

namespace adarpg {
namespace {

std::shared_ptr<Reasoner> makeOpenAiReasoner(const LlmChoice& c) {
  OpenAiReasonerConfig cfg;
  cfg.llm.baseUrl = c.baseUrl;
  if (cfg.llm.baseUrl.empty()) cfg.llm.baseUrl = qEnvironmentVariable("OPENAI_BASE_URL").toStdString();
  if (cfg.llm.baseUrl.empty()) cfg.llm.baseUrl = LlmSettings().baseUrl;
  cfg.llm.model = c.model;
  cfg.llm.requestTimeoutS = c.timeoutS;
  cfg.llm.retry.maxRetries = c.maxRetries;
  cfg.llm.maxTokens = c.maxTokens;
  cfg.llm.temperature = c.temperature;
  cfg.mode = parseLlmMode(c.mode);
  cfg.storeDir = c.storeDir;
  cfg.promptDir = c.promptDir;
  if (!(c.timeoutS > 0)) throw Error("config", "the language-model timeout must be positive");
  if (c.maxRetries < 0 || c.maxTokens <= 0) throw Error("config", "retries must be >= 0 and max tokens > 0");
  if (cfg.mode == LlmMode::Live && !c.storeDir.empty())
    throw Error("config", "a response store (--llm-store) is used with --llm-mode record or replay, not live");
  // Replaying needs no server and so no key: it is not even read.
  if (cfg.mode != LlmMode::Replay) cfg.llm.apiKey = qEnvironmentVariable("OPENAI_API_KEY").trimmed().toStdString();
  return std::make_shared<OpenAiReasoner>(std::move(cfg));
}

} // namespace

PerceptionBackends makePerception(const BackendChoice& c) {
  PerceptionBackends p;
  if (c.grounder == "oracle") {
    p.grounder = std::make_shared<OracleGrounder>();
    p.segmenter = std::make_shared<OracleSegmenter>();
  } else if (c.grounder == "embedded") {
    auto regions = std::make_shared<PartRegionCache>(); // ground then segment splits a frame once
    p.grounder = std::make_shared<EmbeddedGrounder>(regions);
    p.segmenter = std::make_shared<EmbeddedSegmenter>(regions);
  } else if (c.grounder == "http") {
    HttpPerceptionConfig cfg;
    cfg.url = c.server.url.empty() ? qEnvironmentVariable("ADARPG_GROUNDER_URL").toStdString() : c.server.url;
    cfg.token = qEnvironmentVariable("ADARPG_GROUNDER_TOKEN").trimmed().toStdString();
    cfg.timeoutS = c.server.timeoutS;
    cfg.maxRetries = c.server.maxRetries;
    auto client = std::make_shared<GroundedSamClient>(cfg); // one request serves both stages
    p.grounder = std::make_shared<HttpGrounder>(client);
    p.segmenter = std::make_shared<HttpSegmenter>(client);
  } else if (c.grounder == "torchscript") {
    auto path = [](const std::string& given, const char* env) {
      return given.empty() ? qEnvironmentVariable(env).toStdString() : given;
    };
    const TorchScriptChoice& t = c.torchscript;
    GroundingDinoConfig dino;
    dino.modelPath = path(t.groundingDino, "ADARPG_GROUNDING_DINO");
    dino.vocabPath = path(t.bertVocab, "ADARPG_BERT_VOCAB");
    dino.boxThreshold = t.boxThreshold;
    dino.textThreshold = t.textThreshold;
    dino.threads = t.threads;
    SamConfig sam;
    sam.encoderPath = path(t.samEncoder, "ADARPG_SAM_ENCODER");
    sam.decoderPath = path(t.samDecoder, "ADARPG_SAM_DECODER");
    sam.threads = t.threads;
    try {
      p.grounder = std::make_shared<GroundingDinoGrounder>(dino);
      p.segmenter = std::make_shared<SamSegmenter>(sam);
    } catch (const Error& e) {
      throw Error("config", "grounder 'torchscript': " + std::string(e.what()));
    }
  } else {
    throw Error("config", "unknown grounder '" + c.grounder + "' (embedded, oracle, torchscript, http)");
  }
  return p;
}

Backends makeBackends(const BackendChoice& c) {
  Backends b;
  if (c.reasoner == "offline")
    b.reasoner = std::make_shared<OfflineReasoner>();
  else if (c.reasoner == "openai")
    b.reasoner = makeOpenAiReasoner(c.llm);
  else
    throw Error("config", "unknown reasoner '" + c.reasoner + "' (offline, openai)");

  PerceptionBackends p = makePerception(c);
  b.grounder = p.grounder;
  b.segmenter = p.segmenter;

  if (c.variant == Variant::NoAffordance) {
    b.affordance = std::make_shared<UniformAffordance>();
  } else {
    // full and no-prompt score the part with the trained PointNet++ model: the embedded
    // weights unless a file is named. A missing or incompatible file is an error naming it.
    const std::string weights = c.affordanceWeights.empty() ? kPartWeightsResource : c.affordanceWeights;
    try {
      b.affordance = std::make_shared<PointNetAffordance>(weights);
    } catch (const Error& e) {
      throw Error("config",
                  std::string("variant '") + toString(c.variant) + "' needs the part affordance model: " + e.what());
    }
  }
  b.policy = std::make_shared<PolicyRunner>(c.python);
  return b;
}

} // namespace adarpg
