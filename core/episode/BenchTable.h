#pragma once
/// The benchmark's results: what was asked for, one outcome per seeded episode, and the
/// per-task table computed from them (success rate, its spread over repeats, failure reasons,
/// median wall time). Results of shards of one run merge into the table of the whole run.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace adarpg {

/// What a benchmark run was asked for. Two results merge only when these agree.
struct BenchSettings {
  std::vector<std::string> tasks;
  int episodes = 0; ///< per task: seeds 0..episodes-1
  int repeats = 1;  ///< seeds split into this many contiguous groups; std is over them
  std::string variant = "full";
  std::string reasoner = "offline";
  std::string grounder = "embedded";
  std::string policyFileSha256; ///< given policy code, empty when the reasoner writes it
  double timeoutS = 300;        ///< per episode
  int shardIndex = 0, shardCount = 1;
};

/// One episode to run: `index` counts over all tasks (task-major) and decides the shard.
struct BenchJob {
  std::string task;
  std::uint64_t seed = 0;
  int index = 0;
  /// Appended to this job's worker arguments after the pool's own (bench --objects: the
  /// object file and the variant of this row).
  std::vector<std::string> args = {};
};

/// The episodes of `s`'s shard, task-major. Throws adarpg::Error("config", ...) for no tasks,
/// episodes < 1, repeats outside 1..episodes or a shard outside 0..count-1.
std::vector<BenchJob> benchJobs(const BenchSettings& s);

/// Which repeat group seed `seed` of `episodes` belongs to.
int repeatGroup(std::uint64_t seed, int episodes, int repeats);

struct BenchOutcome {
  std::string task;
  std::uint64_t seed = 0;
  int index = 0;
  bool success = false;
  std::string reason;       ///< why it failed: the error stage, the verdict, or the worker's fate
  bool configError = false; ///< the worker refused its configuration (exit status 2)
  double wallS = 0;
  std::string policy; ///< the record's policy_name: which stand-in policy ran; empty if none
};

struct TaskSummary {
  int episodes = 0, successes = 0;
  double rate = 0, std = 0; ///< std: sample standard deviation of the repeat groups' rates
  std::map<std::string, int> failures;
  double medianWallS = 0;
};

struct BenchResult {
  BenchSettings settings;
  std::map<std::string, std::string> backends; ///< stage -> implementation, plus content hashes
  int workers = 1;
  double wallS = 0;
  double cpuS = 0; ///< user + system time of all workers
  double peakRssMbPerWorker = 0;
  std::vector<int> shardsMerged; ///< indices of the shards a merged result holds
  std::vector<BenchOutcome> outcomes;
};

std::map<std::string, TaskSummary> summarize(const BenchResult& r);

/// The whole result as one JSON object (the `adarpg bench --json` output).
std::string benchResultJson(const BenchResult& r, int indent = -1);
/// Throws adarpg::Error("bench", ...) naming `origin` when it is not such an object.
BenchResult benchResultFromJson(const std::string& text, const std::string& origin);

/// Merges shard results of one run. Throws adarpg::Error("bench", ...) when their settings
/// (other than the shard index) or backends differ, a shard appears twice or one is missing.
BenchResult mergeBenchResults(const std::vector<BenchResult>& shards);

} // namespace adarpg
