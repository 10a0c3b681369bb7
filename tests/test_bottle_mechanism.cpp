// The bottle's hidden mechanism through the physical arm and the primitive skills: the lift
// stays locked until the cap has turned 85% of its range, in the seed's direction only.
#include "SimScene.h"
#include "objects/Bottle.h"
#include "skills/PrimitiveSkills.h"

#include <QtTest>
#include <cmath>

using namespace adarpg;
using namespace adarpg::sim;

namespace {

/// A ground-truth part cloud of the cap's top disc (normals up), standing in for perception.
LocatedPart capTop(Bottle& b) {
  const auto& p = b.params();
  LocatedPart lp;
  const double top = p.bodyHeight + p.neckHeight + p.capHeight + b.lift();
  for (int i = 0; i < 200; ++i) {
    const double r = p.capRadius * std::sqrt((i % 20) / 20.0), a = i * 2.399963;
    lp.cloud.points.emplace_back(float(p.x + r * std::cos(a)), float(p.y + r * std::sin(a)), float(top));
    lp.cloud.normals.emplace_back(0.f, 0.f, 1.f);
  }
  lp.scores.assign(lp.cloud.size(), 1.0f);
  return lp;
}

/// Finds a seed whose cap opens in `direction`.
std::uint64_t seedWithDirection(int direction) {
  for (std::uint64_t s = 0; s < 100; ++s)
    if (BottleParams::fromSeed(s).direction == direction) return s;
  return 0;
}

} // namespace

class TestBottleMechanism : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void seedsDrawBothDirectionsAndRanges() {
    int plus = 0, minus = 0;
    for (std::uint64_t s = 0; s < 20; ++s) {
      const auto p = BottleParams::fromSeed(s);
      (p.direction > 0 ? plus : minus)++;
      QVERIFY(p.range >= 0.5 * BottleParams::kLimit && p.range <= BottleParams::kLimit);
    }
    QVERIFY(plus > 0 && minus > 0);
    QCOMPARE(BottleParams::fromSeed(7).range, BottleParams::fromSeed(7).range); // reproducible
  }

  void liftStaysLockedUntilEnoughTurn_data() {
    QTest::addColumn<int>("direction");
    QTest::newRow("opens counter-clockwise") << +1;
    QTest::newRow("opens clockwise") << -1;
  }

  void liftStaysLockedUntilEnoughTurn() {
    QFETCH(int, direction);
    SimScene scene("bottle", seedWithDirection(direction));
    auto& bottle = dynamic_cast<Bottle&>(scene.object());
    PrimitiveSkills skills(scene.arm(), [&](const std::string&) { return capTop(bottle); });
    QVERIFY2(skills.invoke({"grasp_part", "", true, 1}), skills.events().back().note.c_str());

    // Pulling before turning: the lift is locked.
    QVERIFY(!skills.invoke({"pull_part", "", true, 2}));
    QVERIFY(bottle.lift() < 0.005);
    QVERIFY(!bottle.unlocked());

    // Opening a cap that opens counter-clockwise seen from above means turning the gripper
    // (pointing down) counter-clockwise about its own axis: rotate_part(clockwise=False).
    const bool openClockwise = direction < 0;
    QVERIFY2(!skills.invoke({"rotate_part", "", !openClockwise, 3}), "the wrong way is blocked at once");
    int turns = 0;
    while (!bottle.unlocked() && turns < 12) {
      QVERIFY2(skills.invoke({"rotate_part", "", openClockwise, 4}), skills.events().back().note.c_str());
      ++turns;
      if (!bottle.unlocked()) QVERIFY(std::abs(bottle.capAngle()) < BottleParams::kUnlockFraction * bottle.params().range);
    }
    QVERIFY2(bottle.unlocked(), bottle.mechanismSummary().c_str());
    QVERIFY(std::abs(bottle.capAngle()) >= BottleParams::kUnlockFraction * bottle.params().range);
    QVERIFY2(skills.invoke({"pull_part", "", true, 5}), skills.events().back().note.c_str());
    QVERIFY2(skills.invoke({"pull_part", "", true, 6}), skills.events().back().note.c_str());
    QVERIFY2(bottle.judge().success, std::to_string(bottle.lift()).c_str());
  }
};

QTEST_GUILESS_MAIN(TestBottleMechanism)
#include "test_bottle_mechanism.moc"
