#pragma once
/// Builds the stage backends an episode uses from their names (CLI flags or settings).
#include "episode/Episode.h"
#include <string>

namespace adarpg {

struct BackendChoice {
  std::string reasoner = "offline";
  std::string grounder = "oracle";
  Variant variant = Variant::NoAffordance;
  std::string python; ///< interpreter for the policy sandbox; empty: python3 on PATH
};

/// Throws adarpg::Error("config", ...) naming the backend when it is unknown or not
/// available in this build; never substitutes another backend silently.
Backends makeBackends(const BackendChoice& choice);

} // namespace adarpg
