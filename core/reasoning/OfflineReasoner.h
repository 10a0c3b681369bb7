#pragma once
/// The embedded offline reasoner: deterministic part descriptions and adaptive policy code
/// for the nine task instructions, with no network and no model. It stands in for the
/// language model and is reported as "offline" wherever its output appears.
#include "core/reasoning/Reasoner.h"

#include <string>
#include <vector>

namespace adarpg {

class OfflineReasoner : public Reasoner {
public:
  std::string name() const override { return "offline"; }
  /// Throws adarpg::Error("describe", ...) for an instruction it has no answer for.
  PartDescription describePart(const Frame& frame, const std::string& instruction) override;
  /// Throws adarpg::Error("plan", ...) for an instruction it has no answer for.
  PolicyCode writePolicy(const std::string& instruction, const PartDescription& part) override;

  /// The task an instruction is about, found by its noun as a whole word ("open the pen",
  /// "open the pressure cooker" or "pressure_cooker"); empty when none matches.
  static std::string taskOf(const std::string& instruction);
  /// The tasks it answers for, in the order of the task list (docs/cli.md).
  static std::vector<std::string> tasks();
};

} // namespace adarpg
