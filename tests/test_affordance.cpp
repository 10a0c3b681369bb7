// The part affordance network, logic tier: point ops against brute force, the network's errors
// and weight files, and how the model scores clouds (any size, any thread count, the part
// rather than the room), with normals oriented toward the camera.
#include "tests/AffordanceFixtures.h"
#include "core/affordance/Annotation.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PointNet2.h"
#include "core/affordance/PointNetAffordance.h"
#include "core/affordance/PointOps.h"
#include "core/affordance/ViewFrame.h"
#include "core/geometry/CloudNormals.h"

#include <QTemporaryDir>
#include <QtTest>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

using namespace adarpg;
using namespace adarpg::testfix;

class TestAffordance : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void furthestPointSamplingMatchesBruteForce() {
    for (std::uint64_t seed : {1, 2, 3}) {
      const std::int64_t n = 300, m = 60;
      const auto p = randomCloud(n, seed);
      // Brute force: after each pick, recompute every point's distance to all picks so far.
      std::vector<std::int64_t> ref{0};
      while (std::int64_t(ref.size()) < m) {
        float best = -1;
        std::int64_t bi = 0;
        for (std::int64_t i = 0; i < n; ++i) {
          float md = std::numeric_limits<float>::max();
          for (auto c : ref) md = std::min(md, d2(&p[3 * i], &p[3 * c]));
          if (md > best) {
            best = md;
            bi = i;
          }
        }
        ref.push_back(bi);
      }
      QCOMPARE(pointops::furthestPointSample(p.data(), n, m), ref);
    }
    const auto p = randomCloud(10, 4);
    QVERIFY(errorOf([&] { pointops::furthestPointSample(p.data(), 10, 11); }).contains("at least"));
  }

  void ballQueryMatchesBruteForce() {
    const std::int64_t n = 400, m = 40;
    const int k = 8;
    const auto p = randomCloud(n, 5);
    const auto c = randomCloud(m, 6, 1.4f); // some centres outside the cloud
    for (float r : {0.05f, 0.2f, 0.5f}) {
      const auto got = pointops::ballQuery(p.data(), n, c.data(), m, r, k);
      for (std::int64_t j = 0; j < m; ++j) {
        std::vector<std::int64_t> in;
        for (std::int64_t i = 0; i < n; ++i)
          if (d2(&p[3 * i], &c[3 * j]) < r * r) in.push_back(i);
        if (in.empty()) { // the nearest point stands in
          std::int64_t bi = 0;
          for (std::int64_t i = 1; i < n; ++i)
            if (d2(&p[3 * i], &c[3 * j]) < d2(&p[3 * bi], &c[3 * j])) bi = i;
          in.push_back(bi);
        }
        if (int(in.size()) > k) in.resize(k);
        for (int s = 0; s < k; ++s) QCOMPARE(got[std::size_t(j * k + s)], s < int(in.size()) ? in[s] : in[0]);
      }
    }
  }

  void threeNearestMatchesBruteForce() {
    const std::int64_t n = 250, q = 120;
    const auto known = randomCloud(n, 7);
    const auto queries = randomCloud(q, 8, 1.5f);
    const auto got = pointops::threeNearest(queries.data(), q, known.data(), n);
    for (std::int64_t j = 0; j < q; ++j) {
      std::vector<std::pair<float, std::int64_t>> all;
      for (std::int64_t i = 0; i < n; ++i) all.push_back({d2(&queries[3 * j], &known[3 * i]), i});
      std::sort(all.begin(), all.end());
      for (int s = 0; s < 3; ++s) {
        QCOMPARE(got.index[std::size_t(3 * j + s)], all[s].second);
        QCOMPARE(got.dist2[std::size_t(3 * j + s)], all[s].first);
      }
    }
    QVERIFY(errorOf([&] { pointops::threeNearest(queries.data(), q, known.data(), 2); }).contains("at least 3"));
  }

  void networkRejectsBadClouds() {
    PointNet2 net;
    QVERIFY(errorOf([&] { net.predict({PartCloud{}}); }).contains("empty"));
    QVERIFY(errorOf([&] { net.predict({sphere(500, 1)}); }).contains("fewer than the 1024"));
    auto c = sphere(1100, 1);
    c.points[7].x() = std::numeric_limits<float>::quiet_NaN();
    QVERIFY(errorOf([&] { net.predict({c}); }).contains("NaN"));
    c = sphere(1100, 1);
    c.normals[9].z() = std::numeric_limits<float>::infinity();
    QVERIFY(errorOf([&] { net.predict({c}); }).contains("normal"));
    c.normals.pop_back();
    QVERIFY(errorOf([&] { net.predict({c}); }).contains("1099 normals"));
  }

  void weightsRoundTripAndBadFiles() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("w.pt").toStdString();
    PointNet2 net(PointNet2Config{}, 5);
    net.save(path, "test weights");
    PointNet2 back = PointNet2::load(path);
    QCOMPARE(back.note(), std::string("test weights"));
    const auto cloud = sphere(1500, 2);
    QCOMPARE(back.predict({cloud}), net.predict({cloud}));
    // Wider layers are stored with the weights and come back as such.
    PointNet2Config wide;
    wide.width = 2;
    PointNet2 wideNet(wide, 5);
    QVERIFY(wideNet.parameterCount() > 3 * net.parameterCount());
    const std::string widePath = dir.filePath("wide.pt").toStdString();
    wideNet.save(widePath);
    PointNet2 wideBack = PointNet2::load(widePath);
    QCOMPARE(wideBack.config().width, 2);
    QCOMPARE(wideBack.predict({cloud}), wideNet.predict({cloud}));
    wide.width = 0;
    QVERIFY(errorOf([&] { PointNet2 bad(wide); }).contains("width"));

    const std::string missing = dir.filePath("none.pt").toStdString();
    QVERIFY(errorOf([&] { PointNet2::load(missing); }).contains("none.pt"));
    QVERIFY(errorOf([&] { PointNetAffordance m(missing); }).contains("none.pt"));
    QFile junk(dir.filePath("junk.pt"));
    QVERIFY(junk.open(QIODevice::WriteOnly));
    junk.write(QByteArray(4096, 'x'));
    junk.close();
    QVERIFY(errorOf([&] { PointNet2::load(junk.fileName().toStdString()); }).contains("junk.pt"));
    // A truncated archive is corrupt too.
    QFile whole(QString::fromStdString(path));
    QVERIFY(whole.open(QIODevice::ReadOnly));
    const QByteArray bytes = whole.readAll();
    QFile cut(dir.filePath("cut.pt"));
    QVERIFY(cut.open(QIODevice::WriteOnly));
    cut.write(bytes.left(bytes.size() / 2));
    cut.close();
    QVERIFY(errorOf([&] { PointNet2::load(cut.fileName().toStdString()); }).contains("cut.pt"));
  }

  void affordanceModelScoresAnyCloudSize() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("w.pt").toStdString();
    PointNet2(PointNet2Config{}, 9).save(path);
    PointNetAffordance model(path);
    for (std::size_t n : {std::size_t(5), std::size_t(300), std::size_t(3000)}) {
      PartCloud c;
      c.points = sphereCloud(n, n);
      const auto s = model.score(c);
      QCOMPARE(s.size(), n);
      for (float v : s) QVERIFY(v >= 0 && v <= 1);
      QCOMPARE(model.score(c), s); // the same cloud, the same scores
    }
    PartCloud empty;
    QVERIFY(errorOf([&] { model.score(empty); }).contains("empty"));
    PartCloud nan;
    nan.points = sphereCloud(50, 1);
    nan.points[3].y() = std::numeric_limits<float>::infinity();
    QVERIFY(errorOf([&] { model.score(nan); }).contains("NaN"));
  }

  void normalsAreEstimatedTowardTheCamera() {
    // The top face of a box seen from above: normals up; without a camera, away from the
    // centroid; and a part set whose PLY has no normals gets them on loading.
    LabelledPart part = boxPart();
    PartCloud c = part.cloud;
    c.viewpoint = Eigen::Vector3f(0, 0, 0.5f);
    estimateNormals(c);
    QCOMPARE(c.normals.size(), c.points.size());
    int up = 0, top = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      QVERIFY(std::abs(c.normals[i].norm() - 1) < 1e-4f);
      QVERIFY(c.normals[i].dot(*c.viewpoint - c.points[i]) >= 0); // every normal faces the camera
      if (std::abs(c.points[i].z() - 0.02f) < 1e-6f && c.points[i].head<2>().cwiseAbs().maxCoeff() < 0.015f) {
        ++top;
        up += c.normals[i].z() > 0.95f;
      }
    }
    QVERIFY(top > 100);
    QCOMPARE(up, top);
    c.viewpoint.reset();
    estimateNormals(c);
    const Eigen::Vector3f centroid(0, 0, 0.01f);
    int outward = 0;
    for (std::size_t i = 0; i < c.points.size(); ++i) outward += c.normals[i].dot(c.points[i] - centroid) > 0;
    QVERIFY(outward > int(c.points.size()) * 95 / 100);

    QTemporaryDir dir;
    part.cloud.normals.assign(part.cloud.size(), Eigen::Vector3f::Zero());
    part.cloud.viewpoint = Eigen::Vector3f(0, 0, 0.5f);
    annotateInPlace(part);
    saveDataset(dir.path().toStdString(), {part});
    const LabelledPart back = loadPart(dir.filePath("0000.json").toStdString());
    QCOMPARE(back.cloud.normals.size(), back.cloud.size());
    for (std::size_t i = 0; i < back.cloud.size(); ++i) QVERIFY(!back.cloud.normals[i].isZero());
  }

  void viewFrameTurnsTheCameraToMinusX() {
    PartCloud c;
    c.points = sphereCloud(200, 3);
    const Eigen::Vector3f centre(0.5f, 0, 0.2f);
    for (float azimuth : {0.0f, 1.0f, 2.5f, -2.0f}) {
      c.viewpoint = centre + Eigen::Vector3f(0.6f * std::cos(azimuth), 0.6f * std::sin(azimuth), 0.4f);
      const Eigen::Vector3f toEye = viewRotation(c) * (*c.viewpoint - centre);
      QVERIFY2(toEye.x() < -0.59f && std::abs(toEye.y()) < 0.01f, qPrintable(QString::number(azimuth)));
      QVERIFY(std::abs(toEye.z() - 0.4f) < 1e-5f); // up stays up
    }
    c.viewpoint = centre + Eigen::Vector3f(0, 0, 0.7f); // straight above: nothing to turn by
    QVERIFY(viewRotation(c).isIdentity());
    c.viewpoint.reset();
    QVERIFY(viewRotation(c).isIdentity());
  }

  void scoresFollowThePartNotTheRoom() {
    // The same part seen from the same side, elsewhere in the room and turned with its
    // camera about the vertical, gets the same scores; twice as large (to the trained model),
    // or without its camera, it does not.
    QTemporaryDir dir;
    const std::string path = dir.filePath("w.pt").toStdString();
    PointNet2(PointNet2Config{}, 9).save(path);
    PointNetAffordance model(path);
    PartCloud a;
    for (const auto& p : sphereCloud(2500, 8))
      a.points.push_back(Eigen::Vector3f(0.5f, 0, 0.2f) +
                         (p - Eigen::Vector3f(0.5f, 0, 0.2f)).cwiseProduct(Eigen::Vector3f(2.0f, 1.0f, 0.6f)));
    a.viewpoint = Eigen::Vector3f(0.0f, 0.3f, 0.6f);
    const Eigen::Isometry3f move = Eigen::Translation3f(0.3f, -0.4f, 0.05f) *
                                   Eigen::AngleAxisf(1.1f, Eigen::Vector3f::UnitZ());
    PartCloud b = a;
    for (auto& p : b.points) p = move * p;
    b.viewpoint = move * *a.viewpoint;
    auto worst = [&] {
      const auto sa = model.score(a), sb = model.score(b);
      float w = 0;
      for (std::size_t i = 0; i < sa.size(); ++i) w = std::max(w, std::abs(sa[i] - sb[i]));
      return w;
    };
    const float seen = worst();
    QVERIFY2(seen < 1e-3f, qPrintable(QString::number(seen)));
    // The same shape twice as large, seen from twice as far, is another part to the trained
    // model: a pen cap and a bar handle stood upright differ in size alone once scaled into
    // the unit sphere.
    PointNetAffordance trained;
    PartCloud big = a;
    const Eigen::Vector3f centre(0.5f, 0, 0.2f);
    for (auto& p : big.points) p = centre + 2.0f * (p - centre);
    big.viewpoint = centre + 2.0f * (*a.viewpoint - centre);
    const auto sa = trained.score(a), sBig = trained.score(big);
    float changed = 0;
    for (std::size_t i = 0; i < sa.size(); ++i) changed = std::max(changed, std::abs(sa[i] - sBig[i]));
    QVERIFY2(changed > 0.05f, qPrintable(QString::number(changed)));
    a.viewpoint.reset();
    b.viewpoint.reset();
    QVERIFY(worst() > 1e-3f);
  }

  void oneCloudScoresAlikeOnAnyThreadCount() {
    // One cloud: ball query and three-nearest-neighbour search split over the threads.
    PointNet2 net(PointNet2Config{}, 5);
    const std::vector<PartCloud> batch{sphere(2048, 4)};
    setComputeThreads(1);
    const auto one = net.predict(batch);
    setComputeThreads(2);
    const auto two = net.predict(batch);
    const auto t = net.lastPredictTimings();
    setComputeThreads(1);
    QCOMPARE(two, one);
    QVERIFY(t.geometryMs > 0 && t.networkMs > 0);
  }
};

QTEST_GUILESS_MAIN(TestAffordance)
#include "test_affordance.moc"
