#pragma once
/// "Re-run from the selected stage" for the console: the stages before the selected one take
/// their recorded artifacts, the selected stage and every later one run afresh through their
/// backends, in a fresh scene of the same task and seed (the arm has acted in the old one).
/// Built on core's rerunConfig(), which handles operator edits.
#include "core/episode/EpisodeRerun.h"

namespace adarpg::widgets {

/// The configuration that re-runs `rec` from `from` (Capture and Describe both ask the
/// reasoner again; Lift and Afford both re-lift the recorded mask). Code given to the episode
/// (a policy file, an operator's edit) is kept as an input unless `from` is Capture; code a
/// reasoner wrote is kept only when `from` is after Plan. Artifacts taken from the record
/// are labelled "recorded". `base` supplies the skill parameters and limits.
EpisodeConfig rerunFromStage(const EpisodeRecord& rec, Stage from, const EpisodeConfig& base);

} // namespace adarpg::widgets
