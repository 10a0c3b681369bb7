// The part box as a person handles it, logic tier: the face under a click's ray, the box back
// from a widget's dragged corners, and centre / size / angles as typed.
#include "core/affordance/BoxFit.h"
#include "core/affordance/BoxGeometry.h"

#include <QtTest>

#include <limits>
#include <random>

using namespace adarpg;

namespace {

PartBox turnedBox() {
  PartBox b;
  b.pose = Eigen::Translation3f(0.4f, -0.1f, 0.3f) * Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 2, 3).normalized());
  b.local = Eigen::AlignedBox3f(Eigen::Vector3f(-0.03f, -0.01f, 0.0f), Eigen::Vector3f(0.05f, 0.02f, 0.015f));
  return b;
}

/// The first face the ray meets, by intersecting it with each face's plane and keeping the
/// nearest hit inside that face's rectangle: the slow way, to check the fast one.
int firstFaceByPlanes(const PartBox& b, const Eigen::Vector3f& o, const Eigen::Vector3f& d, float* at) {
  int best = -1;
  float bestT = std::numeric_limits<float>::infinity();
  for (int f = 0; f < kBoxFaces; ++f) {
    const SurfacePlane s = boxFacePlane(b, f);
    const float den = s.normal.dot(d);
    if (den >= 0) continue; // entering faces face the ray
    const float t = (s.offset - s.normal.dot(o)) / den;
    if (t < 0) continue;
    const Eigen::Vector3f local = b.pose.inverse() * (o + t * d);
    bool inside = true;
    for (int a = 0; a < 3; ++a)
      if (a != f / 2) inside = inside && local[a] >= b.local.min()[a] - 1e-6f && local[a] <= b.local.max()[a] + 1e-6f;
    if (inside && t < bestT) best = f, bestT = t;
  }
  if (at) *at = bestT;
  return best;
}

} // namespace

