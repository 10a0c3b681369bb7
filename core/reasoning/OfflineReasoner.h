#pragma once
/// The embedded offline reasoner: deterministic part descriptions and adaptive policy code
/// for known instructions, with no network and no model. It stands in for the language
/// model and is reported as "offline" wherever its output appears.
#include "reasoning/Reasoner.h"

namespace adarpg {

class OfflineReasoner : public Reasoner {
public:
  std::string name() const override { return "offline"; }
  /// Throws adarpg::Error("describe", ...) for an instruction it has no answer for.
  PartDescription describePart(const Frame& frame, const std::string& instruction) override;
  PolicyCode writePolicy(const std::string& instruction, const PartDescription& part) override;
};

} // namespace adarpg
