#include "core/episode/BenchTable.h"
#include "core/common/JsonRead.h"
#include "core/common/Error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace adarpg {
namespace {

using nlohmann::json;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

json settingsJson(const BenchSettings& s) {
  return {{"tasks", s.tasks},
          {"episodes", s.episodes},
          {"repeats", s.repeats},
          {"variant", s.variant},
          {"reasoner", s.reasoner},
          {"grounder", s.grounder},
          {"policy_file_sha256", s.policyFileSha256},
          {"timeout_s", s.timeoutS}};
}

/// Settings that must agree for results to merge: everything but the shard index.
json comparable(const BenchSettings& s) {
  json j = settingsJson(s);
  j["shard_count"] = s.shardCount;
  return j;
}

} // namespace

std::vector<BenchJob> benchJobs(const BenchSettings& s) {
  if (s.tasks.empty()) throw Error("config", "no task to benchmark");
  if (s.episodes < 1) throw Error("config", "--episodes must be at least 1");
  if (s.repeats < 1 || s.repeats > s.episodes)
    throw Error("config", "--repeats must be between 1 and the number of episodes (" + std::to_string(s.episodes) + ")");
  if (s.shardCount < 1 || s.shardIndex < 0 || s.shardIndex >= s.shardCount)
    throw Error("config", "--shard i/n needs 0 <= i < n");
  std::vector<BenchJob> jobs;
  int index = 0;
  for (const auto& t : s.tasks)
    for (int e = 0; e < s.episodes; ++e, ++index)
      if (index % s.shardCount == s.shardIndex) jobs.push_back({t, std::uint64_t(e), index, {}});
  return jobs;
}

int repeatGroup(std::uint64_t seed, int episodes, int repeats) {
  return int(seed * std::uint64_t(repeats) / std::uint64_t(std::max(1, episodes)));
}

std::map<std::string, TaskSummary> summarize(const BenchResult& r) {
  std::map<std::string, TaskSummary> table;
  std::map<std::string, std::vector<double>> walls;
  std::map<std::string, std::vector<std::pair<int, int>>> groups; // successes, episodes per group
  for (const auto& t : r.settings.tasks) {
    table[t];
    groups[t].assign(std::size_t(std::max(1, r.settings.repeats)), {0, 0});
  }
  for (const auto& o : r.outcomes) {
    TaskSummary& s = table[o.task];
    ++s.episodes;
    if (o.success)
      ++s.successes;
    else
      ++s.failures[o.reason.empty() ? "unknown" : o.reason];
    walls[o.task].push_back(o.wallS);
    auto& g = groups[o.task];
    const int k = repeatGroup(o.seed, r.settings.episodes, r.settings.repeats);
    if (k >= 0 && k < int(g.size())) {
      g[std::size_t(k)].first += o.success;
      ++g[std::size_t(k)].second;
    }
  }
  for (auto& [task, s] : table) {
    s.rate = s.episodes ? double(s.successes) / s.episodes : 0;
    s.medianWallS = median(walls[task]);
    std::vector<double> rates;
    for (const auto& [succ, n] : groups[task])
      if (n > 0) rates.push_back(double(succ) / n);
    if (rates.size() > 1) {
      double mean = 0, ss = 0;
      for (double x : rates) mean += x;
      mean /= double(rates.size());
      for (double x : rates) ss += (x - mean) * (x - mean);
      s.std = std::sqrt(ss / double(rates.size() - 1));
    }
  }
  return table;
}

std::string benchResultJson(const BenchResult& r, int indent) {
  json j;
  j["variant"] = r.settings.variant;
  j["backends"] = r.backends;
  j["workers"] = r.workers;
  j["threads_per_worker"] = 1;
  json tasks = json::object();
  int all = 0, succ = 0;
  for (const auto& [task, s] : summarize(r)) {
    tasks[task] = {{"rate", s.rate},           {"std", s.std},           {"episodes", s.episodes},
                   {"successes", s.successes}, {"failures", s.failures}, {"median_wall_s", s.medianWallS}};
    all += s.episodes;
    succ += s.successes;
  }
  j["tasks"] = tasks;
  j["overall"] = {{"episodes", all}, {"successes", succ}, {"rate", all ? double(succ) / all : 0.0}};
  j["wall_s"] = r.wallS;
  j["cpu_s"] = r.cpuS;
  j["peak_rss_mb_per_worker"] = r.peakRssMbPerWorker;
  j["settings"] = settingsJson(r.settings);
  j["shard"] = r.settings.shardCount > 1 && r.shardsMerged.size() <= 1
                   ? json{{"index", r.settings.shardIndex}, {"count", r.settings.shardCount}}
                   : json(nullptr);
  if (r.shardsMerged.size() > 1) j["merged_shards"] = r.shardsMerged;
  json eps = json::array();
  for (const auto& o : r.outcomes) {
    json e = {{"task", o.task},       {"seed", o.seed},     {"index", o.index},
              {"success", o.success}, {"reason", o.reason}, {"config_error", o.configError},
              {"wall_s", o.wallS}};
    if (!o.policy.empty()) e["policy"] = o.policy;
    eps.push_back(std::move(e));
  }
  j["episodes"] = eps;
  return j.dump(indent, ' ', false, json::error_handler_t::replace); // a worker's words may be any bytes
}

