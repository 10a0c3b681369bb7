#pragma once
/// Conversion of urdfdom poses to Eigen, shared by the world builder and the kinematics.
#include <Eigen/Geometry>
#include <urdf_model/pose.h>

namespace adarpg::sim {

inline Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
  e.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  e.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return e;
}

} // namespace adarpg::sim
