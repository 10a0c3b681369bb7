#pragma once
/// An object file read and checked: its seeded parameters, links (primitive shapes, or the URDF
/// model a sidecar names), functional parts, mechanism rules and success check. Reading is
/// all of the validation; building the object in a world (DeclaredObject) and running its
/// mechanism (Mechanism) trust what it gives. Internal to sim/objects.
#include "sim/objects/ArticulatedObject.h"
#include "sim/objects/ObjectReader.h"

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace urdf {
class ModelInterface;
}

namespace adarpg::sim {

/// A primitive shape of a declared link.
struct Shape {
  enum class Kind { Box, Cylinder, Sphere };
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero(); ///< box: sides; cylinder: radius, length; sphere: radius
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero(), rgb{0.7, 0.7, 0.7};
  bool collide = true;
};

/// A link and the joint to its parent (none for the root).
struct LinkSpec {
  std::string name;
  double mass = 0.05;
  std::vector<Shape> shapes;
  std::string joint, jointType, parent; ///< jointType: revolute, prismatic, continuous, fixed
  Eigen::Vector3d jointXyz = Eigen::Vector3d::Zero(), jointRpy = Eigen::Vector3d::Zero(), axis{0, 0, 1};
  double lower = 0, upper = 0;
  double start = 0; ///< where the joint stands when the object is built (inside [lower, upper])
  /// Coulomb friction (N m or N) and viscous damping (N m s/rad or N s/m) the joint has with no
  /// mechanism rule; negative: none (declared objects) or the sidecar's default (URDF models).
  double friction = 0, damping = 0;
  bool movable() const { return !joint.empty() && jointType != "fixed"; }
};

/// A rule of the hidden mechanism, its kind read once from the file.
struct Rule {
  enum class Kind { Lock, Friction, Spring, Set };
  Kind kind = Kind::Lock;
  std::string joint;  ///< lock, friction, spring
  std::string when;   ///< lock: holds while true; set: applies when true
  std::string name;   ///< set: state variable
  double value = 0;   ///< set: new value; friction: force; spring: stiffness
  double rest = 0;    ///< spring
  bool latch = false; ///< lock: once released, stays released
};

struct ObjectDescription {
  std::string task, instruction;
  std::vector<LinkSpec> links;                    ///< parents before children; from the file's links or its URDF
  std::shared_ptr<urdf::ModelInterface> external; ///< the model a sidecar file names
  std::string externalUrdf;                       ///< that model's text, as read
  std::string meshDir;                            ///< where that model's meshes are
  std::vector<FunctionalPart> parts;
  std::vector<Rule> rules;
  std::vector<std::string> stateNames;
  std::vector<std::string> hidden; ///< parameters that make up the hidden mechanism
  /// Where the base stands: for a sidecar placed on the table, already moved so that the model's
  /// lowest point is at pose.xyz's height and its footprint is centred on pose.xyz.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::AlignedBox3d worldBounds; ///< the model's visual bounds at its start positions, world frame (sidecars)
  double standsUp = 0;             ///< how far placement lifted the model's lowest point off pose.xyz (kPartClearance)
  Eigen::Vector3d lookAt = Eigen::Vector3d::Zero();
  Eigen::Vector3d cameraOffset = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> cameraAlternatives; ///< where the camera was framed (DeclaredObject)
  /// A sidecar that leaves out `look_at` / `camera`: the built object frames its first part
  /// (DeclaredObject), since a model's own origin says nothing about where its parts are.
  bool frameLookAt = false, frameCamera = false;
  Json success; ///< evaluated at run time by the reader
};

/// Reads and checks the object file `text` with `rd` (which names its source in every error
/// and evaluates the expressions in its seeded context, which keeps the parameters).
/// Throws adarpg::Error("object", "<source>: <field>: <problem>"); nlohmann's exceptions for a
/// field of a type no check expected.
ObjectDescription readObjectDescription(const std::string& text, const ObjectReader& rd);

/// Unit axis of a surface name such as "+z"; zero when the name is not one.
Eigen::Vector3d surfaceAxis(const std::string& name);

} // namespace adarpg::sim