BenchResult benchResultFromJson(const std::string& text, const std::string& origin) {
  BenchResult r;
  try {
    const json j = parseJson(text);
    const json& s = j.at("settings");
    r.settings.tasks = s.at("tasks").get<std::vector<std::string>>();
    r.settings.episodes = s.at("episodes").get<int>();
    r.settings.repeats = s.at("repeats").get<int>();
    r.settings.variant = s.at("variant").get<std::string>();
    r.settings.reasoner = s.at("reasoner").get<std::string>();
    r.settings.grounder = s.at("grounder").get<std::string>();
    r.settings.policyFileSha256 = s.value("policy_file_sha256", "");
    r.settings.timeoutS = s.at("timeout_s").get<double>();
    if (j.contains("shard") && !j.at("shard").is_null()) {
      r.settings.shardIndex = j.at("shard").at("index").get<int>();
      r.settings.shardCount = j.at("shard").at("count").get<int>();
    }
    r.shardsMerged = j.value("merged_shards", std::vector<int>{});
    r.backends = j.at("backends").get<std::map<std::string, std::string>>();
    r.workers = j.at("workers").get<int>();
    r.wallS = j.at("wall_s").get<double>();
    r.cpuS = j.value("cpu_s", 0.0);
    r.peakRssMbPerWorker = j.at("peak_rss_mb_per_worker").get<double>();
    for (const auto& e : j.at("episodes"))
      r.outcomes.push_back({e.at("task").get<std::string>(), e.at("seed").get<std::uint64_t>(),
                            e.at("index").get<int>(), e.at("success").get<bool>(), e.at("reason").get<std::string>(),
                            e.value("config_error", false), e.at("wall_s").get<double>(),
                            e.value("policy", std::string())});
  } catch (const json::exception& e) {
    throw Error("bench", origin + " is not an adarpg bench result: " + e.what());
  }
  return r;
}

BenchResult mergeBenchResults(const std::vector<BenchResult>& shards) {
  if (shards.empty()) throw Error("bench", "nothing to merge");
  BenchResult m = shards.front();
  m.outcomes.clear();
  m.shardsMerged.clear();
  m.wallS = m.cpuS = m.peakRssMbPerWorker = 0;
  // A shard given no episode (more shards than episodes) ran no worker and names no backend.
  for (const auto& s : shards)
    if (!s.outcomes.empty()) {
      m.backends = s.backends;
      break;
    }
  std::set<int> seen;
  for (const auto& s : shards) {
    if (s.settings.shardCount < 1) throw Error("bench", "a shard result with a shard count below 1");
    const std::vector<int> held = s.shardsMerged.empty() ? std::vector<int>{s.settings.shardIndex} : s.shardsMerged;
    const std::string name = "shard " + std::to_string(held.front()) + "/" + std::to_string(s.settings.shardCount);
    if (comparable(s.settings) != comparable(m.settings))
      throw Error("bench", name + " is of another configuration: " + comparable(s.settings).dump() + " vs " +
                               comparable(m.settings).dump());
    // Backends name the implementations and the hashes of their weights and prompts.
    if (!s.outcomes.empty() && s.backends != m.backends)
      throw Error("bench", name + " ran other backends: " + json(s.backends).dump() + " vs " + json(m.backends).dump());
    for (int i : held) {
      if (i < 0 || i >= s.settings.shardCount)
        throw Error("bench", name + " names shard " + std::to_string(i) + ", outside 0.." +
                                 std::to_string(s.settings.shardCount - 1));
      if (!seen.insert(i).second) throw Error("bench", "shard " + std::to_string(i) + " appears twice");
    }
    // Each episode must be one of this shard's own (index k of shard i: k mod n == i).
    for (const auto& o : s.outcomes)
      if (o.index < 0 || std::find(held.begin(), held.end(), o.index % s.settings.shardCount) == held.end())
        throw Error("bench", name + " holds episode " + std::to_string(o.index) + ", which belongs to another shard");
    m.outcomes.insert(m.outcomes.end(), s.outcomes.begin(), s.outcomes.end());
    m.wallS = std::max(m.wallS, s.wallS); // shards run side by side
    m.cpuS += s.cpuS;
    m.peakRssMbPerWorker = std::max(m.peakRssMbPerWorker, s.peakRssMbPerWorker);
  }
  for (int i = 0; i < m.settings.shardCount; ++i)
    if (!seen.count(i))
      throw Error("bench", "shard " + std::to_string(i) + "/" + std::to_string(m.settings.shardCount) + " is missing");
  m.shardsMerged.assign(seen.begin(), seen.end());
  std::sort(m.outcomes.begin(), m.outcomes.end(), [](const auto& a, const auto& b) { return a.index < b.index; });
  m.settings.shardIndex = 0;
  // The merged episodes are exactly the benchmark's: each once, with its own task and seed.
  BenchSettings whole = m.settings;
  whole.shardCount = 1;
  const std::vector<BenchJob> jobs = benchJobs(whole);
  if (m.outcomes.size() != jobs.size())
    throw Error("bench", "the shards hold " + std::to_string(m.outcomes.size()) + " episodes; the benchmark has " +
                             std::to_string(jobs.size()) + " (a run stopped early holds fewer)");
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const BenchOutcome& o = m.outcomes[k];
    if (o.index != jobs[k].index || o.task != jobs[k].task || o.seed != jobs[k].seed)
      throw Error("bench", "episode " + std::to_string(jobs[k].index) + " (" + jobs[k].task + " seed " +
                               std::to_string(jobs[k].seed) + ") is missing, repeated or another episode in the shards");
  }
  return m;
}

} // namespace adarpg
