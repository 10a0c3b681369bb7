#pragma once
/// Masks for perception tests: a link's pixels from the camera's link ids (the truth the
/// grounders never read), and how two masks overlap.
#include "core/geometry/Camera.h"
#include "core/perception/Grounding.h"

#include <string>

namespace adarpg::test {

inline Mask linkMask(const Frame& f, const std::string& link) {
  Mask m;
  m.width = f.width, m.height = f.height;
  m.data.assign(std::size_t(f.width) * f.height, 0);
  const std::int32_t id = f.linkIdOf("/" + link);
  for (std::size_t i = 0; id >= 0 && i < m.data.size(); ++i) m.data[i] = f.linkIds[i] == id;
  return m;
}

inline double iou(const Mask& a, const Mask& b) {
  std::size_t inter = 0, uni = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) inter += a.data[i] && b.data[i], uni += a.data[i] || b.data[i];
  return uni ? double(inter) / double(uni) : 0.0;
}

/// Share of `a`'s pixels that lie in `b`.
inline double inside(const Mask& a, const Mask& b) {
  std::size_t in = 0, n = 0;
  for (std::size_t i = 0; i < a.data.size(); ++i) n += a.data[i], in += a.data[i] && b.data[i];
  return n ? double(in) / double(n) : 0.0;
}

} // namespace adarpg::test
