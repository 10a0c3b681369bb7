#pragma once
/// The episode record as JSON (the CLI's output) and as a folder on disk.
#include "episode/Episode.h"
#include <string>

namespace adarpg {

/// One JSON object: task, seed, success, variant, backends, stages (name, ms),
/// primitive_calls, error, verdict, and the texts of the description and code.
std::string episodeJson(const EpisodeRecord& rec, int indent = -1);

/// Writes `dir`/manifest.json, rgb.png, depth.png (16-bit millimetres), mask.png,
/// part_cloud.ply (with normals and scores) and policy.py. Every file is written to a
/// temporary name and renamed. Throws adarpg::Error("record", ...) naming the file on failure.
void writeEpisodeFolder(const EpisodeRecord& rec, const std::string& dir);

} // namespace adarpg
