// Headless RGB-D rendering: ids, metric depth, back-projection and image orientation.
#include "core/common/Error.h"
#include "core/geometry/PartCloud.h"
#include "sim/render/OffscreenRenderer.h"

#include <QElapsedTimer>
#include <QThread>
#include <QtTest>

#include <cmath>
#include <map>
#include <memory>
#include <set>

using adarpg::Frame;
using adarpg::sim::OffscreenRenderer;
using adarpg::sim::VisualLink;
using adarpg::sim::VisualShape;

namespace {

constexpr int W = 640, H = 480;
constexpr std::int32_t kWall = 7, kSphere = 42, kPost = 300; // 300 uses two code bytes
constexpr double kWallDistance = 1.5;                        // metres from the eye

// Camera at the origin looking along world +x, world z up: image up is +z, image right is -y.
const Eigen::Vector3d kEye(0, 0, 0.5);
const Eigen::Vector3d kTarget(1, 0, 0.5);

std::vector<VisualLink> scene() {
  // A thin box whose front face is the plane x = kWallDistance, facing the camera.
  VisualLink wall;
  wall.id = kWall;
  wall.name = "wall/panel";
  VisualShape box;
  box.kind = VisualShape::Kind::Box;
  box.size = Eigen::Vector3d(0.1, 1.0, 0.8);
  box.rgb = Eigen::Vector3f(0.2f, 0.4f, 0.9f);
  wall.shapes.push_back(box);

  // A red sphere high up in front of the wall: only in the top half of the image.
  VisualLink ball;
  ball.id = kSphere;
  ball.name = "ball/body";
  VisualShape sph;
  sph.kind = VisualShape::Kind::Sphere;
  sph.size = Eigen::Vector3d(0.08, 0, 0);
  sph.rgb = Eigen::Vector3f(0.95f, 0.05f, 0.05f);
  ball.shapes.push_back(sph);

  // A vertical cylinder (URDF axis z) at the lower left, to exercise the axis change.
  VisualLink post;
  post.id = kPost;
  post.name = "post/body";
  VisualShape cyl;
  cyl.kind = VisualShape::Kind::Cylinder;
  cyl.size = Eigen::Vector3d(0.05, 0.3, 0);
  cyl.rgb = Eigen::Vector3f(0.2f, 0.8f, 0.2f);
  post.shapes.push_back(cyl);
  return {wall, ball, post};
}

Eigen::Isometry3d poseOf(std::int32_t id) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  if (id == kWall) T.translation() = Eigen::Vector3d(kWallDistance + 0.05, 0, 0.5);
  if (id == kSphere) T.translation() = Eigen::Vector3d(1.0, 0.0, 0.75);
  if (id == kPost) T.translation() = Eigen::Vector3d(1.2, 0.25, 0.25);
  return T;
}

std::size_t at(const Frame& f, int u, int v) { return static_cast<std::size_t>(v) * f.width + u; }

// Pixel (column, row) where a world point projects.
Eigen::Vector2d project(const Frame& f, const Eigen::Vector3d& pw) {
  const Eigen::Vector3d pc = f.T_world_cam.inverse() * pw;
  return {f.K.fx * pc.x() / pc.z() + f.K.cx - 0.5, f.K.fy * pc.y() / pc.z() + f.K.cy - 0.5};
}

} // namespace

class TestOffscreenRenderer : public QObject {
  Q_OBJECT

  std::unique_ptr<OffscreenRenderer> renderer_;
  Frame frame_;

private Q_SLOTS:
  void initTestCase() {
    try {
      renderer_ = std::make_unique<OffscreenRenderer>(W, H);
    } catch (const adarpg::Error& e) {
      QSKIP(qPrintable(QString("no headless EGL context on this machine: %1").arg(e.what())));
    }
    renderer_->setLinks(scene());
    renderer_->setView(kEye, kTarget, Eigen::Vector3d::UnitZ(), 50.0);
    frame_ = renderer_->render(poseOf);
  }

