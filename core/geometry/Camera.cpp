#include "core/geometry/Camera.h"

namespace adarpg {

std::int32_t Frame::linkIdOf(const std::string& suffix) const {
  for (const auto& l : labels)
    if (l.name.size() >= suffix.size() && l.name.compare(l.name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return l.id;
  return -1;
}

} // namespace adarpg
