#pragma once
/// An articulated object on the table: its bodies in the world, its hidden mechanism (which
/// only the simulator reads), its declared functional parts, and its success check.
#include "core/robot/Environment.h"

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace adarpg::sim {

class World;

/// A part the object declares: ground truth for masks and affordance comes from here.
struct FunctionalPart {
  std::string link; ///< link name in the object's model, e.g. "cap"
  std::string kind; ///< handle, knob, cap, lid, button, switch
  /// The affordance surface a human would name: the face of the link's bounding box whose
  /// outward normal is this axis of the link frame ("+x", "-x", "+y", "-y", "+z", "-z").
  std::string surface = "+z";
  /// "link" (default): `surface` is an axis of the link frame; "object": of the object's own
  /// frame (the model's root), turned into the link's axis nearest to it when the object is built.
  std::string surfaceFrame = "link";
  std::string name;                 ///< what a person calls it, e.g. "power button"; kind when not given
  std::vector<std::string> aliases; ///< other words for it
  /// When not empty: the part is the link's visuals whose URDF name begins with this (a drawer's
  /// "handle"), labelled apart by the camera (VisualRegion); the link is still what moves.
  std::string visuals;
};

/// Where a functional part is now: the ground truth that masks and affordance labels use.
struct PartGeometry {
  Eigen::Isometry3d T_world_link = Eigen::Isometry3d::Identity();
  Eigen::AlignedBox3d localBox;           ///< bounding box of the link's shapes, link frame
  Eigen::Vector3d surfaceNormal{0, 0, 1}; ///< outward normal of the affordance surface, link frame
  /// Affordance surface plane in the world frame: points x with n.dot(x) == offset.
  Eigen::Vector3d worldNormal() const { return T_world_link.linear() * surfaceNormal; }
  double worldOffset() const {
    const Eigen::Vector3d face = localBox.center() + surfaceNormal.cwiseProduct(localBox.sizes() / 2);
    return worldNormal().dot(T_world_link * face);
  }
};

class ArticulatedObject {
public:
  virtual ~ArticulatedObject() = default;
  virtual std::string task() const = 0;
  virtual std::string instruction() const = 0;
  virtual std::vector<FunctionalPart> parts() const = 0;
  /// Current pose, bounding box and affordance surface of a declared part's link; throws
  /// adarpg::Error("object", ...) when `link` is not a declared part.
  virtual PartGeometry partGeometry(const std::string& link) const = 0;
  /// A point the camera looks at (world frame).
  virtual Eigen::Vector3d lookAt() const = 0;
  /// Where the camera stands relative to lookAt() (world frame, metres).
  virtual Eigen::Vector3d cameraOffset() const = 0;
  /// Other places for the camera (offsets as cameraOffset()), tried in order where that one
  /// shows little of the first part (the arm in front of it): an object file that leaves the
  /// camera to the scene has some; one that places it, none.
  virtual std::vector<Eigen::Vector3d> cameraAlternatives() const { return {}; }
  virtual Verdict judge() const = 0;
  /// The hidden mechanism, for tests and diagnostics only (never shown to the policy).
  virtual std::string mechanismSummary() const = 0;
};

} // namespace adarpg::sim
