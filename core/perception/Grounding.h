#pragma once
/// Part grounding (text -> boxes) and segmentation (box -> mask) interfaces.
#include "geometry/Camera.h"
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace adarpg {

/// An axis-aligned box in pixels, [x0, x1) x [y0, y1), with the phrase it matched.
struct Box {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double score = 0;
  std::string phrase;
  double area() const { return (x1 > x0 && y1 > y0) ? (x1 - x0) * (y1 - y0) : 0.0; }
};

/// A binary mask the size of the frame.
struct Mask {
  int width = 0, height = 0;
  std::vector<std::uint8_t> data; ///< 0 or 1 per pixel, row-major
  double score = 0;
  std::size_t count() const;
};

/// Open-vocabulary detector: image + text -> scored boxes, best first.
class Grounder {
public:
  virtual ~Grounder() = default;
  /// Backend name as reported in episode output, e.g. "oracle".
  virtual std::string name() const = 0;
  virtual std::vector<Box> ground(const Frame& frame, const std::string& text) = 0;
  /// Polled during a remote request (and its retries), which stops when it returns true; an
  /// empty function cancels nothing. Backends that compute locally ignore it.
  virtual void setCancel(std::function<bool()> cancelled) { (void)cancelled; }
};

/// Box-prompted segmentation: image + box -> mask.
class Segmenter {
public:
  virtual ~Segmenter() = default;
  virtual std::string name() const = 0;
  virtual Mask segment(const Frame& frame, const Box& box) = 0;
};

} // namespace adarpg
