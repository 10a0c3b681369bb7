#pragma once
// One episode with a task's oracle policy, oracle grounding and a uniform affordance, as
// `adarpg sim-check --policy oracle` runs it; for the suites that check the simulator.
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"

#include <QFile>
#include <QString>

#include <optional>
#include <string>

namespace adarpg::testing {

/// One episode with the oracle grounder and a uniform affordance (variant no-affordance) on
/// `task`'s scene, or on the object file `objectFile` on disk; `policyCode`, when given, replaces
/// what the offline reasoner writes.
inline EpisodeRecord runNoAffordance(const std::string& task, std::uint64_t seed, const std::string& objectFile,
                                     std::optional<std::string> policyCode) {
  sim::SceneOptions options;
  options.objectFile = objectFile;
  sim::SimScene scene(task, seed, options);
  BackendChoice choice;
  choice.grounder = "oracle";
  choice.variant = Variant::NoAffordance;
  EpisodeConfig cfg;
  cfg.seed = seed;
  cfg.variant = choice.variant;
  cfg.policyCode = std::move(policyCode);
  Episode ep(scene, makeBackends(choice), cfg);
  ep.runToEnd();
  return ep.record();
}

/// `objectFile`: an object file on disk to build instead of the task's embedded one.
inline EpisodeRecord runOracle(const std::string& task, std::uint64_t seed, const std::string& objectFile = {}) {
  QFile f(QString(":/policies/%1.py").arg(QString::fromStdString(task)));
  if (!f.open(QIODevice::ReadOnly)) qFatal("no oracle policy for %s", task.c_str());
  return runNoAffordance(task, seed, objectFile, f.readAll().toStdString());
}

} // namespace adarpg::testing
