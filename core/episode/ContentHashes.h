#pragma once
/// The content hashes that say exactly what a benchmark ran with beyond its backends: the
/// prompts, the offline reasoner's policies and the affordance weights embedded in the binary.
/// `adarpg bench` and the console's benchmark add the same keys to a result's backends.
#include <map>
#include <string>

namespace adarpg {

/// SHA-256 (hex) over every file under the resource folder `root`, names included, in name
/// order; empty when the folder holds no file. `files`, if given, receives the file count.
std::string resourceTreeHash(const std::string& root, int* files = nullptr);

/// Adds prompts_sha256, policies_sha256 and weights_sha256 (":/prompts", ":/policies",
/// ":/weights") to `backends`.
void addContentHashes(std::map<std::string, std::string>& backends);

} // namespace adarpg
