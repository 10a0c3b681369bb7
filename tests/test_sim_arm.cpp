// The simulated arm: its kinematic model agrees with the physics, and it reaches what it is
// commanded to under its compliant controller.
#include "sim/SimScene.h"
#include "sim/arm/KinematicChain.h"
#include "sim/arm/NullSpace.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/physics/World.h"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <memory>

using namespace adarpg;
using namespace adarpg::sim;

namespace {

// A knob standing 4 cm out of a 6 cm body, lifted on a prismatic joint; its collider reaches
// `reach` into the body below it, as a cap's hull reaches over a bottle's neck.
SceneOptions knobScene(const QTemporaryDir& tmp, double reach = 0) {
  const QString file = tmp.filePath("knob.json");
  QFile f(file);
  if (!f.open(QIODevice::WriteOnly)) qFatal("cannot write %s", qPrintable(file));
  QByteArray text(R"json({"task": "knob", "instruction": "lift the knob", "pose": {"xyz": [0.55, 0, 0]},
    "links": [
      {"name": "body", "mass": 2, "shapes": [{"box": [0.2, 0.2, 0.06], "xyz": [0, 0, 0.03]}]},
      {"name": "knob", "mass": 0.05, "shapes": [{"box": [0.015, 0.06, HEIGHT], "xyz": [0, 0, MIDDLE]}],
       "joint": {"name": "lift", "type": "prismatic", "parent": "body", "xyz": [0, 0, 0.06], "axis": [0, 0, 1],
                 "lower": 0, "upper": 0.1}}],
    "parts": [{"link": "knob", "kind": "knob", "surface": "+z"}],
    "success": {"when": "lift > 0.02", "value": "lift", "threshold": 0.02, "quantity": "lift (m)"}})json");
  text.replace("HEIGHT", QByteArray::number(0.04 + reach)).replace("MIDDLE", QByteArray::number(0.02 - reach / 2));
  f.write(text);
  SceneOptions o;
  o.objectFile = file.toStdString();
  return o;
}

// Closes the fingers across the knob from above, their tips coming to rest on the body's top;
// false when the hand does not reach above it.
bool graspKnobFromAbove(SimScene& scene) {
  Pose above; // looking down, the fingers closing along x, across the knob
  above.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX())) *
                      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  above.position = Eigen::Vector3d(0.55, 0, 0.2);
  scene.arm().setGripper(false);
  if (!scene.arm().moveFree(above, 6).reached) return false;
  Pose down = above;
  down.position.z() = 0.04; // 2 cm below the body's top: the fingertips come to rest on it
  scene.arm().moveTo(down, 6);
  scene.arm().setGripper(true);
  return true;
}

} // namespace

class TestSimArm : public QObject {
  Q_OBJECT private Q_SLOTS : void kinematicsMatchesPhysics() {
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

  // Of the turns of a grasp about its approach axis, the arm names the one that leaves its
  // wrist roll mid-range: however far a round part's grasp comes turned, the hand arrives with
  // its last joint near the middle of its range; a grasp across a bar turns by half turns only.
  void roomiestRollCentresTheWrist() {
    SimScene scene("bottle", 1);
    const Body& arm = scene.world().body("arm");
    Pose down = scene.arm().endEffector();
    down.position += Eigen::Vector3d(0.05, 0.0, -0.1);
    for (double turn : {-2.0, 0.0, 1.5}) {
      Pose target = down;
      target.orientation = down.orientation * Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ());
      const Pose rolled = scene.arm().roomiestRoll(target, 0);
      QVERIFY((rolled.position - target.position).norm() < 1e-9);
      QVERIFY((rolled.axis(2) - target.axis(2)).norm() < 1e-6); // turned about the approach only
      MotionResult r = scene.arm().moveFree(target, 6);
      QVERIFY2(r.reached, r.note.c_str());
      const double asTurned = arm.mb->getJointPos(arm.joint("joint7"));
      r = scene.arm().moveFree(rolled, 6);
      QVERIFY2(r.reached, r.note.c_str());
      const double wrist = arm.mb->getJointPos(arm.joint("joint7"));
      QVERIFY2(std::abs(wrist) < 0.6 && std::abs(wrist) <= std::abs(asTurned) + 0.05,
               qPrintable(QStringLiteral("turn %1: wrist at %2 rad, %3 as turned").arg(turn).arg(wrist).arg(asTurned)));
      const Pose bar = scene.arm().roomiestRoll(target, M_PI);
      const double half = Eigen::AngleAxisd(bar.orientation * target.orientation.conjugate()).angle();
      QVERIFY2(half < 1e-6 || std::abs(half - M_PI) < 1e-6, qPrintable(QString::number(half)));
    }
  }

