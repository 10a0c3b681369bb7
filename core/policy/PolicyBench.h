#pragma once
/// Measures the policy sandbox: start-up (an empty policy, from start to reaped child) and
/// the round trip of one skill call (policy -> host -> policy), for `adarpg policy bench`.
#include "core/policy/PolicyRunner.h"

#include <string>

namespace adarpg {

struct SandboxBenchResult {
  std::string interpreter;
  int calls = 0; ///< skill calls in each timed run
  int runs = 0;
  double startupMsBest = 0, startupMsMedian = 0;
  double callUsBest = 0, callUsMedian = 0;
  std::string error; ///< set when a run failed; the figures are then meaningless
};

/// `runs` times: an empty policy, then a loop of `calls` skill calls answered at once; the
/// per-call figure is the difference divided by `calls`.
SandboxBenchResult benchSandbox(const PolicyRunner& runner, int calls, int runs);

} // namespace adarpg
