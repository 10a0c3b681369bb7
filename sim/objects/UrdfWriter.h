#pragma once
/// The URDF documents the simulator writes, built as XML in one place: a declared object's
/// model (primitive shapes) and its export (the same links with mesh files). Internal to
/// sim/objects.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace adarpg::sim {

struct UrdfOrigin {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
};

struct UrdfGeometry {
  enum class Kind { Box, Cylinder, Sphere, Mesh };
  Kind kind = Kind::Box;
  Eigen::Vector3d size = Eigen::Vector3d::Zero(); ///< box: sides; cylinder: radius, length; sphere: radius
  std::string mesh;                               ///< a mesh's file name
};

struct UrdfVisual {
  UrdfOrigin origin;
  UrdfGeometry geometry;
  std::string material; ///< empty: no material
  Eigen::Vector3d rgb = Eigen::Vector3d::Ones();
};

struct UrdfCollision {
  UrdfOrigin origin;
  UrdfGeometry geometry;
};

struct UrdfInertial {
  UrdfOrigin origin;
  double mass = 0;
  double ixx = 0, ixy = 0, ixz = 0, iyy = 0, iyz = 0, izz = 0;
};

struct UrdfLink {
  std::string name;
  std::optional<UrdfInertial> inertial;
  std::vector<UrdfVisual> visuals;
  std::vector<UrdfCollision> collisions;
};

struct UrdfJoint {
  std::string name, type; ///< type: revolute, continuous, prismatic, fixed
  UrdfOrigin origin;
  std::string parent, child;
  Eigen::Vector3d axis{0, 0, 1};
  /// lower, upper, effort, velocity; written for every joint but a fixed one
  std::optional<Eigen::Vector4d> limit;
};

struct UrdfDocument {
  std::string name;
  std::vector<UrdfLink> links;
  std::vector<UrdfJoint> joints;
};

/// The document as URDF text; numbers are written with 9 significant digits.
std::string writeUrdf(const UrdfDocument& doc);

} // namespace adarpg::sim
