#pragma once
/// An articulated object built from a declarative JSON description (resources/objects/*.json,
/// documented in docs/objects.md): seeded parameters, links made of primitive
/// shapes (or a URDF model with meshes that the file names: a sidecar), joints, the functional
/// parts, the hidden mechanism as rules over joint positions, and the success check. A new
/// object needs a new file, not new code.
#include "sim/objects/ArticulatedObject.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace adarpg::sim {

class DeclaredObject : public ArticulatedObject {
public:
  /// Builds the object described by `json` (read from `source`, named in every error) for
  /// `seed` into `world`. Throws adarpg::Error("object", "<source>: <field>: <problem>").
  DeclaredObject(World& world, const std::string& json, const std::string& source, std::uint64_t seed);
  ~DeclaredObject() override;

  std::string task() const override;
  std::string instruction() const override;
  std::vector<FunctionalPart> parts() const override;
  /// How far placement stood the model off the table so that its moving links clear it (metres).
  double standsUp() const;
  PartGeometry partGeometry(const std::string& link) const override;
  Eigen::Vector3d lookAt() const override;
  Eigen::Vector3d cameraOffset() const override;
  std::vector<Eigen::Vector3d> cameraAlternatives() const override;
  Verdict judge() const override;
  std::string mechanismSummary() const override;

  /// Current position of a joint of the object (radians or metres).
  double jointPosition(const std::string& joint) const;
  /// A seeded parameter or mechanism state variable (e.g. "threadRange", "locked").
  double value(const std::string& name) const;
  /// True while the lock rule on `joint` holds it closed.
  bool locked(const std::string& joint) const;

  /// The joint that moves a part's link: the nearest movable joint at or above it (a handle
  /// fixed on a door moves by the door's hinge), with its declared range and start.
  struct PartJoint {
    std::string joint; ///< empty: nothing moves the link
    std::string type;  ///< revolute, prismatic, continuous
    double lower = 0, upper = 0, start = 0;
  };
  PartJoint partJoint(const std::string& link) const;

  /// The URDF text generated for this seed, or read from the file a sidecar names.
  const std::string& urdf() const;

private:
  void frameFirstPart(); ///< aims a sidecar's camera at its first part when the file does not
  struct Impl;
  std::unique_ptr<Impl> d;
};

/// Reads resources/objects/<task>.json from the embedded resources; empty when absent.
std::string embeddedObjectFile(const std::string& task);
/// Reads an object file from disk; throws adarpg::Error("object", ...) naming it when it cannot.
std::string readObjectFile(const std::string& path);

} // namespace adarpg::sim
