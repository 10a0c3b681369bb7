#include "core/geometry/Mask.h"

#include <algorithm>

namespace adarpg {

std::size_t Mask::count() const {
  return static_cast<std::size_t>(std::count(data.begin(), data.end(), std::uint8_t(1)));
}

} // namespace adarpg
