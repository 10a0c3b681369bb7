#pragma once
/// Runs benchmark episodes in worker processes: each episode is one `episode ... --json` run
/// of the adarpg binary, K at a time. A worker that runs past the timeout is killed (with its
/// children); one that cannot start, crashes, exits with an error or prints something that is
/// not an episode record becomes a failed episode with that reason, so the benchmark completes.
#include "core/episode/BenchTable.h"

#include <QString>
#include <QStringList>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace adarpg {

struct WorkerPoolOptions {
  QString program;       ///< the adarpg binary the workers run
  QStringList extraArgs; ///< appended to every `episode --task T --seed S --json`
  int workers = 1;
  double timeoutS = 300;
  /// Called after each episode, with how many are done of how many.
  std::function<void(const BenchOutcome&, int done, int total)> progress;
  /// Asked every 100 ms while workers run (console: the Cancel button). Once it returns true,
  /// the running workers are killed with their children, no further episode starts, and the
  /// result holds only the episodes that had finished.
  std::function<bool()> cancelled;
};

struct WorkerPoolResult {
  std::vector<BenchOutcome> outcomes;          ///< in job order; only finished ones when cancelled
  bool cancelled = false;                      ///< stopped by options.cancelled before the end
  std::map<std::string, std::string> backends; ///< from the first episode record that names them
  double cpuS = 0;                             ///< user + system of the reaped workers
  double peakRssMb = 0;                        ///< largest resident set of any worker
};

/// Runs `jobs`; blocks until all are done. Needs a QCoreApplication (for QProcess).
WorkerPoolResult runWorkerPool(const std::vector<BenchJob>& jobs, const WorkerPoolOptions& options);

/// The failure reason of one episode record printed by a worker (`episode --json`): empty for
/// a success, "error in <stage>" when a stage failed, else what the simulator measured.
std::string failureReason(const std::string& episodeJson, bool* success, bool* parsed,
                          std::map<std::string, std::string>* backends = nullptr);

/// The policy_name of an episode record (which stand-in policy ran); empty when it has none
/// or the text is no record.
std::string policyName(const std::string& episodeJson);

} // namespace adarpg
