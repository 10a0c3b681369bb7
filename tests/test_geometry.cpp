// Back-projection of a mask into the part cloud, against a synthetic plane with known pose.
#include "core/common/Error.h"
#include "core/geometry/PartCloud.h"

#include <QtTest>
#include <cmath>
#include <limits>

using namespace adarpg;

namespace {

/// A 160x120 camera 0.8 m above a horizontal plane z = 0.1, looking straight down.
Frame planeFrame() {
  Frame f;
  f.width = 160;
  f.height = 120;
  f.K = {150, 150, 80, 60, 160, 120};
  f.T_world_cam = Eigen::Isometry3d::Identity();
  // Looking down: camera z = world -z, camera x = world x, camera y = world -y.
  f.T_world_cam.linear() << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  f.T_world_cam.translation() = Eigen::Vector3d(0.3, -0.2, 0.9);
  f.rgb.assign(std::size_t(f.width) * f.height * 3, 128);
  f.depth.assign(std::size_t(f.width) * f.height, 0.8f);
  return f;
}

Mask fullMask(const Frame& f, int x0, int y0, int x1, int y1) {
  Mask m;
  m.width = f.width;
  m.height = f.height;
  m.data.assign(std::size_t(f.width) * f.height, 0);
  for (int v = y0; v < y1; ++v)
    for (int u = x0; u < x1; ++u) m.data[std::size_t(v) * f.width + u] = 1;
  return m;
}

} // namespace

class TestGeometry : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void planeBackProjectsOntoThePlane() {
    const Frame f = planeFrame();
    PartCloudParams every; // no cleaning, no down-sampling: one point per pixel
    every.voxelSize = 0;
    every.outlierNeighbours = 0;
    const PartCloud c = backProject(f, fullMask(f, 40, 30, 120, 90), every);
    QCOMPARE(int(c.size()), 80 * 60);
    for (std::size_t i = 0; i < c.size(); ++i) {
      QVERIFY(std::abs(c.points[i].z() - 0.1f) < 1e-4f);
      // Normals face the camera, which is above the plane.
      QVERIFY(c.normals[i].z() > 0.99f);
    }
    // The principal point's pixel lands under the camera; the image x axis is world x.
    const Eigen::Vector3d centre = backProjectPixel(f, 79.5, 59.5, 0.8);
    QVERIFY((centre - Eigen::Vector3d(0.3, -0.2, 0.1)).norm() < 1e-9);
    const Eigen::Vector3d right = backProjectPixel(f, 79.5 + 150, 59.5, 0.8);
    QVERIFY((right - Eigen::Vector3d(0.3 + 0.8, -0.2, 0.1)).norm() < 1e-9);
  }

  void pixelsThatBledAcrossADepthEdgeAreRemoved() {
    Frame f = planeFrame();
    // A few "flying" pixels half-way to the camera, as a mask spilling over a silhouette gives.
    for (int u = 60; u < 64; ++u) f.depth[std::size_t(50) * f.width + u] = 0.4f;
    const Mask m = fullMask(f, 40, 30, 120, 90);
    PartCloudParams raw;
    raw.voxelSize = 0;
    raw.outlierNeighbours = 0;
    const auto highest = [](const PartCloud& c) {
      float z = -1;
      for (const auto& p : c.points) z = std::max(z, p.z());
      return z;
    };
    QVERIFY(highest(backProject(f, m, raw)) > 0.4f);
    const PartCloud cleaned = backProject(f, m); // defaults: outlier removal, every point kept
    QVERIFY2(highest(cleaned) < 0.1f + 1e-4f, "a flying pixel survived the outlier removal");
    QVERIFY(cleaned.size() > 4000 && cleaned.size() <= 4800);
    // Voxels larger than the ~5 mm pixel footprint merge neighbouring pixels.
    PartCloudParams coarse;
    coarse.voxelSize = 0.011;
    const PartCloud sampled = backProject(f, m, coarse);
    QVERIFY2(sampled.size() < cleaned.size() / 2, qPrintable(QString::number(sampled.size())));
  }

  void tiltedPlaneNormal() {
    Frame f = planeFrame();
    // Depth of a plane tilted about the camera's x axis: z_cam = 0.8 + 0.2 * y_cam.
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u) {
        const double yn = (v + 0.5 - f.K.cy) / f.K.fy;
        f.depth[std::size_t(v) * f.width + u] = float(0.8 / (1 - 0.2 * yn));
      }
    const PartCloud c = backProject(f, fullMask(f, 30, 20, 130, 100));
    const Eigen::Vector3f expectCam = Eigen::Vector3f(0, 0.2f, -1).normalized();
    const Eigen::Vector3f expect = (f.T_world_cam.linear().cast<float>() * expectCam).normalized();
    std::size_t good = 0;
    for (const auto& n : c.normals) good += n.dot(expect) > 0.995f;
    QVERIFY2(good > c.size() * 9 / 10, std::to_string(good).c_str());
  }

  void badMasksAreReportedNotPassedOn() {
    Frame f = planeFrame();
    try {
      backProject(f, fullMask(f, 0, 0, 0, 0));
      QFAIL("empty mask accepted");
    } catch (const Error& e) {
      QCOMPARE(QString::fromStdString(e.stage()), QString("lift"));
      QVERIFY(QString(e.what()).contains("empty"));
    }
    // Two pixels on good depth: the grounder found almost nothing, which is what the message says.
    try {
      backProject(f, fullMask(f, 10, 10, 12, 11));
      QFAIL("two-pixel mask accepted");
    } catch (const Error& e) {
      QVERIFY2(QString(e.what()).contains("only 2 pixels") && !QString(e.what()).contains("missing depth"), e.what());
    }
    std::fill(f.depth.begin(), f.depth.end(), std::numeric_limits<float>::quiet_NaN());
    try {
      backProject(f, fullMask(f, 10, 10, 20, 20));
      QFAIL("mask on NaN depth accepted");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("missing depth"));
    }
    Mask wrong;
    wrong.width = 3;
    wrong.height = 3;
    wrong.data.assign(9, 1);
    QVERIFY_THROWS_EXCEPTION(Error, backProject(planeFrame(), wrong));
  }
};

QTEST_GUILESS_MAIN(TestGeometry)
#include "test_geometry.moc"
