#pragma once
/// Per-point actionability of a part cloud, V(O_i, p_i) in [0, 1].
#include "core/geometry/PartCloud.h"
#include <string>
#include <vector>

namespace adarpg {

class AffordanceModel {
public:
  virtual ~AffordanceModel() = default;
  virtual std::string name() const = 0;
  /// One score in [0, 1] per point of `cloud`.
  virtual std::vector<float> score(const PartCloud& cloud) = 0;
};

/// The paper's "w/o affordance" ablation: every point scores 1, so the grasp goes to the
/// mean of the whole part cloud.
class UniformAffordance : public AffordanceModel {
public:
  std::string name() const override { return "uniform"; }
  std::vector<float> score(const PartCloud& cloud) override { return std::vector<float>(cloud.size(), 1.0f); }
};

} // namespace adarpg
