#pragma once
/// An articulated object on the table: its bodies in the world, its hidden mechanism (which
/// only the simulator reads), its declared functional parts, and its success check.
#include "robot/Environment.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace adarpg::sim {

class World;

/// A part the object declares: ground truth for masks and affordance comes from here.
struct FunctionalPart {
  std::string link;  ///< link name in the object's model, e.g. "cap"
  std::string kind;  ///< handle, knob, cap, lid, button, switch
};

class ArticulatedObject {
public:
  virtual ~ArticulatedObject() = default;
  virtual std::string task() const = 0;
  virtual std::string instruction() const = 0;
  virtual std::vector<FunctionalPart> parts() const = 0;
  /// A point the camera looks at (world frame).
  virtual Eigen::Vector3d lookAt() const = 0;
  /// Where the camera stands relative to lookAt() (world frame, metres).
  virtual Eigen::Vector3d cameraOffset() const = 0;
  virtual Verdict judge() const = 0;
  /// The hidden mechanism, for tests and diagnostics only (never shown to the policy).
  virtual std::string mechanismSummary() const = 0;
};

} // namespace adarpg::sim
