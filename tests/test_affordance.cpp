// The part affordance stage, logic tier: point ops against brute force, the annotation
// algorithm on a part with a known surface, the part-set file format, reproducible
// generation, and the network's errors and weight files.
#include "affordance/AffordanceTraining.h"
#include "affordance/Annotation.h"
#include "affordance/PartDataset.h"
#include "affordance/PartLibrary.h"
#include "affordance/PartPieces.h"
#include "affordance/PartShapes.h"
#include "affordance/PointNet2.h"
#include "affordance/PointNetAffordance.h"
#include "affordance/PointOps.h"
#include "affordance/ViewFrame.h"
#include "common/Error.h"
#include "geometry/CloudNormals.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <map>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace adarpg;

namespace {

std::vector<float> randomCloud(std::int64_t n, std::uint64_t seed, float scale = 1.0f) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<float> u(-scale, scale);
  std::vector<float> p(std::size_t(3 * n));
  for (auto& x : p) x = u(g);
  return p;
}

float d2(const float* a, const float* b) {
  float s = 0;
  for (int k = 0; k < 3; ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

/// Points on every face of the box [-0.02, 0.02] x [-0.02, 0.02] x [0, 0.02], 1 mm apart.
std::vector<Eigen::Vector3f> boxSurface() {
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

LabelledPart boxPart() {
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

std::vector<Eigen::Vector3f> sphereCloud(std::size_t n, std::uint64_t seed) {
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
PartCloud sphere(std::size_t n, std::uint64_t seed) {
  PartCloud c;
  c.points = sphereCloud(n, seed);
  for (const auto& p : c.points) c.normals.push_back((p - Eigen::Vector3f(0.5f, 0, 0.2f)).normalized());
  return c;
}

/// The first `n` parts of the library, full surfaces only: a training set that runs in seconds.
std::vector<LabelledPart> fewParts(std::size_t n) {
  PartLibraryOptions o;
  o.viewsPerPart = 0;
  auto parts = generatePartLibrary(o);
  parts.resize(n);
  return parts;
}

/// Short training settings writing `checkpoint`.
TrainingOptions quickTraining(int epochs, int batch, const QString& checkpoint) {
  TrainingOptions t;
  t.epochs = epochs;
  t.batch = batch;
  t.points = 1024;
  t.checkpoint = checkpoint.toStdString();
  return t;
}

template <class F> QString errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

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
          if (md > best) { best = md; bi = i; }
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

  void annotationLabelsTheSurfaceAroundTheCentre() {
    const LabelledPart part = boxPart();
    const Annotation a = annotate(part);
    QVERIFY(a.positives > 0);
    QVERIFY((a.centre - Eigen::Vector3f(0, 0, 0.02f)).norm() < 1e-3f);
    bool centreLabelled = false;
    for (std::size_t i = 0; i < part.cloud.size(); ++i) {
      const Eigen::Vector3f& p = part.cloud.points[i];
      if (a.labels[i]) {
        QVERIFY2(p.z() > 0.02f - a.band - 1e-6f, "a positive lies off the declared surface");
        QVERIFY(Eigen::Vector2f(p.x(), p.y()).norm() <= a.radius + 1e-5f);
      }
      if (p.z() == 0) QVERIFY2(!a.labels[i], "a point on the opposite face is labelled");
      if (p.z() > 0.0199f && Eigen::Vector2f(p.x(), p.y()).norm() < 0.003f) centreLabelled = centreLabelled || a.labels[i];
    }
    QVERIFY(centreLabelled);
    // The same part with its surface declared on the bottom labels the bottom instead.
    LabelledPart flipped = part;
    flipped.surface.normal = -Eigen::Vector3f::UnitZ();
    flipped.surface.offset = 0;
    const Annotation b = annotate(flipped);
    for (std::size_t i = 0; i < part.cloud.size(); ++i)
      if (b.labels[i]) QVERIFY(part.cloud.points[i].z() < 0.006f);
    QVERIFY(b.positives > 0);
  }

  void aLinkInTwoPiecesIsAnnotatedPerPiece() {
    // Two 4 cm boxes 20 cm apart in one link (a pot's fixed handles): one centre for the link
    // falls between them, so each piece must get its own.
    LabelledPart link = boxPart();
    link.cloud.points.clear();
    for (float dx : {-0.1f, 0.1f})
      for (const auto& p : boxSurface()) link.cloud.points.push_back(p + Eigen::Vector3f(dx, 0, 0));
    link.cloud.normals.assign(link.cloud.points.size(), Eigen::Vector3f::UnitZ());
    link.box.local = Eigen::AlignedBox3f(Eigen::Vector3f(-0.12f, -0.02f, 0), Eigen::Vector3f(0.12f, 0.02f, 0.02f));
    std::vector<int> pieceOf;
    const auto pieces = splitIntoPieces(link, 0.01f, 20, &pieceOf);
    QCOMPARE(int(pieces.size()), 2);
    QCOMPARE(pieceOf.size(), link.cloud.size());
    QVERIFY(std::find(pieceOf.begin(), pieceOf.end(), -1) == pieceOf.end());
    for (std::size_t k = 0; k < 2; ++k) {
      const Annotation a = annotate(pieces[k]);
      const float x = k == 0 ? -0.1f : 0.1f; // pieces in the order of their first point
      QVERIFY2(std::abs(a.centre.x() - x) < 2e-3f, "a piece's centre is not on the piece");
      QVERIFY(a.positives > 0);
      QVERIFY(pieces[k].box.local.max().z() == link.box.local.max().z()); // the declared face stays
    }
    // One piece comes back whole.
    const auto one = splitIntoPieces(boxPart());
    QCOMPARE(int(one.size()), 1);
    QCOMPARE(one.front().cloud.points, boxPart().cloud.points);
    // A plate 3 cm behind the part, its spindle unseen, holds none of the surface: it is the
    // same part seen in two, not a second one.
    LabelledPart plated = boxPart();
    for (const auto& p : boxSurface()) plated.cloud.points.push_back(Eigen::Vector3f(p.x(), p.y(), 0.2f * p.z() - 0.034f));
    plated.cloud.normals.assign(plated.cloud.points.size(), Eigen::Vector3f::UnitZ());
    plated.box.local.min().z() = -0.034f;
    std::vector<int> plateOf;
    const auto joined = splitIntoPieces(plated, 0.01f, 20, &plateOf);
    QCOMPARE(int(joined.size()), 1);
    QCOMPARE(joined.front().cloud.points, plated.cloud.points);
    QVERIFY(std::all_of(plateOf.begin(), plateOf.end(), [](int k) { return k == 0; }));
  }

  void annotationUsesOnlyThePartMask() {
    LabelledPart p = boxPart();
    const std::size_t n = p.cloud.size();
    const Annotation alone = annotate(p);
    // A body plate beside the part, at the height of its surface: masked out, it changes nothing.
    for (float a = 0.03f; a < 0.1f; a += 0.002f) p.cloud.points.emplace_back(a, 0, 0.02f);
    p.partMask.assign(n, 1);
    p.partMask.resize(p.cloud.size(), 0);
    const Annotation masked = annotate(p);
    QVERIFY((masked.centre - alone.centre).norm() < 1e-6f);
    QCOMPARE(std::vector<std::uint8_t>(masked.labels.begin(), masked.labels.begin() + std::ptrdiff_t(n)), alone.labels);
    for (std::size_t i = n; i < p.cloud.size(); ++i) QVERIFY(!masked.labels[i]);
    p.partMask.pop_back();
    QVERIFY(errorOf([&] { annotate(p); }).contains("mask"));
  }

  void annotationRejectsBadInput() {
    LabelledPart p = boxPart();
    p.cloud.points.clear();
    QVERIFY(errorOf([&] { annotate(p); }).contains("empty"));
    p = boxPart();
    p.surface.normal = Eigen::Vector3f(0, 0, 2);
    QVERIFY(errorOf([&] { annotate(p); }).contains("unit"));
  }

  void generationIsReproducibleFromASeed() {
    PartLibraryOptions o;
    o.seed = 3;
    o.viewsPerPart = 1;
    o.fullPerPart = 0;
    const auto a = generatePartLibrary(o), b = generatePartLibrary(o);
    QCOMPARE(int(a.size()), int(b.size()));
    QVERIFY(a.size() >= std::size_t(partLibrarySize()) * 9 / 10); // a view that saw nothing is dropped
    QCOMPARE(partLibrarySize(), 124);
    for (std::size_t i = 0; i < a.size(); ++i) {
      QCOMPARE(a[i].cloud.points, b[i].cloud.points);
      QCOMPARE(a[i].labels, b[i].labels);
      QVERIFY(!a[i].labels.empty());
      // Every view knows its camera, which sees the affordance surface's side of the part.
      QVERIFY(a[i].cloud.viewpoint.has_value());
      QVERIFY(a[i].surface.distance(*a[i].cloud.viewpoint) > 0);
    }
    o.seed = 4;
    const auto c = generatePartLibrary(o);
    QVERIFY(c.size() != a.size() || c.front().cloud.points != a.front().cloud.points);
  }

  void libraryHasLugsRosesKnobsAndFinials() {
    // A pot is carried by the lugs on its wall as often as by its lid; window and door levers
    // sit on round roses or oblong plates; doors and windows also have turn knobs; some pen
    // caps end in a flat finial. The counts stay the paper's (Pot 15, Door 20, Window 4, Pen 11).
    const auto shapes = makePartShapes(1);
    std::map<std::string, int> count;
    int lugs = 0, levers = 0, oblong = 0, doorKnobs = 0, windowKnobs = 0, finials = 0;
    for (const auto& s : shapes) {
      ++count[s.category];
      if (s.kind == "side_lug") {
        ++lugs;
        QCOMPARE(s.category, std::string("Pot"));
        QCOMPARE(s.parts.front().type, PartPrimitive::Box);
        QVERIFY(!s.body.empty());
      }
      if (s.kind == "lever_handle") {
        ++levers;
        oblong += s.parts.front().type == PartPrimitive::Box;
      }
      if (s.category == "Door" && s.kind == "round_knob") {
        ++doorKnobs;
        QVERIFY(s.facesFront);
      }
      if (s.category == "Window" && s.kind == "winged_knob") ++windowKnobs;
      if (s.kind == "pen_cap") {
        // A finial: a second cylinder, coaxial, narrower than the cap, standing on its top.
        const auto& cap = s.parts.front();
        for (std::size_t i = 1; i < s.parts.size(); ++i) {
          const auto& p = s.parts[i];
          if (p.type != PartPrimitive::Cylinder || p.pose.translation().head<2>().norm() > 1e-6f) continue;
          const float capTop = cap.pose.translation().z() + cap.size.z();
          if (p.size.x() < cap.size.x() && std::abs(p.pose.translation().z() - p.size.z() - capTop) < 1e-6f) ++finials;
        }
      }
    }
    QCOMPARE(count["Pot"], 15);
    QCOMPARE(count["Door"], 20);
    QCOMPARE(count["Window"], 4);
    QCOMPARE(count["Pen"], 11);
    QCOMPARE(lugs, 3);
    QVERIFY(oblong > 0 && oblong < levers);
    QCOMPARE(doorKnobs, 5);
    QCOMPARE(windowKnobs, 1);
    QVERIFY(finials > 0 && finials < count["Pen"]);
  }

  void partSetRoundTripAndBadFiles() {
    QTemporaryDir dir;
    PartLibraryOptions o;
    o.viewsPerPart = 0;
    o.fullPerPart = 1;
    o.wholeObject = true;
    auto parts = generatePartLibrary(o);
    parts.resize(3);
    saveDataset(dir.path().toStdString(), parts, "test");
    const auto back = loadDataset(dir.path().toStdString());
    QCOMPARE(back.size(), parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
      QCOMPARE(back[i].category, parts[i].category);
      QCOMPARE(back[i].cloud.points, parts[i].cloud.points);
      QCOMPARE(back[i].labels, parts[i].labels);
      QCOMPARE(back[i].partMask, parts[i].partMask);
      QVERIFY(back[i].box.pose.matrix().isApprox(parts[i].box.pose.matrix()));
      QVERIFY(back[i].surface.normal.isApprox(parts[i].surface.normal));
      QVERIFY(parts[i].cloud.viewpoint && back[i].cloud.viewpoint);
      QVERIFY(back[i].cloud.viewpoint->isApprox(*parts[i].cloud.viewpoint));
    }
    // Without "positives" (a user's own part) the loader runs the annotation algorithm.
    QFile j(dir.filePath("0000.json"));
    QVERIFY(j.open(QIODevice::ReadOnly));
    QJsonObject obj = QJsonDocument::fromJson(j.readAll()).object();
    j.close();
    QVERIFY(obj.contains("positives"));
    obj.remove("positives");
    const QByteArray stripped = QJsonDocument(obj).toJson();
    QFile w(dir.filePath("user.json"));
    QVERIFY(w.open(QIODevice::WriteOnly));
    w.write(stripped);
    w.close();
    QVERIFY(QFile::copy(dir.filePath("0000.ply"), dir.filePath("user.ply")));
    QCOMPARE(loadPart(dir.filePath("user.json").toStdString()).labels, parts[0].labels);
    // Bad files: each error names the file.
    QFile bad(dir.filePath("bad.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{not json");
    bad.close();
    QVERIFY(errorOf([&] { loadPart(dir.filePath("bad.json").toStdString()); }).contains("bad.json"));
    QFile::remove(dir.filePath("user.ply"));
    QVERIFY(errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); }).contains("user.ply"));
    QFile corrupt(dir.filePath("user.ply"));
    QVERIFY(corrupt.open(QIODevice::WriteOnly));
    corrupt.write("ply\nformat nonsense\n");
    corrupt.close();
    QVERIFY(errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); }).contains("user.ply"));
    // Points cut from a saved cloud (the header's vertex count mended, its camera element's
    // viewport not): an error, not a cloud padded with whatever follows the vertices.
    QFile saved(dir.filePath("0000.ply"));
    QVERIFY(saved.open(QIODevice::ReadOnly));
    const QByteArray plyBytes = saved.readAll();
    saved.close();
    const int headerEnd = plyBytes.indexOf("end_header\n") + 11;
    QByteArray header = plyBytes.left(headerEnd);
    QVERIFY(header.contains("property float curvature\nelement")); // 32 bytes a vertex: x y z label nx ny nz curvature
    QVERIFY(header.contains("element camera"));
    const int n = int(parts[0].cloud.size()), keep = n - 10;
    header.replace(QByteArray("element vertex ") + QByteArray::number(n) + "\n", QByteArray("element vertex ") + QByteArray::number(keep) + "\n");
    QFile cut(dir.filePath("user.ply"));
    QVERIFY(cut.open(QIODevice::WriteOnly));
    cut.write(header + plyBytes.mid(headerEnd, 32 * keep) + plyBytes.mid(headerEnd + 32 * n));
    cut.close();
    const QString cutError = errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); });
    QVERIFY2(cutError.contains("user.ply") && cutError.contains(QString::number(keep) + " vertices"), qPrintable(cutError));
    // Headers PCL would take as an allocation (and abort) or read as zeros are refused first.
    const auto withHeader = [&](const QByteArray& from, const QByteArray& to) {
      QByteArray h = plyBytes.left(headerEnd);
      if (!h.contains(from)) return false;
      h.replace(from, to);
      QFile f(dir.filePath("user.ply"));
      return f.open(QIODevice::WriteOnly) && f.write(h + plyBytes.mid(headerEnd)) > 0;
    };
    const QByteArray vertexLine = QByteArray("element vertex ") + QByteArray::number(n) + "\n";
    for (const char* count : {"-1", "-5", "many"}) {
      QVERIFY(withHeader(vertexLine, QByteArray("element vertex ") + count + "\n"));
      QVERIFY(errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); }).contains("not a number of points"));
    }
    QVERIFY(withHeader(vertexLine, "element vertex 4000000000\n"));
    QVERIFY(errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); }).contains("more than its"));
    QVERIFY(withHeader("property float x\n", "property double x\n"));
    QVERIFY(errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); }).contains("stores 'x' as double"));
    QVERIFY(withHeader("property float x\n", "property float32 x\n")); // the same type, another name
    QCOMPARE(loadPart(dir.filePath("user.json").toStdString()).cloud.points, parts[0].cloud.points);
    QVERIFY(QFile::remove(dir.filePath("user.ply")) && QFile::copy(dir.filePath("0000.ply"), dir.filePath("user.ply")));
    // Fields of the wrong type are refused, not read as something else.
    for (const auto& [key, value] : {std::pair<QString, QJsonValue>{"whole_object", "yes"}, {"positives", 5}, {"positives", QJsonValue()}}) {
      QJsonObject o2 = obj;
      o2[key] = value;
      QFile f(dir.filePath("user.json"));
      QVERIFY(f.open(QIODevice::WriteOnly));
      f.write(QJsonDocument(o2).toJson());
      f.close();
      const QString err = errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); });
      QVERIFY2(err.contains("user.json") && err.contains(key), qPrintable(err));
    }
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
    for (const auto& p : sphereCloud(2500, 8)) a.points.push_back(Eigen::Vector3f(0.5f, 0, 0.2f) + (p - Eigen::Vector3f(0.5f, 0, 0.2f)).cwiseProduct(Eigen::Vector3f(2.0f, 1.0f, 0.6f)));
    a.viewpoint = Eigen::Vector3f(0.0f, 0.3f, 0.6f);
    const Eigen::Isometry3f move = Eigen::Translation3f(0.3f, -0.4f, 0.05f) * Eigen::AngleAxisf(1.1f, Eigen::Vector3f::UnitZ());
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

  void trainingIsDeterministicAndLowersTheLoss() {
    const auto parts = fewParts(6);
    QTemporaryDir dir;
    auto run = [&](const QString& name) {
      PointNet2 net(PointNet2Config{}, 2);
      TrainingOptions t = quickTraining(3, 3, dir.filePath(name + ".pt"));
      t.learningRate = 3e-3f;
      t.lossCsv = dir.filePath(name + ".csv").toStdString();
      return trainAffordance(net, parts, t);
    };
    const TrainingResult a = run("a"), b = run("b");
    QCOMPARE(a.stepLoss, b.stepLoss);
    QVERIFY(QFile::exists(dir.filePath("a.pt")) && QFile::exists(dir.filePath("a.csv")));
    QVERIFY(a.epochLoss.back() < a.epochLoss.front());
  }

  void aDivergedTrainingLeavesTheWeightsFileAlone() {
    const auto parts = fewParts(6);
    QTemporaryDir dir;
    const std::string path = dir.filePath("good.pt").toStdString();
    PointNet2(PointNet2Config{}, 3).save(path, "good weights");
    QFile f(QString::fromStdString(path));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    PointNet2 net(PointNet2Config{}, 2);
    TrainingOptions t = quickTraining(3, 3, QString::fromStdString(path));
    t.learningRate = 1e10f; // diverges within the first epoch
    const QString err = errorOf([&] { trainAffordance(net, parts, t); });
    QVERIFY2(err.contains("training stopped") && err.contains("good.pt"), qPrintable(err));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
    QCOMPARE(PointNet2::load(path).note(), std::string("good weights"));
  }

  void frontPartsAreRolledAboutTheirNormal() {
    // A handle on a vertical face may hang down (a window's lever) or lie across (a door's):
    // the long axis of its labelled grip face takes both directions across the library.
    PartLibraryOptions o;
    o.viewsPerPart = 0;
    o.fullPerPart = 1;
    int vertical = 0, horizontal = 0, handles = 0;
    for (const auto& lp : generatePartLibrary(o)) {
      if ((lp.kind != "bar_handle" && lp.kind != "lever_handle") || std::abs(lp.surface.normal.z()) > 0.1f) continue;
      Eigen::Vector3f mean = Eigen::Vector3f::Zero();
      std::vector<Eigen::Vector3f> face;
      for (std::size_t i = 0; i < lp.labels.size(); ++i)
        if (lp.labels[i]) face.push_back(lp.cloud.points[i]);
      QVERIFY(face.size() > 10);
      for (const auto& p : face) mean += p / float(face.size());
      Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
      for (const auto& p : face) cov += (p - mean) * (p - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> es(cov);
      const float up = std::abs(es.eigenvectors().col(2).z()); // the largest eigenvalue's axis
      ++handles;
      vertical += up > 0.8f;
      horizontal += up < 0.3f;
    }
    QVERIFY(handles >= 10);
    QVERIFY2(vertical >= 2 && horizontal >= 2,
             qPrintable(QString("%1 vertical, %2 horizontal of %3").arg(vertical).arg(horizontal).arg(handles)));
  }

  void learningRateFallsByAHalfCosine() {
    QCOMPARE(scheduledLearningRate(0.01f, 0, 100), 0.01f);
    QVERIFY(std::abs(scheduledLearningRate(0.01f, 99, 100) - 0.0005f) < 1e-7f);
    QVERIFY(std::abs(scheduledLearningRate(0.01f, 50, 101) - 0.00525f) < 1e-6f); // halfway: the middle of the two
    for (int k = 1; k < 100; ++k) QVERIFY(scheduledLearningRate(0.01f, k, 100) < scheduledLearningRate(0.01f, k - 1, 100));
    QCOMPARE(scheduledLearningRate(0.01f, 0, 1), 0.01f); // one step: the base rate
  }

  void balancedPositiveWeight() {
    LabelledPart a, b;
    a.labels = {1, 0, 0, 0};
    b.labels = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0};
    // 3 positives, 13 negatives
    QCOMPARE(adarpg::balancedPositiveWeight({a, b}), float(std::sqrt(13.0 / 3.0)));
    LabelledPart none;
    none.labels = {0, 0};
    QCOMPARE(adarpg::balancedPositiveWeight({none}), 1.0f);
  }

  void positiveWeightChangesTheLoss() {
    const auto parts = fewParts(2);
    QTemporaryDir dir;
    auto run = [&](float w) {
      PointNet2 net(PointNet2Config{}, 2);
      TrainingOptions t = quickTraining(1, 2, dir.filePath("w.pt"));
      t.positiveWeight = w;
      return trainAffordance(net, parts, t);
    };
    const TrainingResult plain = run(1.0f), balanced = run(0.0f), heavy = run(5.0f);
    QCOMPARE(plain.positiveWeight, 1.0f);
    QCOMPARE(balanced.positiveWeight, adarpg::balancedPositiveWeight(parts));
    QVERIFY(balanced.positiveWeight > 1.0f); // positives are the minority
    QVERIFY(heavy.stepLoss.front() > plain.stepLoss.front()); // same net and batch, positives count 5 times
    QVERIFY(errorOf([&] { run(-1.0f); }).contains("positive weight"));
    PointNet2 net;
    const PartCloud c = sphere(1100, 4);
    QVERIFY(errorOf([&] { net.trainStep({c}, {std::vector<std::uint8_t>(c.size(), 0)}, 1e-3f, 0.0f); }).contains("positive weight"));
  }

  void f1Counts() {
    F1Counts c;
    c.add({0.9f, 0.8f, 0.1f, 0.7f}, {1, 0, 1, 1});
    QCOMPARE(c.tp, std::size_t(2));
    QCOMPARE(c.fp, std::size_t(1));
    QCOMPARE(c.fn, std::size_t(1));
    QCOMPARE(c.f1(), 4.0 / 6.0); // 2TP / (2TP + FP + FN)
    F1Counts m;
    const std::vector<std::uint8_t> mask{1, 0, 0, 0};
    m.add({0.9f, 0.8f, 0.1f, 0.7f}, {1, 0, 1, 1}, 0.5f, &mask);
    QCOMPARE(m.f1(), 1.0);
  }
};

QTEST_GUILESS_MAIN(TestAffordance)
#include "test_affordance.moc"
