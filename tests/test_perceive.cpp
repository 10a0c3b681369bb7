// `adarpg perceive` through the real binary: a simulator render written as a frame folder is
// described, grounded, segmented, lifted and scored, and the record folder holds the overlay,
// the part cloud and the scores; a broken folder is refused, naming the file.
#include "tests/AdarpgRun.h"
#include "sim/SimScene.h"
#include "core/geometry/FrameFolder.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;

using adarpg::testfix::Run;
using adarpg::testfix::runAdarpg;

namespace {

QJsonObject onlyObject(const QByteArray& out) {
  const QJsonDocument d = QJsonDocument::fromJson(out.trimmed());
  return d.isObject() ? d.object() : QJsonObject();
}

} // namespace

class TestPerceive : public QObject {
  Q_OBJECT
  QTemporaryDir tmp_;
  QString frame_;

private Q_SLOTS:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    sim::SimScene scene("bottle", 0);
    frame_ = tmp_.filePath("frame");
    writeFrameFolder(scene.camera().capture(), frame_.toStdString());
  }

  void describesGroundsAndScoresAFrameFolder() {
    const QString out = tmp_.filePath("record");
    const Run r = runAdarpg({"perceive", "--frame", frame_, "--instruction", "open the bottle", "--out", out, "--json"});
    QVERIFY2(r.status == 0, r.err.constData());
    const QJsonObject j = onlyObject(r.out);
    QVERIFY2(!j.isEmpty(), r.out.constData());
    QVERIFY(!j["description"].toString().isEmpty());
    QVERIFY(!j["boxes"].toArray().isEmpty());
    QVERIFY(j["part_points"].toInt() > 0);
    QVERIFY(!j.contains("verdict") || j["verdict"].isNull()); // nothing to judge on a stored frame
    for (const char* name : {"overlay.png", "mask.png", "part_cloud.ply", "manifest.json"})
      QVERIFY2(QFile::exists(out + "/" + name), name);
    // The part cloud carries a score per point: its header names the property.
    QFile ply(out + "/part_cloud.ply");
    QVERIFY(ply.open(QIODevice::ReadOnly));
    const QByteArray header = ply.read(2000);
    QVERIFY2(header.contains("element vertex ") && !header.contains("element vertex 0\n"), header.constData());
  }

  void givenDescriptionSkipsTheReasoner() {
    const Run r = runAdarpg({"perceive", "--frame", frame_, "--description", "the round cap on top of the bottle"});
    QVERIFY2(r.status == 0, r.err.constData());
    QVERIFY2(r.out.contains("part cloud: ") && r.out.contains("affordance: mean"), r.out.constData());
  }

  void brokenFolderIsNamed() {
    const QString broken = tmp_.filePath("broken");
    writeFrameFolder(sim::SimScene("bottle", 1).camera().capture(), broken.toStdString());
    QVERIFY(QFile::remove(broken + "/depth.png"));
    const QString out = tmp_.filePath("not-written");
    const Run r = runAdarpg({"perceive", "--frame", broken, "--description", "the cap", "--out", out});
    QCOMPARE(r.status, 2);
    QVERIFY2(r.err.contains("frame") && r.err.contains("depth.png"), r.err.constData());
    QVERIFY(!QFile::exists(out));
  }

  void needsADescriptionOrAnInstruction() {
    const Run r = runAdarpg({"perceive", "--frame", frame_});
    QCOMPARE(r.status, 2);
    QVERIFY2(r.err.contains("--description"), r.err.constData());
  }
};

QTEST_GUILESS_MAIN(TestPerceive)
#include "test_perceive.moc"
