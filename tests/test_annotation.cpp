// Annotation by a person, without the console: the box fit, the session's edits and their
// undo, part sets grown one part at a time, URDF links sampled into parts, the command line,
// and every kind of bad input.
#include "tests/AdarpgRun.h"
#include "tests/AnnotationClouds.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxFit.h"
#include "core/affordance/CloudFile.h"
#include "core/affordance/DatasetFolder.h"
#include "core/affordance/PartDataset.h"
#include "core/common/Error.h"
#include "sim/objects/LinkSurface.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;

using adarpg::testfix::Run;

namespace {

Run runAdarpg(const QStringList& args) { return adarpg::testfix::runAdarpg(args, 120000); }

void writeFile(const QString& path, const QByteArray& bytes) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly));
  f.write(bytes);
}

// A URDF with a 4 x 2 x 1 cm mesh handle on a joint and a link with only a primitive box.
void writeModel(const QString& dir) {
  QDir().mkpath(dir + "/meshes");
  QByteArray obj;
  const float xs[2] = {-0.02f, 0.02f}, ys[2] = {-0.01f, 0.01f}, zs[2] = {0, 0.01f};
  for (float x : xs)
    for (float y : ys)
      for (float z : zs)
        obj += QByteArray("v ") + QByteArray::number(x) + " " + QByteArray::number(y) + " " + QByteArray::number(z) +
               "\n";
  const int quads[6][4] = {{1, 2, 4, 3}, {5, 7, 8, 6}, {1, 5, 6, 2}, {3, 4, 8, 7}, {1, 3, 7, 5}, {2, 6, 8, 4}};
  for (const auto& q : quads)
    obj += QString("f %1 %2 %3\nf %1 %3 %4\n").arg(q[0]).arg(q[1]).arg(q[2]).arg(q[3]).toUtf8();
  writeFile(dir + "/meshes/handle.obj", obj);
  writeFile(dir + "/mobility.urdf", R"(<robot name="m"><link name="base"/>
<link name="handle"><visual><origin xyz="0 0 0.5"/><geometry><mesh filename="meshes/handle.obj"/></geometry></visual></link>
<link name="plate"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
<joint name="j0" type="revolute"><parent link="base"/><child link="handle"/><origin xyz="0.1 0 0"/><axis xyz="0 0 1"/><limit lower="0" upper="1"/></joint>
<joint name="j1" type="fixed"><parent link="base"/><child link="plate"/></joint></robot>)");
}

LabelledPart partOf(PartCloud cloud) {
  LabelledPart p;
  p.cloud = std::move(cloud);
  return p;
}

QByteArray bytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

