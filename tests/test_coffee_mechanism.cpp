// The coffee machine's portafilter through the physical arm and the primitive skills: a held
// handle turns the portafilter freely about its own (remote) axis, up to its range, against
// only the declared friction; the drop stays locked until 85% of the range, then a push down
// takes the portafilter out.
#include "sim/SimScene.h"
#include "sim/objects/DeclaredObject.h"
#include "core/skills/PrimitiveSkills.h"

#include <QtTest>
#include <cmath>

using namespace adarpg;
using namespace adarpg::sim;

namespace {

/// A ground-truth part cloud of the handle's top face (normals along `normal`, a unit vector
/// in the world; straight up for a top grasp), standing in for perception.
LocatedPart handleTop(const DeclaredObject& m, const Eigen::Vector3d& normal) {
  const PartGeometry g = m.partGeometry("portafilter_handle");
  const Eigen::AlignedBox3d& box = g.localBox;
  LocatedPart lp;
  // The grip half of the bar, away from the basket, where a hand holds a portafilter.
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) {
      const double x = box.min().x() + (0.15 + 0.4 * i / 19.0) * box.sizes().x();
      const double y = box.min().y() + (0.2 + 0.6 * j / 9.0) * box.sizes().y();
      lp.cloud.points.push_back((g.T_world_link * Eigen::Vector3d(x, y, box.max().z())).cast<float>());
      lp.cloud.normals.push_back(normal.normalized().cast<float>());
    }
  lp.scores.assign(lp.cloud.size(), 1.0f);
  return lp;
}

/// The first seed with a bar handle (shape 0), so the top-face cloud above is exact.
std::uint64_t barHandleSeed() {
  for (std::uint64_t s = 0; s < 100; ++s) {
    SimScene scene("coffee_machine", s);
    if (dynamic_cast<DeclaredObject&>(scene.object()).value("handleShape") == 0) return s;
  }
  return 0;
}

} // namespace

class TestCoffeeMechanism : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void heldHandleTurnsToItsRange_data() {
    QTest::addColumn<double>("tilt");
    QTest::newRow("grasped from above") << 0.0;
    QTest::newRow("grasped from above and the side (40 deg)") << 0.7;
  }

  void heldHandleTurnsToItsRange() {
    QFETCH(double, tilt);
    SimScene scene("coffee_machine", barHandleSeed());
    auto& m = dynamic_cast<DeclaredObject&>(scene.object());
    const double range = m.value("turnRange");
    // Tilted toward the camera's side of the machine (+y in the object frame).
    const Eigen::Vector3d side = Eigen::AngleAxisd(m.value("yaw"), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitY();
    const Eigen::Vector3d normal = std::cos(tilt) * Eigen::Vector3d::UnitZ() + std::sin(tilt) * side;
    PrimitiveSkills skills(scene.arm(), [&](const std::string&) { return handleTop(m, normal); });
    QVERIFY2(skills.invoke({"grasp_part", "", true, 1}), skills.events().back().note.c_str());
    QVERIFY(m.locked("portafilter_drop"));

    // Turned the closing way (clockwise seen from above), the portafilter stays at its stop.
    QVERIFY(!skills.invoke({"push_part", "", true, 2}));
    QVERIFY(m.jointPosition("portafilter_drop") < 0.005);

    // Counter-clockwise seen from above is a counter-clockwise turn of the downward gripper.
    int turns = 0;
    while (m.locked("portafilter_drop") && turns < 10) {
      const bool ok = skills.invoke({"rotate_part", "", false, 3});
      qInfo("turn %d: %s, portafilter_turn %.3f of %.3f", turns, skills.events().back().note.c_str(),
            m.jointPosition("portafilter_turn"), range);
      // Every turn but one that ends on the stop at the range's end turns a full step.
      QVERIFY2(ok || m.jointPosition("portafilter_turn") > range - 0.02, skills.events().back().note.c_str());
      ++turns;
    }
    QVERIFY2(!m.locked("portafilter_drop"), m.mechanismSummary().c_str());
    // Each turn of pi/6 turns the portafilter at least half a step: at most 0.85 range / (pi/12) turns.
    QVERIFY2(turns <= int(std::ceil(0.85 * range / (M_PI / 12))), std::to_string(turns).c_str());
    QVERIFY2(skills.invoke({"push_part", "", true, 4}), skills.events().back().note.c_str());
    skills.invoke({"push_part", "", true, 5});
    QVERIFY2(m.judge().success, m.mechanismSummary().c_str());
  }
};

QTEST_GUILESS_MAIN(TestCoffeeMechanism)
#include "test_coffee_mechanism.moc"
