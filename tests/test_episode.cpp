// A whole seeded bottle episode headless: every stage runs, and the simulator judges success.
#include "sim/SimScene.h"
#include "core/episode/BackendFactory.h"
#include "core/episode/EpisodeJson.h"
#include "core/common/Error.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;

class TestEpisode : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void seededBottleEpisodeSucceeds() {
    sim::SimScene scene("bottle", 0);
    EpisodeConfig cfg;
    cfg.seed = 0;
    Episode ep(scene, makeBackends({}), cfg);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QVERIFY2(r.error.empty(), (r.errorStage + ": " + r.error).c_str());
    QCOMPARE(int(r.timings.size()), int(allStages().size()));
    QVERIFY(r.mask.count() > 100);
    QVERIFY(r.cloud.size() > 100);
    QVERIFY(r.grasp.has_value());
    QVERIFY(!r.skillEvents.empty());
    QVERIFY(r.verdict.has_value());
    QVERIFY2(r.success(), episodeJson(r, 1).c_str());
    // The stand-ins say what they are.
    QCOMPARE(QString::fromStdString(r.backends.at("grounder")), QString("embedded-geometric"));
    QCOMPARE(QString::fromStdString(r.backends.at("reasoner")), QString("offline"));

    QTemporaryDir dir;
    writeEpisodeFolder(r, dir.path().toStdString());
    for (const char* f : {"manifest.json", "rgb.png", "depth.png", "mask.png", "part_cloud.ply", "policy.py"})
      QVERIFY2(QFile::exists(dir.filePath(f)), f);
  }

  // Door seed 5: pulling it open bends the wrist toward its limit, where the damped tracking
  // IK stalls a few millimetres short of each waypoint; without the exactly refined fallback
  // every pull stopped with "no inverse-kinematics solution" and the door at 0.29 rad.
  void doorWhosePullNeedsTheExactIkOpens() {
    sim::SimScene scene("door", 5);
    QFile f(":/policies/door.py");
    QVERIFY(f.open(QIODevice::ReadOnly));
    BackendChoice choice; // oracle grounding, uniform affordance, as sim-check runs it
    choice.grounder = "oracle";
    choice.variant = Variant::NoAffordance;
    EpisodeConfig cfg;
    cfg.seed = 5;
    cfg.variant = choice.variant;
    cfg.policyCode = f.readAll().toStdString();
    Episode ep(scene, makeBackends(choice), cfg);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QVERIFY2(r.verdict.has_value(), (r.errorStage + ": " + r.error).c_str());
    QVERIFY2(r.success(), r.verdict->mechanism.c_str());
  }

  void givenCodeRunsInsteadOfThePlan() {
    sim::SimScene scene("bottle", 1);
    EpisodeConfig cfg;
    cfg.seed = 1;
    cfg.policyCode = "grasp_part()\nrelease_part()\n";
    Episode ep(scene, makeBackends({}), cfg);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QCOMPARE(QString::fromStdString(r.codeSource), QString("file"));
    QCOMPARE(int(r.skillEvents.size()), 2);
    QVERIFY(r.verdict.has_value());
    QVERIFY(!r.success()); // grasping and letting go opens nothing
  }

  void rejectedCodeFailsTheEpisodeClearly() {
    sim::SimScene scene("bottle", 1);
    EpisodeConfig cfg;
    cfg.policyCode = "import os\ngrasp_part()\n";
    Episode ep(scene, makeBackends({}), cfg);
    ep.runToEnd();
    const EpisodeRecord& r = ep.record();
    QCOMPARE(QString::fromStdString(r.errorStage), QString("execute"));
    QVERIFY(QString::fromStdString(r.error).contains("line 1"));
    QVERIFY(r.skillEvents.empty());
    QVERIFY(r.verdict.has_value() && !r.success());
  }

  void operatorFixesRejectedCodeAndReruns() {
    sim::SimScene scene("bottle", 0);
    EpisodeConfig cfg;
    cfg.policyCode = "import os\n";
    Episode ep(scene, makeBackends({}), cfg);
    ep.runToEnd();
    QCOMPARE(QString::fromStdString(ep.record().errorStage), QString("execute"));
    // Nothing moved, so the operator may correct the code and run it.
    ep.setPolicyCode("grasp_part()\n");
    QCOMPARE(ep.next(), Stage::Execute);
    QVERIFY(ep.record().error.empty());
    ep.runToEnd();
    QCOMPARE(int(ep.record().skillEvents.size()), 1);
    QCOMPARE(QString::fromStdString(ep.record().codeSource), QString("operator"));
    // Once the arm has acted, earlier stages cannot be re-run in the same world.
    QVERIFY_THROWS_EXCEPTION(Error, ep.setPolicyCode("release_part()\n"));
    QVERIFY_THROWS_EXCEPTION(Error, ep.setDescription("the cap"));
  }

  void unavailableBackendsAreRefusedByName() {
    BackendChoice c;
    c.grounder = "torchscript";
    QVERIFY_THROWS_EXCEPTION(Error, makeBackends(c));
    c.grounder = "no-such-grounder";
    QVERIFY_THROWS_EXCEPTION(Error, makeBackends(c));
    c = {};
    c.variant = Variant::Full; // the trained model, from a weights file that is not there
    c.affordanceWeights = "/nonexistent/part_affordance.pt";
    try {
      makeBackends(c);
      QFAIL("missing weights were accepted");
    } catch (const Error& e) {
      QVERIFY(QString(e.what()).contains("/nonexistent/part_affordance.pt"));
    }
    QVERIFY_THROWS_EXCEPTION(Error, sim::SimScene("toaster", 0));
  }

  void fullVariantUsesTheEmbeddedModel() {
    BackendChoice c;
    c.variant = Variant::Full;
    const Backends b = makeBackends(c);
    QCOMPARE(QString::fromStdString(b.affordance->name()), QString("pointnet2:part_affordance.pt"));
  }
};

QTEST_GUILESS_MAIN(TestEpisode)
#include "test_episode.moc"
