// The part dataset, logic tier: the annotation algorithm on a part with a known surface,
// reproducible generation of the part library, and the part-set file format.
#include "tests/AffordanceFixtures.h"
#include "core/affordance/Annotation.h"
#include "core/affordance/PartDataset.h"
#include "core/affordance/PartLibrary.h"
#include "core/affordance/PartPieces.h"
#include "core/affordance/PartShapes.h"
#include "core/affordance/ViewFrame.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <map>

using namespace adarpg;
using namespace adarpg::testfix;

class TestPartAnnotation : public QObject {
  Q_OBJECT
private Q_SLOTS:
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
      if (p.z() > 0.0199f && Eigen::Vector2f(p.x(), p.y()).norm() < 0.003f)
        centreLabelled = centreLabelled || a.labels[i];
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
    for (const auto& p : boxSurface())
      plated.cloud.points.push_back(Eigen::Vector3f(p.x(), p.y(), 0.2f * p.z() - 0.034f));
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
    header.replace(QByteArray("element vertex ") + QByteArray::number(n) + "\n",
                   QByteArray("element vertex ") + QByteArray::number(keep) + "\n");
    QFile cut(dir.filePath("user.ply"));
    QVERIFY(cut.open(QIODevice::WriteOnly));
    cut.write(header + plyBytes.mid(headerEnd, 32 * keep) + plyBytes.mid(headerEnd + 32 * n));
    cut.close();
    const QString cutError = errorOf([&] { loadPart(dir.filePath("user.json").toStdString()); });
    QVERIFY2(cutError.contains("user.ply") && cutError.contains(QString::number(keep) + " vertices"),
             qPrintable(cutError));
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
    for (const auto& [key, value] :
         {std::pair<QString, QJsonValue>{"whole_object", "yes"}, {"positives", 5}, {"positives", QJsonValue()}}) {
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
};

QTEST_GUILESS_MAIN(TestPartAnnotation)
#include "test_part_annotation.moc"