  void frameLayout() {
    QCOMPARE(frame_.width, W);
    QCOMPARE(frame_.height, H);
    QCOMPARE(frame_.rgb.size(), std::size_t(W) * H * 3);
    QCOMPARE(frame_.depth.size(), std::size_t(W) * H);
    QCOMPARE(frame_.linkIds.size(), std::size_t(W) * H);
    QVERIFY(frame_.hasGroundTruth());
    QCOMPARE(frame_.labels.size(), std::size_t(3));
    QCOMPARE(frame_.linkIdOf("/panel"), kWall);
    QCOMPARE(frame_.linkIdOf("ball/body"), kSphere);
    QCOMPARE(frame_.linkIdOf("post/body"), kPost);
    const double fy = (H / 2.0) / std::tan(25.0 * M_PI / 180.0);
    QVERIFY(std::abs(frame_.K.fy - fy) < 1e-9);
    QCOMPARE(frame_.K.fx, frame_.K.fy);
    QCOMPARE(frame_.K.cx, W / 2.0);
    QCOMPARE(frame_.K.cy, H / 2.0);
    // OpenCV axes: z forward along +x, x right along -y, y down along -z.
    const Eigen::Matrix3d R = frame_.T_world_cam.linear();
    QVERIFY((R.col(2) - Eigen::Vector3d::UnitX()).norm() < 1e-9);
    QVERIFY((R.col(0) + Eigen::Vector3d::UnitY()).norm() < 1e-9);
    QVERIFY((R.col(1) + Eigen::Vector3d::UnitZ()).norm() < 1e-9);
    QVERIFY((frame_.T_world_cam.translation() - kEye).norm() < 1e-12);
  }

  void idsDecodeExactly() {
    std::map<std::int32_t, std::size_t> counts;
    for (auto id : frame_.linkIds) ++counts[id];
    std::set<std::int32_t> seen;
    for (const auto& [id, c] : counts) seen.insert(id);
    QCOMPARE(seen, (std::set<std::int32_t>{-1, kWall, kSphere, kPost}));
    QCOMPARE(frame_.linkIds[at(frame_, 0, 0)], -1);
    QCOMPARE(frame_.linkIds[at(frame_, W - 1, H - 1)], -1);
    QCOMPARE(frame_.linkIds[at(frame_, W / 2, H / 2)], kWall);
    // Background is exactly where depth is missing.
    for (std::size_t i = 0; i < frame_.linkIds.size(); ++i)
      QCOMPARE(frame_.linkIds[i] == -1, std::isnan(frame_.depth[i]));
    QVERIFY(counts[kSphere] > 500);
    QVERIFY(counts[kPost] > 500);
  }

  void depthAtCentreIsMetric() {
    const int u = W / 2, v = H / 2;
    const float d = frame_.depth[at(frame_, u, v)];
    QVERIFY(std::isfinite(d));
    QVERIFY2(std::abs(d - kWallDistance) < 0.002,
             qPrintable(QString("depth %1 m, expected %2 m").arg(d).arg(kWallDistance)));
    // Off-centre pixels on the same fronto-parallel plane have the same optical-axis depth.
    const float d2 = frame_.depth[at(frame_, u + 120, v + 100)];
    QCOMPARE(frame_.linkIds[at(frame_, u + 120, v + 100)], kWall);
    QVERIFY2(std::abs(d2 - kWallDistance) < 0.002, qPrintable(QString("off-centre %1").arg(d2)));
  }

