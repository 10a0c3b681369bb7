#pragma once
/// Point F1 of an affordance model on a part set (a folder of `affordance generate`, or parts
/// a person annotated), per category: what `adarpg affordance eval --data` prints and what the
/// annotation workbench compares two weights files by.
#include "core/affordance/AffordanceModel.h"
#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/LabelledPart.h"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace adarpg {

struct CategoryF1 {
  int samples = 0;
  F1Counts counts;
};

struct PartSetF1 {
  std::map<std::string, CategoryF1> categories;
  F1Counts all; ///< every part together
  int samples = 0;
};

/// Scores every part of `set` and sums the counts per category at `threshold`. A part with a
/// part mask (a whole-object cloud) is scored by `wholeObject` when given, else by `model`, and
/// counted on its own points only. `scores`, when given, gets each part's scores in order.
/// `progress(done, total)` is called after each part; returning false stops the evaluation,
/// which then throws adarpg::Error("eval", "stopped").
PartSetF1 evaluatePartSet(const std::vector<LabelledPart>& set, AffordanceModel& model,
                          AffordanceModel* wholeObject = nullptr, float threshold = 0.5f,
                          std::vector<std::vector<float>>* scores = nullptr,
                          const std::function<bool(std::size_t done, std::size_t total)>& progress = {});

} // namespace adarpg