class TestBoxGeometry : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void aRayTowardEachFacePicksThatFace() {
    const PartBox b = turnedBox();
    for (int f = 0; f < kBoxFaces; ++f) {
      const SurfacePlane s = boxFacePlane(b, f);
      Eigen::Vector3f local = b.local.center();
      local[f / 2] = f % 2 ? b.local.max()[f / 2] : b.local.min()[f / 2];
      const Eigen::Vector3f centre = b.pose * local, origin = centre + 0.5f * s.normal;
      float at = 0;
      QCOMPARE(pickBoxFace(b, origin, -s.normal, &at), f);
      QVERIFY(std::abs(at - 0.5f) < 1e-4f);
      // Slightly off the normal, still through the face: the same face.
      QCOMPARE(pickBoxFace(b, origin, -s.normal + 0.01f * s.normal.unitOrthogonal()), f);
      // From inside the box, the face the ray leaves through.
      QCOMPARE(pickBoxFace(b, b.pose * b.local.center(), s.normal), f);
    }
  }

  void misses() {
    const PartBox b = turnedBox();
    const Eigen::Vector3f c = b.pose * b.local.center(), x = b.pose.linear().col(0);
    const Eigen::Vector3f y = b.pose.linear().col(1);
    QCOMPARE(pickBoxFace(b, c + 0.5f * x, x), -1);             // pointing away
    QCOMPARE(pickBoxFace(b, c + 0.5f * x + 0.1f * y, -x), -1); // passes beside it, parallel
    QCOMPARE(pickBoxFace(b, c + 0.5f * x, Eigen::Vector3f::Zero()), -1);
    PartBox empty;
    QCOMPARE(pickBoxFace(empty, c + 0.5f * x, -x), -1);
  }

  void agreesWithPlaneByPlaneIntersection() {
    const PartBox b = turnedBox();
    const Eigen::Vector3f c = b.pose * b.local.center();
    std::mt19937 g(3);
    std::normal_distribution<float> n(0, 1);
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3f from = c + 0.3f * Eigen::Vector3f(n(g), n(g), n(g)).normalized();
      const Eigen::Vector3f toward = c + 0.04f * Eigen::Vector3f(n(g), n(g), n(g));
      const Eigen::Vector3f d = (toward - from).normalized();
      float t = 0, tRef = 0;
      const int f = pickBoxFace(b, from, d, &t), ref = firstFaceByPlanes(b, from, d, &tRef);
      QCOMPARE(f, ref);
      if (f >= 0) {
        QVERIFY(std::abs(t - tRef) < 1e-4f);
        ++hits;
      }
    }
    QVERIFY2(hits > 300 && hits < 1900, qPrintable(QString::number(hits))); // both hits and misses were tried
  }

  void cornersGiveTheBoxBack() {
    const PartBox b = turnedBox();
    std::array<Eigen::Vector3d, 8> corners;
    const auto c = boxCorners(b);
    for (std::size_t k = 0; k < 8; ++k) corners[k] = c[k].cast<double>();
    const PartBox same = boxFromCorners(corners, b);
    QVERIFY(sameBox(same, b));
    QVERIFY(same.pose.isApprox(b.pose)); // unchanged axes keep the pose
    // Corner 7 is the max of every axis; corner 0 the min of every axis.
    QVERIFY((c[7] - b.pose * b.local.max()).norm() < 1e-6f);
    QVERIFY((c[0] - b.pose * b.local.min()).norm() < 1e-6f);
  }

  void aDraggedFaceResizesOnlyThatSide() {
    const PartBox b = turnedBox();
    std::array<Eigen::Vector3d, 8> corners;
    const auto c = boxCorners(b);
    const Eigen::Vector3d x = b.pose.linear().col(0).cast<double>();
    for (std::size_t k = 0; k < 8; ++k) corners[k] = c[k].cast<double>() + ((k & 1) ? 0.01 : 0.0) * x;
    const PartBox moved = boxFromCorners(corners, b);
    QVERIFY(moved.pose.isApprox(b.pose));
    QVERIFY(std::abs(moved.local.max().x() - (b.local.max().x() + 0.01f)) < 1e-5f);
    QVERIFY((moved.local.min() - b.local.min()).norm() < 1e-5f);
    QVERIFY(std::abs(moved.local.max().y() - b.local.max().y()) < 1e-5f);
  }

  void turnedCornersTurnThePose() {
    const PartBox b = turnedBox();
    const Eigen::Vector3d centre = (b.pose * b.local.center()).cast<double>();
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    std::array<Eigen::Vector3d, 8> corners;
    const auto c = boxCorners(b);
    for (std::size_t k = 0; k < 8; ++k) corners[k] = centre + turn * (c[k].cast<double>() - centre);
    const PartBox turned = boxFromCorners(corners, b);
    QVERIFY((turned.pose.linear() - (turn * b.pose.linear().cast<double>()).cast<float>()).norm() < 1e-5f);
    QVERIFY((turned.local.sizes() - b.local.sizes()).norm() < 1e-5f);
    QVERIFY((turned.pose * turned.local.center() - centre.cast<float>()).norm() < 1e-5f);
    QVERIFY(!sameBox(turned, b));
    checkBox(turned); // a rotation, not just any matrix
  }

  void typedPlacementRoundTrips() {
    const PartBox b = turnedBox();
    const BoxPlacement p = placementOf(b);
    QVERIFY((p.centre - b.pose * b.local.center()).norm() < 1e-6f);
    QVERIFY((p.size - b.local.sizes()).norm() < 1e-6f);
    QVERIFY(sameBox(boxOfPlacement(p), b, 1e-5f));
    BoxPlacement q;
    q.centre = {0.1f, 0.2f, 0.3f};
    q.size = {0.04f, 0.02f, 0.01f};
    q.yawPitchRollDeg = {30, 0, 0};
    const PartBox yawed = boxOfPlacement(q);
    QVERIFY((yawed.pose.linear().col(0) - Eigen::Vector3f(std::cos(0.5236f), std::sin(0.5236f), 0)).norm() < 1e-4f);
    QVERIFY((placementOf(yawed).yawPitchRollDeg - q.yawPitchRollDeg).norm() < 1e-3f);
  }
};

QTEST_APPLESS_MAIN(TestBoxGeometry)
#include "test_box_geometry.moc"
