#pragma once
/// A box in the pixels of a frame: what a grounder finds for a phrase.
#include <string>

namespace adarpg {

/// An axis-aligned box in pixels, [x0, x1) x [y0, y1), with the phrase it matched.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double score = 0;
  std::string phrase;
  double area() const { return (x1 > x0 && y1 > y0) ? (x1 - x0) * (y1 - y0) : 0.0; }
};

} // namespace adarpg
