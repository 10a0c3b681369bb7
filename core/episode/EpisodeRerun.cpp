#include "core/episode/EpisodeRerun.h"
#include "core/common/Error.h"

namespace adarpg {

Stage rerunStage(const EpisodeEdit& e) {
  if (e.description) return Stage::Describe;
  if (e.box) return Stage::Ground;
  if (e.mask) return Stage::Segment;
  if (e.code) return Stage::Plan;
  return Stage::Capture;
}

EpisodeConfig rerunConfig(const EpisodeRecord& rec, const EpisodeEdit& edit, EpisodeConfig cfg) {
  if (edit.box && !(edit.box->area() > 0)) throw Error("edit", "the edited box is empty");
  if (edit.mask && edit.mask->count() == 0) throw Error("edit", "the edited mask selects no pixel");
  const Stage from = rerunStage(edit);
  // Replaying everything (no edit) perceives afresh but keeps the model's words: the language
  // model is not asked again, so a replay needs no network and repeats what was decided.
  const bool replayAll = from == Stage::Capture;
  cfg.seed = rec.seed;
  cfg.variant = rec.variant;
  cfg.description.reset();
  cfg.box.reset();
  cfg.mask.reset();
  cfg.policyCode.reset();
  cfg.givenBy.clear();
  auto give = [&](Stage s, bool edited) { cfg.givenBy[toString(s)] = edited ? "operator" : "recorded"; };

  if (edit.description || !rec.description.text.empty()) {
    cfg.description = edit.description ? PartDescription{*edit.description, rec.description.partName} : rec.description;
    give(Stage::Describe, bool(edit.description));
  }
  if (edit.box || (!replayAll && from > Stage::Ground && !rec.boxes.empty())) {
    cfg.box = edit.box ? *edit.box : rec.boxes.front();
    give(Stage::Ground, bool(edit.box));
  }
  if (edit.mask || (!replayAll && from > Stage::Segment && rec.mask.count() > 0)) {
    cfg.mask = edit.mask ? *edit.mask : rec.mask;
    give(Stage::Segment, bool(edit.mask));
  }
  const bool givenCode = rec.codeSource == "file" || rec.codeSource == "operator" || rec.codeSource == "recorded";
  if (edit.code) {
    cfg.policyCode = *edit.code;
    cfg.policyCodeSource = "operator";
  } else if (!rec.code.code.empty() && (givenCode || from != Stage::Describe)) {
    cfg.policyCode = rec.code.code; // a new description means the reasoner writes new code
    cfg.policyCodeSource = givenCode ? rec.codeSource : "recorded";
  }
  return cfg;
}

} // namespace adarpg
