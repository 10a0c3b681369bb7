#pragma once
/// Re-running a finished episode from an edited input. The arm has acted in the old scene, so
/// the re-run happens in a fresh scene of the same task and seed: the stages before the edited
/// one take their recorded artifacts (no model is asked again), the edited stage takes the
/// edit, and every later stage runs afresh through its backend.
#include "core/episode/Episode.h"

#include <optional>
#include <string>

namespace adarpg {

/// At most one field is usually set; when several are, the earliest stage's edit decides
/// where re-running starts and the later edits are used as given.
struct EpisodeEdit {
  std::optional<std::string> description; ///< describe: re-ground, re-segment, re-plan...
  std::optional<Box> box;                 ///< ground: re-segment from this box
  std::optional<Mask> mask;               ///< segment: re-lift and re-score this mask
  std::optional<std::string> code;        ///< plan: execute this code
};

/// The stage re-running starts at for `edit`; Stage::Capture when nothing is edited (the
/// recorded configuration is replayed as a whole).
Stage rerunStage(const EpisodeEdit& edit);

/// The configuration for `Episode(freshScene, backends, config)` that re-runs `rec` with
/// `edit`. `base` supplies the skill parameters and limits; its seed and variant are replaced
/// by the record's. Recorded artifacts are labelled "recorded", edits "operator". Code the
/// record was given (a file, an operator) is kept; code a reasoner wrote is kept unless the
/// description it was written from changed.
EpisodeConfig rerunConfig(const EpisodeRecord& rec, const EpisodeEdit& edit, EpisodeConfig base = {});

} // namespace adarpg
