// Seeds of the simulated tasks that once failed with the oracle policy and oracle perception,
// run as sim-check runs them, and the skill-level choices that made them open.
#include "tests/OracleEpisode.h"
#include "core/skills/PrimitiveSkills.h"

#include <QtTest>

using namespace adarpg;

namespace {

using testing::runOracle;

std::string calls(const EpisodeRecord& r) {
  std::string s = r.verdict ? r.verdict->mechanism : r.errorStage + ": " + r.error;
  for (const auto& e : r.skillEvents) s += "\n  " + e.call.name + ": " + (e.result ? "ok" : "fail") + " " + e.note;
  return s;
}

} // namespace

class TestSimTasks : public QObject {
  Q_OBJECT
private Q_SLOTS:
  // A part seen from above shows its top face most; the next face is offered too.
  void graspCandidatesOfferEachFace() {
    PartCloud cloud;
    for (int i = 0; i < 300; ++i) { // top face, 3 x 10 cm
      cloud.points.emplace_back(0.6f + 0.0001f * float(i % 30), -0.05f + 0.0033f * float(i / 30), 0.62f);
      cloud.normals.emplace_back(0, 0, 1);
    }
    for (int i = 0; i < 200; ++i) { // front face, 2 x 10 cm
      cloud.points.emplace_back(0.6f, -0.05f + 0.005f * float(i / 10), 0.60f + 0.002f * float(i % 10));
      cloud.normals.emplace_back(-1, 0, 0);
    }
    const std::vector<float> scores(cloud.size(), 1.0f);
    const auto c = graspCandidates(cloud, scores, SkillParams{}, Pose{});
    QCOMPARE(int(c.size()), 2);
    QVERIFY(c[0].normal.isApprox(Eigen::Vector3d::UnitZ(), 1e-6));
    QVERIFY(c[1].normal.isApprox(-Eigen::Vector3d::UnitX(), 1e-6));
    QVERIFY(c[1].pose.axis(2).isApprox(Eigen::Vector3d::UnitX(), 1e-6)); // approaches against it
    QVERIFY(c[0].point.isApprox(c[1].point));                            // the same grasp point
    QVERIFY(chooseGrasp(cloud, scores, SkillParams{}, Pose{}).normal.isApprox(c[0].normal));
    // A face held by fewer than a tenth of the points is no candidate.
    cloud.points.resize(320);
    cloud.normals.resize(320);
    QCOMPARE(int(graspCandidates(cloud, std::vector<float>(320, 1.0f), SkillParams{}, Pose{}).size()), 1);
  }

  // Seeds the oracle policy once lost, each to a cause since mended; each must open.
  void oracleOpensTheSeed_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<int>("seed");
    // Safe seed 1 (unlocked, a rod handle): the rod's top face and the top faces of its
    // standoffs outnumber its front, and the hand pointing down at it is out of reach; the
    // policy then turned the knob, which locked the safe for good.
    // Placed nearer (0.66-0.72 m), the approach from above reached its pre-grasp and stopped
    // 89 mm short of the rod; the fingers closed on nothing, and the hand left there hid the
    // handle from every later look. Now a grasp stopped that short comes in on the next face.
    QTest::newRow("safe handle out of reach from above") << "safe" << 1;
    // Microwave seed 12 (locked): the touch on the release button stopped 21 mm short, the
    // palm across the fingers resting on the door handle beside the button, so the button was
    // never pressed. Turned a quarter turn, the hand reaches it and the door opens.
    QTest::newRow("microwave button beside the handle") << "microwave" << 12;
    // Microwave seed 3 (locked): the touch stopped 18 mm short, on the handle, which passed for
    // a touch under the old 20 mm gap; and a button 14 mm proud of the panel could go in no
    // more than the 70% of its 20 mm travel that unlocks. Now a touch 10 mm short tries the
    // turned hand, and the button stands 20 mm proud.
    QTest::newRow("microwave button pressed past its unlock point") << "microwave" << 3;
    // Lamp seed 14 (a rotary switch): the policy's touch stops 26 mm short either way the hand
    // is turned. Left turned a quarter turn, the grasp that followed kept that finger axis and
    // the wrist ran out of roll before the switch turned far enough.
    QTest::newRow("lamp switch after a failed touch") << "lamp" << 14;
    // Door seed 6: with the lever held turned 60 degrees the pulls stopped at 0.22 rad, the
    // wrist out of roll as the hand followed the door round. The latch stays free once it has
    // given, so the policy turns the lever back before it pulls on, and the door opens.
    QTest::newRow("door pulled with the lever turned back") << "door" << 6;
    // Door seed 10: standing 0.74-0.80 m out, the door's pulls stopped at 0.28 rad with the
    // wrist's pitch (joint 6) at 3.68-3.71 of its 3.75 rad limit, the hand unable to turn on
    // with the door, which then resisted every increment (61-84 N in the grasp). Placed 8 cm
    // nearer, the whole swing to pi/7 lies in the arm's range.
    QTest::newRow("door swing within the wrist's range") << "door" << 10;
    // Window seed 15: the sash stopped at 0.35 rad, the wrist folded back near pi (joint 6),
    // where joints 5 and 7 turn the hand about nearly one axis and it could not turn on with
    // the sash. The free motion's posture cost now keeps the wrist out of that fold.
    QTest::newRow("window sash with the wrist out of its fold") << "window" << 15;
  }
  void oracleOpensTheSeed() {
    QFETCH(QString, task);
    QFETCH(int, seed);
    const EpisodeRecord r = runOracle(task.toStdString(), std::uint64_t(seed));
    QVERIFY2(r.verdict.has_value(), calls(r).c_str());
    QVERIFY2(r.success(), calls(r).c_str());
  }
};

QTEST_GUILESS_MAIN(TestSimTasks)
#include "test_sim_tasks.moc"
