#pragma once
/// The episode record as JSON: the CLI's output and the manifest of a record folder.
#include "core/episode/Episode.h"
#include "core/episode/EpisodeFolder.h"
#include <string>

namespace adarpg {

/// One JSON object: task, seed, success, variant, backends, configuration, inputs, stages
/// (name, ms), camera, description, boxes, grasp, policy code, primitive_calls (each with
/// feedback, time and grasp pose), part_groundings, exchanges (texts sent and received),
/// verdict, error and error_stage.
std::string episodeJson(const EpisodeRecord& rec, int indent = -1);

/// Parses what episodeJson() wrote (images, mask and cloud are not in it: see
/// readEpisodeFolder). Throws adarpg::Error("record", ...) naming `origin` and the field.
EpisodeRecord episodeFromJson(const std::string& text, const std::string& origin = "manifest.json");

} // namespace adarpg
