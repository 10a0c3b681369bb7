#pragma once
// One episode with a task's oracle policy, oracle grounding and a uniform affordance, as
// `adarpg sim-check --policy oracle` runs it; for the suites that check the simulator.
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"

#include <QFile>
#include <QString>

namespace adarpg::testing {

/// `objectFile`: an object file on disk to build instead of the task's embedded one.
inline EpisodeRecord runOracle(const std::string& task, std::uint64_t seed, const std::string& objectFile = {}) {
  sim::SceneOptions options;
  options.objectFile = objectFile;
  sim::SimScene scene(task, seed, options);
  QFile f(QString(":/policies/%1.py").arg(QString::fromStdString(task)));
  if (!f.open(QIODevice::ReadOnly)) qFatal("no oracle policy for %s", task.c_str());
  BackendChoice choice;
  choice.grounder = "oracle";
  choice.variant = Variant::NoAffordance;
  EpisodeConfig cfg;
  cfg.seed = seed;
  cfg.variant = choice.variant;
  cfg.policyCode = f.readAll().toStdString();
  Episode ep(scene, makeBackends(choice), cfg);
  ep.runToEnd();
  return ep.record();
}

} // namespace adarpg::testing
