#pragma once
/// Part grounding (text -> boxes) and segmentation (box -> mask) interfaces.
#include "core/geometry/Box.h"
#include "core/geometry/Camera.h"
#include "core/geometry/Mask.h"
#include "core/robot/Environment.h"
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace adarpg {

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
  /// The scene's declared parts, for a grounder that reads ground truth (oracle); models that
  /// see only the image ignore it.
  virtual void setDeclaredParts(const std::vector<DeclaredPart>& parts) { (void)parts; }
};

/// Box-prompted segmentation: image + box -> mask.
class Segmenter {
public:
  virtual ~Segmenter() = default;
  virtual std::string name() const = 0;
  virtual Mask segment(const Frame& frame, const Box& box) = 0;
};

} // namespace adarpg