  // Fingers closed on a knob while their tips rest on the body it stands on hold the knob, the
  // link they squeeze, not the body they touch from above: the hand lifts the knob on its joint.
  void theFingersHoldTheLinkTheySqueeze() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    SimScene scene("", 0, knobScene(tmp));
    QVERIFY(graspKnobFromAbove(scene));
    // Both fingers touch both links: the body under their tips, the knob between them.
    World& w = scene.world();
    const Body& arm = w.body("arm");
    const Body& object = w.body("knob");
    for (int finger : {arm.joint("finger_joint1"), arm.joint("finger_joint2")})
      QVERIFY(w.touching(arm, finger, object, -1) && w.touching(arm, finger, object, object.link("knob")));
    QVERIFY(scene.arm().holding());
    // Held, the knob no longer collides with the fingers (the grip stands for their contacts):
    // contacts left over from the squeeze would push the fingers and the knob apart against it.
    scene.arm().holdHere();
    for (int finger : {arm.joint("finger_joint1"), arm.joint("finger_joint2")})
      QVERIFY(!w.touching(arm, finger, object, object.link("knob")));
    Pose up = scene.arm().endEffector();
    up.position.z() += 0.05;
    scene.arm().moveTo(up, 6);
    const Verdict v = scene.judge();
    QVERIFY2(v.progress > 0.03, v.mechanism.c_str());
  }

  // A body's links never collide with each other, however often each has been held: a grasp
  // has the fingers pass through the link it holds, and lets them touch again once open. Two
  // parts held in turn that then met would meet wherever their hulls overlap (a cap's hull
  // holds the bottle's neck), and the two fingers would meet each other.
  void linksHeldInTurnStillPassThroughTheirOwnBody() {
    QTemporaryDir tmp;
    QVERIFY(tmp.isValid());
    SimScene scene("", 0, knobScene(tmp, 0.01));
    World& w = scene.world();
    const Body& arm = w.body("arm");
    const Body& object = w.body("knob");
    const int knob = object.link("knob"), finger1 = arm.joint("finger_joint1"), finger2 = arm.joint("finger_joint2");
    btCollisionObject* fingers = w.collider(arm, finger1);
    for (btCollisionObject* held : {w.collider(object, knob), w.collider(object, -1), w.collider(arm, finger2)}) {
      held->setIgnoreCollisionCheck(fingers, true); // as held, then let go of
      fingers->setIgnoreCollisionCheck(held, true);
      held->setIgnoreCollisionCheck(fingers, false);
      fingers->setIgnoreCollisionCheck(held, false);
    }
    scene.arm().setGripper(true); // closed on nothing, the fingers come together
    w.step(120);
    QVERIFY(!w.touching(object, knob, object, -1));
    QVERIFY(!w.touching(arm, finger1, arm, finger2));
  }

  // A steady push on the hand moves the tool by about force / stiffness under Cartesian
  // impedance, and much less under the stiff joint impedance: the compliance is real, and set
  // by the gains.
  void cartesianImpedanceYieldsByItsStiffness() {
    const auto deflection = [](ArmGains::Control control, double stiffness) {
      SceneOptions o;
      o.gains.control = control;
      o.gains.translationalStiffness = stiffness;
      SimScene scene("bottle", 2, o);
      scene.arm().holdHere();
      const Eigen::Vector3d before = scene.arm().endEffector().position;
      Body& arm = scene.world().body("arm");
      const int hand = arm.link("hand");
      scene.world().addPreStepHook([&] { arm.mb->addLinkForce(hand, btVector3(0, 10, 0)); });
      scene.world().step(480);
      return (scene.arm().endEffector().position - before).y();
    };
    const double soft = deflection(ArmGains::Control::Cartesian, 1000);
    const double stiff = deflection(ArmGains::Control::Cartesian, 4000);
    const double joint = deflection(ArmGains::Control::Joint, 1000);
    qInfo("10 N sideways: %.2f mm at 1000 N/m, %.2f mm at 4000 N/m, %.2f mm under joint impedance", 1000 * soft,
          1000 * stiff, 1000 * joint);
    QVERIFY2(soft > 0.006 && soft < 0.014, std::to_string(soft).c_str());      // 10 mm expected
    QVERIFY2(stiff > 0.0015 && stiff < 0.0035, std::to_string(stiff).c_str()); // 2.5 mm expected
    QVERIFY(joint < soft);
  }

  // The posture pull goes through the dynamically consistent projector: from rest, a joint
  // torque N tau moves the elbow but not the tool (so a held handle feels none of it), where
  // the static projector I - J^T (J^+)^T lets the same torque move the tool.
  void nullSpaceTorqueLeavesTheToolAtRest() {
    World world;
    QFile f(":/robots/arm7.urdf");
    QVERIFY(f.open(QIODevice::ReadOnly));
    const auto model = World::parseUrdf(f.readAll().toStdString(), "arm7.urdf");
    Body& arm = world.addUrdf("arm", *model, Eigen::Isometry3d::Identity(), true, kGroupArm);
    Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
    tool.translation().z() = 0.1034;
    const KinematicChain chain(*model, "hand", tool);
    std::vector<int> links;
    for (const auto& n : chain.jointNames()) links.push_back(arm.joint(n));
    const std::array<double, 7> pose = {0.3, -0.4, 0.2, -2.0, 0.3, 1.9, 0.4};
    Eigen::VectorXd q(7);
    for (int i = 0; i < 7; ++i) q[i] = pose[std::size_t(i)];
    const auto rest = [&] {
      for (int i = 0; i < 7; ++i) arm.mb->setJointPos(links[std::size_t(i)], btScalar(q[i]));
      for (int i = 0; i < arm.mb->getNumLinks(); ++i) arm.mb->setJointVel(i, 0);
      for (const char* finger : {"finger_joint1", "finger_joint2"}) arm.mb->setJointPos(arm.joint(finger), 0.02);
    };
    auto torque = std::make_shared<Eigen::VectorXd>(Eigen::VectorXd::Zero(7));
    world.addPreStepHook([&arm, &world, &links, torque] {
      const btVector3 g = world.bullet().getGravity();
      for (int i = 0; i < arm.mb->getNumLinks(); ++i) arm.mb->addLinkForce(i, -g * arm.mb->getLinkMass(i));
      for (int i = 0; i < 7; ++i) arm.mb->addJointTorque(links[std::size_t(i)], btScalar((*torque)[i]));
    });
    rest();
    world.step(); // Bullet factorises the mass matrix at this posture
    const Eigen::MatrixXd Minv = inverseMassMatrix(*arm.mb, links);
    QCOMPARE(int(Minv.rows()), 7);
    QVERIFY(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Minv).eigenvalues().minCoeff() > 0);
    const Eigen::MatrixXd J = chain.jacobian(q);
    const auto toolSpeed = [&](const Eigen::MatrixXd& N) {
      Eigen::VectorXd tau0(7);
      tau0 << 5, -5, 5, -5, 3, -3, 2; // N m, a posture pull of the size the controller makes
      *torque = N * tau0;
      rest();
      world.step();
      Eigen::VectorXd qd(7), qNow(7);
      for (int i = 0; i < 7; ++i) {
        qd[i] = arm.mb->getJointVel(links[std::size_t(i)]);
        qNow[i] = arm.mb->getJointPos(links[std::size_t(i)]);
      }
      const Eigen::Matrix<double, 6, 1> v = chain.jacobian(qNow) * qd;
      return std::make_pair(v.head<3>().norm() + 0.1 * v.tail<3>().norm(), qd.norm());
    };
    const Eigen::MatrixXd JJt = J * J.transpose() + 1e-4 * Eigen::MatrixXd::Identity(6, 6);
    const Eigen::MatrixXd staticN = Eigen::MatrixXd::Identity(7, 7) -
                                    J.transpose() * (J.transpose() * JJt.inverse()).transpose();
    const auto [dcTool, dcJoints] = toolSpeed(dynamicallyConsistentNullSpace(J, Minv));
    const auto [staticTool, staticJoints] = toolSpeed(staticN);
    qInfo("after one step of a null-space torque: tool %.2e m/s (dynamically consistent) vs %.2e m/s (static); "
          "joints %.2e vs %.2e rad/s",
          dcTool, staticTool, dcJoints, staticJoints);
    QVERIFY2(dcJoints > 1e-4, "the null-space torque must move the joints at all");
    QVERIFY2(staticTool > 1e-5, "the static projector is expected to move the tool");
    QVERIFY2(dcTool < 0.2 * staticTool, std::to_string(dcTool).c_str());
  }
};

QTEST_GUILESS_MAIN(TestSimArm)
#include "test_sim_arm.moc"