  void backProjectionHitsTheWall() {
    const int u = W / 2 + 120, v = H / 2 + 100;
    const float d = frame_.depth[at(frame_, u, v)];
    const Eigen::Vector3d p = adarpg::backProjectPixel(frame_, u, v, d);
    const Eigen::Vector3d pc(u + 0.5 - frame_.K.cx, v + 0.5 - frame_.K.cy, frame_.K.fy);
    const double s = kWallDistance / pc.z();
    const Eigen::Vector3d expected(kWallDistance, -pc.x() * s, 0.5 - pc.y() * s);
    QVERIFY2((p - expected).norm() < 0.003, qPrintable(QString("got (%1 %2 %3), expected (%4 %5 %6)")
                                                           .arg(p.x())
                                                           .arg(p.y())
                                                           .arg(p.z())
                                                           .arg(expected.x())
                                                           .arg(expected.y())
                                                           .arg(expected.z())));
    const Eigen::Vector3d pCentre = adarpg::backProjectPixel(frame_, W / 2, H / 2,
                                                             frame_.depth[at(frame_, W / 2, H / 2)]);
    // Pixel (W/2, H/2) is centred half a pixel right of and below the optical axis.
    const double px = kWallDistance / frame_.K.fy * 0.5;
    QVERIFY((pCentre - Eigen::Vector3d(kWallDistance, -px, 0.5 - px)).norm() < 0.003);
  }

  void redSphereIsInTheTopRows() {
    const Eigen::Vector2d c = project(frame_, poseOf(kSphere).translation());
    QVERIFY(c.y() < H / 2.0 - 40); // by construction the sphere is in the upper half
    const int u = int(std::lround(c.x())), v = int(std::lround(c.y()));
    QCOMPARE(frame_.linkIds[at(frame_, u, v)], kSphere);
    const std::uint8_t* px = frame_.rgb.data() + 3 * at(frame_, u, v);
    QVERIFY2(px[0] > 120 && px[0] > 2 * px[1] && px[0] > 2 * px[2],
             qPrintable(QString("rgb %1 %2 %3").arg(px[0]).arg(px[1]).arg(px[2])));
    // No sphere pixel in the lower half.
    for (int y = H / 2; y < H; ++y)
      for (int x = 0; x < W; ++x) QVERIFY(frame_.linkIds[at(frame_, x, y)] != kSphere);
    // The background is light grey and the wall bluish.
    const std::uint8_t* bg = frame_.rgb.data() + 3 * at(frame_, 2, 2);
    QVERIFY(bg[0] > 180 && bg[1] > 180 && bg[2] > 180);
    const std::uint8_t* wall = frame_.rgb.data() + 3 * at(frame_, W / 2, H / 2 + 60);
    QVERIFY(wall[2] > wall[0] + 40);
  }

  void cylinderStandsUpright() {
    // Axis along world z: taller than wide on screen.
    int top = H, bottom = -1, left = W, right = -1;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (frame_.linkIds[at(frame_, x, y)] == kPost) {
          top = std::min(top, y), bottom = std::max(bottom, y);
          left = std::min(left, x), right = std::max(right, x);
        }
    QVERIFY(bottom > top && right > left);
    QVERIFY2(bottom - top > 2 * (right - left),
             qPrintable(QString("%1 x %2 pixels").arg(right - left).arg(bottom - top)));
    // The post is to the camera's right (world -y is image right; it is at +y: left).
    QVERIFY(right < W / 2);
  }

  void posesMoveAndColoursSurviveRepeatedPasses() {
    // Move the sphere down into the lower half; the next frame must follow it.
    auto moved = [](std::int32_t id) {
      Eigen::Isometry3d T = poseOf(id);
      if (id == kSphere) T.translation().z() = 0.3;
      return T;
    };
    const Frame f = renderer_->render(moved);
    const Eigen::Vector2d c = project(f, moved(kSphere).translation());
    QVERIFY(c.y() > H / 2.0);
    const int u = int(std::lround(c.x())), v = int(std::lround(c.y()));
    QCOMPARE(f.linkIds[at(f, u, v)], kSphere);
    const std::uint8_t* px = f.rgb.data() + 3 * at(f, u, v);
    QVERIFY(px[0] > 120 && px[0] > 2 * px[1]);
    // The first frame's pixels do not change when the same poses are rendered again.
    const Frame again = renderer_->render(poseOf);
    QVERIFY(again.rgb == frame_.rgb);
    QVERIFY(again.linkIds == frame_.linkIds);
  }

