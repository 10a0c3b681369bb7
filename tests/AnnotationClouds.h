#pragma once
// A part cloud for the annotation suites: points on the surface of an oriented box, with
// outward normals, reproducible from a seed.
#include "core/geometry/PartCloud.h"

#include <random>

namespace adarpg::test {

inline PartCloud boxSurfaceCloud(std::size_t n, const Eigen::Vector3f& half = {0.03f, 0.015f, 0.01f},
                                 std::uint64_t seed = 7) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<float> u(-1, 1);
  std::uniform_int_distribution<int> face(0, 5);
  const Eigen::Isometry3f T = Eigen::Translation3f(0.4f, -0.1f, 0.3f) *
                              Eigen::AngleAxisf(0.4f, Eigen::Vector3f::UnitZ());
  PartCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const int f = face(g), axis = f / 2;
    Eigen::Vector3f p(u(g) * half.x(), u(g) * half.y(), u(g) * half.z()), nrm = Eigen::Vector3f::Zero();
    p[axis] = (f % 2 ? 1 : -1) * half[axis];
    nrm[axis] = f % 2 ? 1.0f : -1.0f;
    c.points.push_back(T * p);
    c.normals.push_back(T.linear() * nrm);
  }
  c.viewpoint = Eigen::Vector3f(1.0f, 0.0f, 0.8f);
  return c;
}

} // namespace adarpg::test
