#include "widgets/session/StageRerun.h"

namespace adarpg::widgets {

EpisodeConfig rerunFromStage(const EpisodeRecord& rec, Stage from, const EpisodeConfig& base) {
  // Hand every recorded artifact before `from` to rerunConfig as if edited, then label them
  // as what they are and drop what must be computed again.
  EpisodeEdit given;
  if (from > Stage::Describe && !rec.description.text.empty()) given.description = rec.description.text;
  if (from > Stage::Ground && !rec.boxes.empty() && rec.boxes.front().area() > 0) given.box = rec.boxes.front();
  if (from > Stage::Segment && rec.mask.count() > 0) given.mask = rec.mask;
  if (from > Stage::Plan && !rec.code.code.empty()) given.code = rec.code.code;
  EpisodeConfig cfg = rerunConfig(rec, given, base);

  const bool inputCode = rec.codeSource == "file" || rec.codeSource == "operator";
  if (from <= Stage::Describe) {
    cfg.description.reset();
    cfg.givenBy.erase(toString(Stage::Describe));
  }
  if (from <= Stage::Ground) {
    cfg.box.reset();
    cfg.givenBy.erase(toString(Stage::Ground));
  }
  if (from <= Stage::Segment) {
    cfg.mask.reset();
    cfg.givenBy.erase(toString(Stage::Segment));
  }
  for (auto& [stage, label] : cfg.givenBy) label = "recorded";
  if (inputCode && from > Stage::Capture) {
    cfg.policyCode = rec.code.code; // an input to the episode, not a stage's artifact
    cfg.policyCodeSource = rec.codeSource;
  } else if (from > Stage::Plan && !rec.code.code.empty()) {
    cfg.policyCode = rec.code.code;
    cfg.policyCodeSource = "recorded";
  } else {
    cfg.policyCode.reset();
  }
  return cfg;
}

} // namespace adarpg::widgets
