// The bottle's hidden mechanism through the physical arm and the primitive skills: the lift
// stays locked until the cap has turned 85% of its range, in the seed's direction only.
#include "sim/SimScene.h"
#include "sim/objects/DeclaredObject.h"
#include "core/skills/PrimitiveSkills.h"

#include <QtTest>
#include <cmath>

using namespace adarpg;
using namespace adarpg::sim;

namespace {

/// A ground-truth part cloud of the cap's top disc (normals up), standing in for perception.
LocatedPart capTop(const DeclaredObject& b) {
  const Eigen::Isometry3d base = Eigen::Translation3d(b.value("x"), b.value("y"), 0) *
                                 Eigen::AngleAxisd(b.value("yaw"), Eigen::Vector3d::UnitZ());
  const double top = b.value("top") + b.value("capHeight") + b.jointPosition("lift");
  LocatedPart lp;
  for (int i = 0; i < 200; ++i) {
    const double r = b.value("capRadius") * std::sqrt((i % 20) / 20.0), a = i * 2.399963;
    lp.cloud.points.push_back((base * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), top)).cast<float>());
    lp.cloud.normals.emplace_back(0.f, 0.f, 1.f);
  }
  lp.scores.assign(lp.cloud.size(), 1.0f);
  return lp;
}

/// A seed whose cap opens in `direction` (+1: counter-clockwise seen from above), with a
/// round cap so the ground-truth cloud above is exact.
std::uint64_t seedWith(int direction) {
  for (std::uint64_t s = 0; s < 200; ++s) {
    SimScene scene("bottle", s);
    auto& b = dynamic_cast<DeclaredObject&>(scene.object());
    if (int(b.value("direction")) == direction && b.value("capShape") == 0) return s;
  }
  return 0;
}

} // namespace

class TestBottleMechanism : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void seedsDrawBothDirectionsAndRanges() {
    int plus = 0, minus = 0;
    for (std::uint64_t s = 0; s < 20; ++s) {
      SimScene scene("bottle", s);
      auto& b = dynamic_cast<DeclaredObject&>(scene.object());
      (b.value("direction") > 0 ? plus : minus)++;
      QVERIFY(b.value("threadRange") >= 1.25 && b.value("threadRange") <= 2.5);
      QVERIFY(b.locked("lift"));
    }
    QVERIFY(plus > 0 && minus > 0);
    SimScene a("bottle", 7), b("bottle", 7);
    QCOMPARE(dynamic_cast<DeclaredObject&>(a.object()).urdf(), dynamic_cast<DeclaredObject&>(b.object()).urdf());
  }

  void liftStaysLockedUntilEnoughTurn_data() {
    QTest::addColumn<int>("direction");
    QTest::newRow("opens counter-clockwise") << +1;
    QTest::newRow("opens clockwise") << -1;
  }

  void liftStaysLockedUntilEnoughTurn() {
    QFETCH(int, direction);
    SimScene scene("bottle", seedWith(direction));
    auto& bottle = dynamic_cast<DeclaredObject&>(scene.object());
    const double range = bottle.value("threadRange");
    PrimitiveSkills skills(scene.arm(), [&](const std::string&) { return capTop(bottle); });
    QVERIFY2(skills.invoke({"grasp_part", "", true, 1}), skills.events().back().note.c_str());

    // Pulling before turning: the lift is locked.
    QVERIFY(!skills.invoke({"pull_part", "", true, 2}));
    QVERIFY(bottle.jointPosition("lift") < 0.005);
    QVERIFY(bottle.locked("lift"));

    // Opening a cap that opens counter-clockwise seen from above means turning the gripper
    // (pointing down) counter-clockwise about its own axis: rotate_part(clockwise=False).
    const bool openClockwise = direction < 0;
    // The wrong way the cap stops at its closed end (where it started), however the grasp left it.
    skills.invoke({"rotate_part", "", !openClockwise, 3});
    skills.invoke({"rotate_part", "", !openClockwise, 3});
    QVERIFY2(direction * bottle.jointPosition("cap_joint") > -0.02, bottle.mechanismSummary().c_str());
    QVERIFY(!skills.events().back().result);
    QVERIFY(bottle.locked("lift"));
    int turns = 0;
    while (bottle.locked("lift") && turns < 12) {
      QVERIFY2(skills.invoke({"rotate_part", "", openClockwise, 4}), skills.events().back().note.c_str());
      ++turns;
      if (bottle.locked("lift")) QVERIFY(std::abs(bottle.jointPosition("cap_joint")) < 0.85 * range);
    }
    QVERIFY2(!bottle.locked("lift"), bottle.mechanismSummary().c_str());
    QVERIFY(std::abs(bottle.jointPosition("cap_joint")) >= 0.85 * range);
    QVERIFY2(skills.invoke({"pull_part", "", true, 5}), skills.events().back().note.c_str());
    QVERIFY2(skills.invoke({"pull_part", "", true, 6}), skills.events().back().note.c_str());
    QVERIFY2(bottle.judge().success, bottle.mechanismSummary().c_str());
  }
};

QTEST_GUILESS_MAIN(TestBottleMechanism)
#include "test_bottle_mechanism.moc"
