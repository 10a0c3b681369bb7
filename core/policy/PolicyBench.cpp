#include "core/policy/PolicyBench.h"

#include <QElapsedTimer>

#include <algorithm>
#include <vector>

namespace adarpg {
namespace {

class InstantSkills : public SkillHandler {
public:
  bool invoke(const SkillCall&) override { return true; }
  void log(const std::string&, int) override {}
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0 : (n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]));
}

} // namespace

SandboxBenchResult benchSandbox(const PolicyRunner& runner, int calls, int runs) {
  SandboxBenchResult r;
  r.interpreter = runner.interpreter();
  r.calls = std::max(1, calls);
  r.runs = std::max(1, runs);
  PolicyLimits limits;
  limits.maxSkillCalls = r.calls + 1;
  limits.wallSeconds = 300;
  const std::string loop = "for _ in range(" + std::to_string(r.calls) + "):\n    push_part()\n";
  InstantSkills skills;
  std::vector<double> startup, perCall;
  for (int i = 0; i < r.runs; ++i) {
    QElapsedTimer t;
    t.start();
    const PolicyResult empty = runner.run("pass\n", skills, limits);
    const double emptyMs = t.nsecsElapsed() / 1e6;
    t.restart();
    const PolicyResult looped = runner.run(loop, skills, limits);
    const double loopMs = t.nsecsElapsed() / 1e6;
    if (!empty.ok() || !looped.ok()) {
      r.error = (empty.ok() ? looped : empty).summary();
      return r;
    }
    startup.push_back(emptyMs);
    perCall.push_back(std::max(0.0, loopMs - emptyMs) * 1000.0 / r.calls);
  }
  r.startupMsBest = *std::min_element(startup.begin(), startup.end());
  r.startupMsMedian = median(startup);
  r.callUsBest = *std::min_element(perCall.begin(), perCall.end());
  r.callUsMedian = median(perCall);
  return r;
}

} // namespace adarpg
