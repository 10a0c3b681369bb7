#include "episode/BackendFactory.h"
#include "common/Error.h"
#include "perception/OraclePerception.h"
#include "reasoning/OfflineReasoner.h"

namespace adarpg {

Backends makeBackends(const BackendChoice& c) {
  Backends b;
  if (c.reasoner == "offline") b.reasoner = std::make_shared<OfflineReasoner>();
  else if (c.reasoner == "openai")
    throw Error("config", "reasoner 'openai' is not available in this build yet; use --reasoner offline");
  else throw Error("config", "unknown reasoner '" + c.reasoner + "' (offline, openai)");

  if (c.grounder == "oracle") {
    b.grounder = std::make_shared<OracleGrounder>();
    b.segmenter = std::make_shared<OracleSegmenter>();
  } else if (c.grounder == "embedded" || c.grounder == "torchscript" || c.grounder == "http") {
    throw Error("config", "grounder '" + c.grounder + "' is not available in this build yet; use --grounder oracle");
  } else {
    throw Error("config", "unknown grounder '" + c.grounder + "' (embedded, oracle, torchscript, http)");
  }

  if (c.variant == Variant::NoAffordance || c.variant == Variant::NoPrompt) {
    // Without a trained model both ablations score the part uniformly; the variant says so.
    if (c.variant == Variant::NoPrompt)
      throw Error("config", "variant 'no-prompt' needs the trained affordance model, which this build does not have yet; "
                            "use --variant no-affordance");
    b.affordance = std::make_shared<UniformAffordance>();
  } else {
    throw Error("config", "variant 'full' needs the trained affordance model, which this build does not have yet; "
                          "use --variant no-affordance");
  }
  b.policy = std::make_shared<PolicyRunner>(c.python);
  return b;
}

} // namespace adarpg
