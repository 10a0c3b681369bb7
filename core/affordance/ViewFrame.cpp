#include "core/affordance/ViewFrame.h"

#include <Eigen/Geometry>
#include <cmath>

namespace adarpg {

Eigen::Matrix3f viewRotation(const PartCloud& cloud) {
  if (!cloud.viewpoint || cloud.points.empty()) return Eigen::Matrix3f::Identity();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud.points) sum += p.cast<double>();
  const Eigen::Vector3f toEye = *cloud.viewpoint - (sum / double(cloud.points.size())).cast<float>();
  if (!toEye.allFinite() || std::hypot(toEye.x(), toEye.y()) < 1e-3f) return Eigen::Matrix3f::Identity();
  const float azimuth = std::atan2(toEye.y(), toEye.x());
  return Eigen::AngleAxisf(float(M_PI) - azimuth, Eigen::Vector3f::UnitZ()).toRotationMatrix();
}

} // namespace adarpg
