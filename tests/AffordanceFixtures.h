#pragma once
/// Parts, clouds and settings shared by the part affordance test suites.
#include "core/affordance/AffordanceTraining.h"
#include "core/affordance/LabelledPart.h"
#include "core/affordance/PartLibrary.h"
#include "core/common/Error.h"

#include <QString>
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <vector>

namespace adarpg::testfix {

inline std::vector<float> randomCloud(std::int64_t n, std::uint64_t seed, float scale = 1.0f) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  std::vector<float> p(std::size_t(3 * n));
  for (auto& x : p) x = u(g);
  return p;
}

inline float d2(const float* a, const float* b) {
  float s = 0;
  for (int k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

/// Points on every face of the box [-0.02, 0.02] x [-0.02, 0.02] x [0, 0.02], 1 mm apart.
inline std::vector<Eigen::Vector3f> boxSurface() {
  std::vector<Eigen::Vector3f> pts;
  const float h = 0.02f, top = 0.02f, step = 0.001f;
  for (float a = -h; a <= h + 1e-6f; a += step)
    for (float b = -h; b <= h + 1e-6f; b += step) {
      pts.emplace_back(a, b, top); // top face: the affordance surface
      pts.emplace_back(a, b, 0);   // bottom face: the opposite one
    }
  for (float a = -h; a <= h + 1e-6f; a += step)
    for (float z = step; z < top - 1e-6f; z += step) {
      pts.emplace_back(a, -h, z);
      pts.emplace_back(a, h, z);
      pts.emplace_back(-h, a, z);
      pts.emplace_back(h, a, z);
    }
  return pts;
}

inline LabelledPart boxPart() {
  LabelledPart p;
  p.category = "Test";
  p.kind = "box_button";
  p.source = "test:box";
  p.cloud.points = boxSurface();
  p.cloud.normals.assign(p.cloud.points.size(), Eigen::Vector3f::UnitZ());
  p.box.local = Eigen::AlignedBox3f(Eigen::Vector3f(-0.02f, -0.02f, 0), Eigen::Vector3f(0.02f, 0.02f, 0.02f));
  p.surface.normal = Eigen::Vector3f::UnitZ();
  p.surface.offset = 0.02f;
  return p;
}

inline std::vector<Eigen::Vector3f> sphereCloud(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<float> nd(0, 1);
  std::vector<Eigen::Vector3f> c;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f v(nd(g), nd(g), nd(g));
    c.push_back(0.03f * v.normalized() + Eigen::Vector3f(0.5f, 0, 0.2f));
  }
  return c;
}

/// sphereCloud() with its outward normals, as the network takes it.
inline PartCloud sphere(std::size_t n, std::uint64_t seed) {
  PartCloud c;
  c.points = sphereCloud(n, seed);
  for (const auto& p : c.points) c.normals.push_back((p - Eigen::Vector3f(0.5f, 0, 0.2f)).normalized());
  return c;
}

/// The first `n` parts of the library, full surfaces only: a training set that runs in seconds.
inline std::vector<LabelledPart> fewParts(std::size_t n) {
  PartLibraryOptions o;
  o.viewsPerPart = 0;
  auto parts = generatePartLibrary(o);
  parts.resize(n);
  return parts;
}

/// Short training settings writing `checkpoint`.
inline TrainingOptions quickTraining(int epochs, int batch, const QString& checkpoint) {
  TrainingOptions t;
  t.epochs = epochs;
  t.batch = batch;
  t.points = 1024;
  t.checkpoint = checkpoint.toStdString();
  return t;
}

template <class F>
QString errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace adarpg::testfix