class TestAnnotation : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void fittedBoxHoldsEveryPointAndFindsTheBoxAxes() {
    const PartCloud c = test::boxSurfaceCloud(4000);
    const PartBox b = fitOrientedBox(c);
    const Eigen::Isometry3f inv = b.pose.inverse();
    for (const auto& p : c.points) QVERIFY(b.local.exteriorDistance(inv * p) < 1e-5f);
    // The longest side (6 cm) is the box's x, the shortest (2 cm) its z.
    QVERIFY(std::abs(b.local.sizes().x() - 0.06f) < 0.002f);
    QVERIFY(std::abs(b.local.sizes().z() - 0.02f) < 0.002f);
    QCOMPARE(fitOrientedBox(c).pose.matrix(), b.pose.matrix()); // the same points, the same box
  }

  void faceChoiceLabelsThatFaceAndUndoRestores() {
    AnnotationSession s(partOf(test::boxSurfaceCloud(4000)), "box");
    QCOMPARE(s.face(), 5);
    const std::size_t top = s.positives();
    QVERIFY(top > 100);
    // Every positive lies on the +z face's plane.
    for (std::size_t i = 0; i < s.part().cloud.size(); ++i)
      if (s.part().labels[i])
        QVERIFY(std::abs(s.part().surface.distance(s.part().cloud.points[i])) <= s.annotation().band);
    const AnnotationEdit undo = s.apply(AnnotationEdit::onFace(s.part().box, 1));
    QCOMPARE(s.face(), 1);
    QVERIFY(s.positives() != top);
    s.apply(undo);
    QCOMPARE(s.face(), 5);
    QCOMPARE(s.positives(), top);
  }

  void brushForcesLabelsAndUndoGivesThemBack() {
    AnnotationSession s(partOf(test::boxSurfaceCloud(3000)), "box");
    const auto before = s.part().labels;
    std::vector<std::uint32_t> off, on;
    for (std::uint32_t i = 0; i < before.size(); ++i) (before[i] ? off : on).push_back(i);
    on.resize(10);
    off.resize(5);
    const AnnotationEdit u1 = s.apply(AnnotationEdit::brush(on, 1));
    const AnnotationEdit u2 = s.apply(AnnotationEdit::brush(off, -1));
    QCOMPARE(s.positives(), std::size_t(std::count(before.begin(), before.end(), 1)) + 10 - 5);
    QCOMPARE(s.part().manual.added.size(), std::size_t(10));
    // A forced point stays forced when the surface changes.
    s.apply(AnnotationEdit::onFace(s.part().box, 0));
    for (auto i : on) QCOMPARE(int(s.part().labels[i]), 1);
    s.apply(AnnotationEdit::onFace(s.part().box, 5));
    s.apply(u2);
    s.apply(u1);
    QCOMPARE(s.part().labels, before);
    QVERIFY_THROWS_EXCEPTION(Error, s.apply(AnnotationEdit::brush({99999}, 1)));
    QCOMPARE(s.part().labels, before);
  }

  void badCloudsAreRefusedNamingTheCloud() {
    auto refused = [](PartCloud c, const char* words) {
      try {
        AnnotationSession s(partOf(std::move(c)), "scan.ply");
      } catch (const Error& e) {
        const QString m = QString::fromStdString(e.what());
        if (!m.contains("scan.ply") || !m.contains(words)) qWarning() << m;
        return m.contains("scan.ply") && m.contains(words);
      }
      return false;
    };
    QVERIFY(refused(PartCloud{}, "no points"));
    PartCloud nan = test::boxSurfaceCloud(2000);
    nan.points[17].y() = std::nanf("");
    QVERIFY(refused(nan, "point 17"));
    QVERIFY(refused(test::boxSurfaceCloud(500), "fewer than the model's first sampling level"));
  }

  void degenerateBoxAndUntouchedSurfaceAreProblemsNotLabels() {
    AnnotationSession s(partOf(test::boxSurfaceCloud(2000)), "box");
    PartBox flat = s.part().box;
    flat.local.max().z() = flat.local.min().z();
    s.apply(AnnotationEdit::onFace(flat, 5));
    QVERIFY(QString::fromStdString(s.problem()).contains("degenerate"));
    QCOMPARE(s.positives(), std::size_t(0));
    QVERIFY_THROWS_EXCEPTION(Error, s.annotatedPart("Door", "handle"));
    SurfacePlane far;
    far.normal = {0, 0, 1};
    far.offset = 5;
    s.apply(AnnotationEdit::onPlane(fitOrientedBox(s.part().cloud), far));
    QVERIFY(QString::fromStdString(s.problem()).contains("touches"));
    QVERIFY_THROWS_EXCEPTION(Error, s.annotatedPart("Door", "handle"));
  }

  void savedPartLoadsBackWithBoxSurfaceAndBrush() {
    QTemporaryDir dir;
    AnnotationSession s(partOf(test::boxSurfaceCloud(3000)), "box");
    s.apply(AnnotationEdit::brush({1, 2, 3}, 1));
    const std::string name = appendPart(dir.path().toStdString(), s.annotatedPart("Door", "handle"));
    QCOMPARE(name, std::string("0000.json"));
    QCOMPARE(appendPart(dir.path().toStdString(), s.annotatedPart("Toy", "knob")), std::string("0001.json"));
    const LabelledPart back = loadPart(dir.filePath("0000.json").toStdString());
    QCOMPARE(back.labels, s.part().labels);
    QCOMPARE(back.manual.face, 5);
    QCOMPARE(back.manual.added, s.part().manual.added);
    QVERIFY(back.box.pose.matrix().isApprox(s.part().box.pose.matrix()));
    // Reopened, the session gives the same labels (the box, face and brush were kept).
    AnnotationSession again(back, "again");
    QCOMPARE(again.part().labels, s.part().labels);
    const auto entries = listDataset(dir.path().toStdString());
    QCOMPARE(entries.size(), std::size_t(2));
    QCOMPARE(categoryCounts(entries).at("Toy"), 1);
    removePart(dir.path().toStdString(), "0000.json");
    QCOMPARE(listDataset(dir.path().toStdString()).size(), std::size_t(1));
    QVERIFY(!QFile::exists(dir.filePath("0000.ply")));
    QCOMPARE(loadDataset(dir.path().toStdString()).size(), std::size_t(1)); // training reads it
  }

  void unwritableFolderAndCorruptIndexLoseNothing() {
    QTemporaryDir dir;
    const LabelledPart part = AnnotationSession(partOf(test::boxSurfaceCloud(2000)), "b").annotatedPart("Door", "h");
    appendPart(dir.path().toStdString(), part);
    const QByteArray index = bytes(dir.filePath("index.json"));
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
    const bool root = QFileInfo(dir.path()).isWritable(); // root writes anywhere
    if (!root) {
      try {
        appendPart(dir.path().toStdString(), part);
        QFAIL("an unwritable folder was written");
      } catch (const Error& e) {
        QVERIFY(QString(e.what()).contains("not writable"));
      }
    }
    QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    QCOMPARE(bytes(dir.filePath("index.json")), index);
    writeFile(dir.filePath("index.json"), "{\"parts\": [");
    QVERIFY_THROWS_EXCEPTION(Error, appendPart(dir.path().toStdString(), part));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 3); // 0000 pair and the index only
  }

  void corruptEntryIsListedWithItsFileAndField() {
    QTemporaryDir dir;
    const LabelledPart part = AnnotationSession(partOf(test::boxSurfaceCloud(2000)), "b").annotatedPart("Door", "h");
    appendPart(dir.path().toStdString(), part);
    appendPart(dir.path().toStdString(), part);
    QByteArray j = bytes(dir.filePath("0001.json"));
    j.replace("\"surface\"", "\"surfacex\"");
    writeFile(dir.filePath("0001.json"), j);
    const auto entries = listDataset(dir.path().toStdString());
    QVERIFY(entries[0].error.empty());
    QVERIFY(QString::fromStdString(entries[1].error).contains("0001.json"));
    QVERIFY(QString::fromStdString(entries[1].error).contains("'surface'"));
  }

  void urdfLinkIsSampledIntoAPart() {
    QTemporaryDir dir;
    writeModel(dir.path());
    const std::string urdf = dir.filePath("mobility.urdf").toStdString();
    const auto links = sim::urdfLinks(urdf);
    QCOMPARE(links.size(), std::size_t(3));
    QCOMPARE(links[0].name, std::string("base"));
    const PartCloud full = sim::sampleUrdfLink(urdf, "handle");
    QCOMPARE(full.size(), std::size_t(6000));
    // At the joint's origin and the visual's: x 0.08-0.12, z 0.5-0.51, normals unit.
    for (std::size_t i = 0; i < full.size(); ++i) {
      QVERIFY(full.points[i].x() > 0.0799f && full.points[i].x() < 0.1201f);
      QVERIFY(full.points[i].z() > 0.4999f && full.points[i].z() < 0.5101f);
      QVERIFY(std::abs(full.normals[i].norm() - 1) < 1e-4f);
    }
    sim::LinkSampling view;
    view.singleView = true;
    const PartCloud seen = sim::sampleUrdfLink(urdf, "handle", view);
    QVERIFY(seen.viewpoint.has_value());
    QVERIFY(seen.size() > 1000);
    for (std::size_t i = 0; i < seen.size(); ++i)
      QVERIFY(seen.normals[i].dot(*seen.viewpoint - seen.points[i]) >= -1e-3f);
    AnnotationSession s(partOf(full), "handle");
    QVERIFY(s.positives() > 0);
    try {
      sim::sampleUrdfLink(urdf, "plate");
      QFAIL("a link without a mesh was sampled");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("no mesh"));
      QVERIFY(QString(e.what()).contains("plate"));
    }
    QVERIFY_THROWS_EXCEPTION(Error, sim::sampleUrdfLink(urdf, "nothing"));
  }

  void cloudFilesReadAsPartsAndBadOnesAreNamed() {
    QTemporaryDir dir;
    const LabelledPart part = AnnotationSession(partOf(test::boxSurfaceCloud(2000)), "b").annotatedPart("Door", "h");
    appendPart(dir.path().toStdString(), part);
    const PartCloud back = readCloudFile(dir.filePath("0000.ply").toStdString());
    QCOMPARE(back.size(), std::size_t(2000));
    writeFile(dir.filePath("bad.ply"), "ply\nformat ascii 1.0\nelement vertex 99999999\nproperty float x\nproperty "
                                       "float y\nproperty float z\nend_header\n1 2 3\n");
    try {
      readCloudFile(dir.filePath("bad.ply").toStdString());
      QFAIL("a lying header was read");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("bad.ply"));
    }
    QVERIFY_THROWS_EXCEPTION(Error, readCloudFile(dir.filePath("missing.pcd").toStdString()));
    QVERIFY_THROWS_EXCEPTION(Error, readCloudFile(dir.filePath("index.json").toStdString()));
  }

  void commandLineWritesWhatTheSessionWrites() {
    QTemporaryDir dir;
    const LabelledPart src = AnnotationSession(partOf(test::boxSurfaceCloud(3000)), "b").annotatedPart("Door", "h");
    appendPart(dir.filePath("src").toStdString(), src);
    const QString cloud = dir.filePath("src/0000.ply");
    const Run r = runAdarpg({"affordance", "annotate", "--cloud", cloud, "--face", "+x", "--category", "Door", "--kind",
                             "handle", "--out", dir.filePath("cli"), "--json"});
    QCOMPARE(r.status, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o["json"].toString(), QString("0000.json"));
    // The same cloud, box and surface through the session, as the workbench saves it.
    LabelledPart p;
    p.cloud = readCloudFile(cloud.toStdString());
    p.source = "annotated:" + cloud.toStdString();
    AnnotationSession s(p, cloud.toStdString());
    s.apply(AnnotationEdit::onFace(fitOrientedBox(s.part().cloud), 1));
    appendPart(dir.filePath("gui").toStdString(), s.annotatedPart("Door", "handle"));
    QCOMPARE(o["positives"].toInt(), int(s.positives()));
    for (const char* f : {"0000.json", "0000.ply", "index.json"})
      QCOMPARE(bytes(dir.filePath(QString("cli/") + f)), bytes(dir.filePath(QString("gui/") + f)));

    const Run list = runAdarpg({"affordance", "dataset", "list", dir.filePath("cli"), "--json"});
    QCOMPARE(list.status, 0);
    QCOMPARE(QJsonDocument::fromJson(list.out).object()["categories"].toObject()["Door"].toObject()["parts"].toInt(), 1);
    QCOMPARE(runAdarpg({"affordance", "dataset", "check", dir.filePath("cli")}).status, 0);
    writeFile(dir.filePath("cli/0000.json"), "{");
    const Run check = runAdarpg({"affordance", "dataset", "check", dir.filePath("cli")});
    QCOMPARE(check.status, 1);
    QVERIFY(check.out.contains("0000.json"));
  }

  void commandLineComparesWeightsOnAPartSet() {
    // Two annotated parts of two categories; the part model and the baseline side by side.
    QTemporaryDir dir;
    const QString set = dir.filePath("set");
    appendPart(set.toStdString(),
               AnnotationSession(partOf(test::boxSurfaceCloud(3000)), "a").annotatedPart("Door", "handle"));
    appendPart(set.toStdString(), AnnotationSession(partOf(test::boxSurfaceCloud(2500, {0.01f, 0.01f, 0.03f}, 9)), "b")
                                      .annotatedPart("Pen", "cap"));
    const QString part = ":/weights/part_affordance.pt", whole = ":/weights/whole_object_affordance.pt";
    const Run both = runAdarpg({"affordance", "eval", "--data", set, "--weights", part, "--weights", whole, "--json"});
    QCOMPARE(both.status, 0);
    const QJsonArray models = QJsonDocument::fromJson(both.out).object()["models"].toArray();
    QCOMPARE(models.size(), 2);
    QVERIFY(models[0].toObject()["weights"].toString().startsWith(part));
    QVERIFY(models[1].toObject()["weights"].toString().startsWith(whole));
    for (const auto& m : models) {
      const QJsonObject cats = m.toObject()["categories"].toObject();
      QCOMPARE(cats.keys(), QStringList({"Door", "Pen"}));
      QCOMPARE(cats["Pen"].toObject()["samples"].toInt(), 1);
      QCOMPARE(m.toObject()["samples"].toInt(), 2);
    }
    // The first model's figures are those of the part model evaluated alone.
    const Run one = runAdarpg({"affordance", "eval", "--data", set, "--json"});
    QCOMPARE(one.status, 0);
    QCOMPARE(models[0].toObject()["categories"].toObject()["Door"].toObject()["f1"].toDouble(),
             QJsonDocument::fromJson(one.out).object()["categories"].toObject()["Door"].toObject()["f1"].toDouble());
    // The text form is a table: a row per category and one for every part.
    const Run table = runAdarpg({"affordance", "eval", "--data", set, "--weights", part, "--weights", whole});
    QCOMPARE(table.status, 0);
    QVERIFY2(table.out.contains("F1 1") && table.out.contains("F1 2") && table.out.contains("\nall "),
             table.out.constData());
    // Several weights need a part set to compare on.
    const Run refused = runAdarpg({"affordance", "eval", "--weights", part, "--weights", whole});
    QCOMPARE(refused.status, 2);
    QVERIFY(refused.err.contains("--data"));
  }

  void commandLineRefusesBadInputOnStderr() {
    QTemporaryDir dir;
    writeModel(dir.path());
    Run r = runAdarpg({"affordance", "annotate", "--urdf", dir.filePath("mobility.urdf"), "--link", "plate",
                       "--category", "Door", "--out", dir.filePath("out")});
    QCOMPARE(r.status, 2);
    QVERIFY(r.err.contains("no mesh"));
    r = runAdarpg({"affordance", "annotate", "--cloud", dir.filePath("none.ply"), "--category", "Door", "--out",
                   dir.filePath("out")});
    QCOMPARE(r.status, 2);
    QVERIFY(r.err.contains("none.ply"));
    r = runAdarpg({"affordance", "annotate", "--urdf", dir.filePath("mobility.urdf"), "--link", "handle", "--plane",
                   "0,0,1,9", "--category", "Door", "--out", dir.filePath("out")});
    QCOMPARE(r.status, 2);
    QVERIFY(r.err.contains("touches"));
    QVERIFY(!QDir(dir.filePath("out")).exists() || QDir(dir.filePath("out")).isEmpty());
    r = runAdarpg({"affordance", "annotate", "--urdf", dir.filePath("mobility.urdf"), "--link", "handle", "--category",
                   "Door", "--kind", "handle", "--out", dir.filePath("out"), "--json"});
    QCOMPARE(r.status, 0);
  }
};

QTEST_GUILESS_MAIN(TestAnnotation)
#include "test_annotation.moc"
