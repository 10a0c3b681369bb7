#include "core/affordance/BoxFit.h"
#include "core/common/Error.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace adarpg {

PartBox fitOrientedBox(const PartCloud& cloud) {
  const auto& pts = cloud.points;
  if (pts.empty()) throw Error("annotate", "cannot fit a box: the cloud is empty");
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) throw Error("annotate", "cannot fit a box: point " + std::to_string(i) + " is not finite");
    mean += pts[i].cast<double>();
  }
  mean /= double(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) {
    const Eigen::Vector3d d = p.cast<double>() - mean;
    cov += d * d.transpose();
  }
  // Eigenvalues come smallest first; the box's x axis is the longest direction.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Matrix3d R;
  R.col(0) = eig.eigenvectors().col(2);
  R.col(1) = eig.eigenvectors().col(1);
  // A sign convention makes the fit the same for the same points whatever the solver returns.
  for (int a = 0; a < 2; ++a) {
    int k = 0;
    R.col(a).cwiseAbs().maxCoeff(&k);
    if (R(k, a) < 0) R.col(a) = -R.col(a);
  }
  R.col(2) = R.col(0).cross(R.col(1)).normalized();
  PartBox box;
  box.pose.linear() = R.cast<float>();
  box.pose.translation() = mean.cast<float>();
  const Eigen::Isometry3f toBox = box.pose.inverse();
  for (const auto& p : pts) box.local.extend(toBox * p);
  return box;
}

SurfacePlane boxFacePlane(const PartBox& box, int face) {
  if (face < 0 || face >= kBoxFaces) throw Error("annotate", "box face " + std::to_string(face) + " is not one of 0-5");
  const int axis = face / 2;
  const float sign = face % 2 ? 1.0f : -1.0f;
  Eigen::Vector3f local = box.local.center();
  local[axis] = face % 2 ? box.local.max()[axis] : box.local.min()[axis];
  SurfacePlane s;
  s.normal = (sign * box.pose.linear().col(axis)).normalized();
  s.offset = s.normal.dot(box.pose * local);
  return s;
}

std::string boxFaceName(int face) {
  static const char* names[kBoxFaces] = {"-x", "+x", "-y", "+y", "-z", "+z"};
  return face >= 0 && face < kBoxFaces ? names[face] : "";
}

int parseBoxFace(const std::string& name) {
  for (int f = 0; f < kBoxFaces; ++f)
    if (boxFaceName(f) == name) return f;
  return -1;
}

int faceOfPlane(const PartBox& box, const SurfacePlane& plane) {
  for (int f = 0; f < kBoxFaces; ++f) {
    const SurfacePlane s = boxFacePlane(box, f);
    if (s.normal.dot(plane.normal) > 0.9998f && std::abs(s.offset - plane.offset) < 1e-3f) return f;
  }
  return -1;
}

void checkBox(const PartBox& box) {
  const Eigen::Vector3f size = box.local.sizes();
  if (box.local.isEmpty() || !size.allFinite() || size.minCoeff() < 1e-4f)
    throw Error("annotate", "the bounding box is degenerate: every side must be at least 0.1 mm (sizes " +
                                std::to_string(size.x()) + " x " + std::to_string(size.y()) + " x " +
                                std::to_string(size.z()) + " m)");
  const Eigen::Matrix3f R = box.pose.linear();
  if (!box.pose.matrix().allFinite() || (R.transpose() * R - Eigen::Matrix3f::Identity()).norm() > 1e-3f ||
      R.determinant() < 0)
    throw Error("annotate", "the bounding box's pose is not a rotation and translation");
}

} // namespace adarpg
