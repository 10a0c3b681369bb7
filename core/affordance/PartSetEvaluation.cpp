#include "core/affordance/PartSetEvaluation.h"
#include "core/common/Error.h"

namespace adarpg {

PartSetF1 evaluatePartSet(const std::vector<LabelledPart>& set, AffordanceModel& model, AffordanceModel* wholeObject,
                          float threshold, std::vector<std::vector<float>>* scores,
                          const std::function<bool(std::size_t, std::size_t)>& progress) {
  PartSetF1 out;
  for (std::size_t k = 0; k < set.size(); ++k) {
    const LabelledPart& lp = set[k];
    const bool whole = !lp.partMask.empty();
    AffordanceModel& m = whole && wholeObject ? *wholeObject : model;
    std::vector<float> s = m.score(lp.cloud);
    const std::vector<std::uint8_t>* mask = whole ? &lp.partMask : nullptr;
    CategoryF1& c = out.categories[lp.category];
    c.counts.add(s, lp.labels, threshold, mask);
    ++c.samples;
    out.all.add(s, lp.labels, threshold, mask);
    ++out.samples;
    if (scores) scores->push_back(std::move(s));
    if (progress && !progress(k + 1, set.size())) throw Error("eval", "stopped");
  }
  return out;
}

} // namespace adarpg
