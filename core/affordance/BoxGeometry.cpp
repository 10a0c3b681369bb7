#include "core/affordance/BoxGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace adarpg {

std::array<Eigen::Vector3f, 8> boxCorners(const PartBox& box) {
  std::array<Eigen::Vector3f, 8> c;
  const Eigen::Vector3f lo = box.local.min(), hi = box.local.max();
  for (int k = 0; k < 8; ++k)
    c[std::size_t(k)] = box.pose *
                        Eigen::Vector3f(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  return c;
}

PartBox boxFromCorners(const std::array<Eigen::Vector3d, 8>& c, const PartBox& previous) {
  // Each axis is the mean of the box's four edges along it.
  Eigen::Vector3d edge[3];
  for (int a = 0; a < 3; ++a) {
    const int bit = 1 << a;
    edge[a].setZero();
    for (int k = 0; k < 8; ++k)
      if (!(k & bit)) edge[a] += c[std::size_t(k | bit)] - c[std::size_t(k)];
  }
  const Eigen::Matrix3d was = previous.pose.linear().cast<double>();
  const Eigen::Vector3d x = edge[0].norm() > 1e-9 ? edge[0].normalized() : Eigen::Vector3d(was.col(0));
  Eigen::Vector3d y = edge[1] - edge[1].dot(x) * x;
  if (y.norm() <= 1e-9) y = was.col(1) - was.col(1).dot(x) * x;
  y.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = x.cross(y);

  PartBox box;
  if ((R - was).cwiseAbs().maxCoeff() < 1e-5) {
    box.pose = previous.pose;
  } else {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& p : c) centre += p;
    box.pose.linear() = R.cast<float>();
    box.pose.translation() = (centre / 8).cast<float>();
  }
  const Eigen::Isometry3d toBox = box.pose.cast<double>().inverse();
  for (const auto& p : c) box.local.extend((toBox * p).cast<float>());
  return box;
}

bool sameBox(const PartBox& a, const PartBox& b, float tolerance) {
  if (a.local.isEmpty() != b.local.isEmpty()) return false;
  const auto ca = boxCorners(a), cb = boxCorners(b);
  for (std::size_t k = 0; k < 8; ++k)
    if (!((ca[k] - cb[k]).norm() <= tolerance)) return false;
  return true;
}

int pickBoxFace(const PartBox& box, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction, float* at) {
  if (!(direction.squaredNorm() > 0) || box.local.isEmpty()) return -1;
  // In the box's frame the box is axis-aligned: the slabs between its faces, axis by axis.
  const Eigen::Isometry3f toBox = box.pose.inverse();
  const Eigen::Vector3f o = toBox * origin, d = toBox.linear() * direction;
  const Eigen::Vector3f lo = box.local.min(), hi = box.local.max();
  float tNear = -std::numeric_limits<float>::infinity(), tFar = std::numeric_limits<float>::infinity();
  int nearFace = -1, farFace = -1;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (o[a] < lo[a] || o[a] > hi[a]) return -1; // parallel to this slab and outside it
      continue;
    }
    float t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
    int f0 = 2 * a, f1 = 2 * a + 1;
    if (t0 > t1) {
      std::swap(t0, t1);
      std::swap(f0, f1);
    }
    if (t0 > tNear) tNear = t0, nearFace = f0;
    if (t1 < tFar) tFar = t1, farFace = f1;
  }
  if (tNear > tFar || tFar < 0 || nearFace < 0) return -1;
  const bool inside = tNear < 0;
  if (at) *at = inside ? tFar : tNear;
  return inside ? farFace : nearFace;
}

BoxPlacement placementOf(const PartBox& box) {
  BoxPlacement p;
  p.centre = box.pose * box.local.center();
  p.size = box.local.sizes();
  const Eigen::Matrix3f R = box.pose.linear();
  const float toDeg = 180.0f / float(M_PI);
  p.yawPitchRollDeg = Eigen::Vector3f(std::atan2(R(1, 0), R(0, 0)), std::asin(std::clamp(-R(2, 0), -1.0f, 1.0f)),
                                      std::atan2(R(2, 1), R(2, 2))) *
                      toDeg;
  return p;
}

PartBox boxOfPlacement(const BoxPlacement& p) {
  const Eigen::Vector3f r = p.yawPitchRollDeg * (float(M_PI) / 180.0f);
  PartBox box;
  box.pose.linear() = (Eigen::AngleAxisf(r.x(), Eigen::Vector3f::UnitZ()) *
                       Eigen::AngleAxisf(r.y(), Eigen::Vector3f::UnitY()) *
                       Eigen::AngleAxisf(r.z(), Eigen::Vector3f::UnitX()))
                          .toRotationMatrix();
  box.pose.translation() = p.centre;
  box.local = Eigen::AlignedBox3f(-p.size / 2, p.size / 2);
  return box;
}

} // namespace adarpg
