// The simulated arm: its kinematic model agrees with the physics, and it reaches what it is
// commanded to under its compliant controller.
#include "SimScene.h"
#include "objects/DeclaredObject.h"
#include "physics/World.h"

#include <QtTest>

using namespace adarpg;
using namespace adarpg::sim;

class TestSimArm : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void kinematicsMatchesPhysics() {
    SimScene scene("bottle", 3);
    auto& world = scene.world();
    const Body& arm = world.body("arm");
    for (int k = 0; k < 3; ++k) {
      Pose target = scene.arm().endEffector();
      target.position += Eigen::Vector3d(0.05 * k, -0.04 * k, -0.05 * k);
      scene.arm().moveTo(target, 5);
      const Eigen::Isometry3d hand = world.linkPose(arm, arm.link("hand"));
      const Eigen::Vector3d tcp = hand * Eigen::Vector3d(0, 0, 0.1034);
      const Pose ee = scene.arm().endEffector();
      QVERIFY2((tcp - ee.position).norm() < 1e-3, std::to_string((tcp - ee.position).norm()).c_str());
      QVERIFY((hand.linear().col(2) - ee.axis(2)).norm() < 1e-3);
    }
  }

  void objectJointLimitsHoldAgainstTorque() {
    SimScene scene("bottle", 5);
    auto& obj = dynamic_cast<DeclaredObject&>(scene.object());
    Body& bottle = scene.world().body("bottle");
    const int cap = bottle.joint("cap_joint");
    const double direction = obj.value("direction");
    // Twist the cap hard the closing way: its end stop must hold it at the start.
    scene.world().addPreStepHook([&] { bottle.mb->addJointTorque(cap, btScalar(-3.0 * direction)); });
    scene.world().step(240);
    QVERIFY2(direction * obj.jointPosition("cap_joint") > -0.02, obj.mechanismSummary().c_str());
  }

  void reachesCartesianTargets() {
    SimScene scene("bottle", 1);
    Pose start = scene.arm().endEffector();
    Pose target = start;
    target.position += Eigen::Vector3d(0.1, 0.05, -0.15);
    target.orientation = start.orientation * Eigen::AngleAxisd(0.8, Eigen::Vector3d::UnitZ());
    const MotionResult r = scene.arm().moveTo(target, 6);
    QVERIFY2(r.reached, r.note.c_str());
    QVERIFY((scene.arm().endEffector().position - target.position).norm() < 0.01);
  }
};

QTEST_GUILESS_MAIN(TestSimArm)
#include "test_sim_arm.moc"