  void rendersFromAnotherThread() {
    Frame f;
    std::unique_ptr<QThread> t(QThread::create([&] { f = renderer_->render(poseOf); }));
    t->start();
    QVERIFY(t->wait(30000));
    QVERIFY(f.linkIds == frame_.linkIds);
  }

  void rejectsBadInput() {
    VisualLink bad;
    bad.id = -1;
    bad.name = "bad/link";
    QVERIFY_THROWS_EXCEPTION(adarpg::Error, renderer_->setLinks({bad}));
    QVERIFY_THROWS_EXCEPTION(adarpg::Error, renderer_->setView(kEye, kTarget, Eigen::Vector3d::UnitX(), 50.0));
  }

  void secondRendererSharesTheDisplay() {
    {
      OffscreenRenderer small(64, 48);
      small.setLinks(scene());
      small.setView(kEye, kTarget, Eigen::Vector3d::UnitZ(), 50.0);
      const Frame f = small.render(poseOf);
      QCOMPARE(f.linkIds[at(f, 32, 24)], kWall);
    }
    // Destroying one renderer must leave the shared EGL display usable for the other.
    const Frame f = renderer_->render(poseOf);
    QVERIFY(f.linkIds == frame_.linkIds);
  }

  void calibratedCameraDrawsWhereItsIntrinsicsProject() {
    // A real camera's K: focal lengths that differ, the principal point off the centre.
    OffscreenRenderer real(W, H);
    real.setLinks(scene());
    adarpg::Intrinsics K{470.0, 500.0, 290.0, 262.0, W, H};
    real.setCamera(K, frame_.T_world_cam);
    const Frame f = real.render(poseOf);
    QCOMPARE(f.K.fx, K.fx);
    QCOMPARE(f.K.cy, K.cy);
    QVERIFY(f.T_world_cam.isApprox(frame_.T_world_cam));
    // The sphere's drawn pixels centre where K projects its centre.
    double su = 0, sv = 0, n = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (f.linkIds[at(f, x, y)] == kSphere) su += x, sv += y, ++n;
    QVERIFY(n > 300);
    const Eigen::Vector2d c = project(f, poseOf(kSphere).translation());
    QVERIFY2(
        std::abs(su / n - c.x()) < 1.0 && std::abs(sv / n - c.y()) < 1.0,
        qPrintable(QString("drawn at (%1, %2), projected at (%3, %4)").arg(su / n).arg(sv / n).arg(c.x()).arg(c.y())));
    // Depth stays metric along the optical axis; back-projecting a wall pixel lands on the wall.
    const int u = 400, v = 300;
    QCOMPARE(f.linkIds[at(f, u, v)], kWall);
    const float d = f.depth[at(f, u, v)];
    QVERIFY2(std::abs(d - kWallDistance) < 0.002, qPrintable(QString("depth %1").arg(d)));
    QVERIFY(std::abs(adarpg::backProjectPixel(f, u, v, d).x() - kWallDistance) < 0.003);
    K.width = W / 2;
    QVERIFY_THROWS_EXCEPTION(adarpg::Error, real.setCamera(K, frame_.T_world_cam));
  }

  void framesPerSecond() {
    constexpr int kFrames = 30;
    QElapsedTimer timer;
    timer.start();
    for (int i = 0; i < kFrames; ++i) {
      auto pose = [i](std::int32_t id) {
        Eigen::Isometry3d T = poseOf(id);
        T.translation().y() += 0.002 * i;
        return T;
      };
      const Frame f = renderer_->render(pose);
      QCOMPARE(f.width, W);
    }
    const double fps = kFrames * 1000.0 / std::max<qint64>(1, timer.elapsed());
    qDebug("%dx%d RGB + depth + ids: %.1f frames/s", W, H, fps);
  }

  void cleanupTestCase() { renderer_.reset(); }
};

QTEST_GUILESS_MAIN(TestOffscreenRenderer)
#include "test_offscreen_renderer.moc"
