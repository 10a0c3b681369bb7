// The robot's self-mask drawn from its joint angles and the calibrated camera (sim/arm/ArmSelfMask)
// against the simulator behind the bridge (`adarpg robot-server` on a free loopback port): the
// drawn mask covers the pixels the simulator's own link ids give the arm; the bridge client draws
// it into captured frames; the lift never takes the robot's pixels; and an episode with the drawn
// mask ends as it does in process.
#include "core/common/Error.h"
#include "core/geometry/PartCloud.h"
#include "core/robot/RobotBridgeEnvironment.h"
#include "sim/arm/ArmSelfMask.h"
#include "tests/RobotServerChild.h"

#include <QtTest>

#include <memory>

using namespace adarpg;
using testfix::EpisodeRun;
using Server = testfix::RobotServerChild;

namespace {

struct Overlap {
  std::size_t a = 0, b = 0, both = 0;
  double iou() const { return a + b - both ? double(both) / double(a + b - both) : 0.0; }
};

Overlap overlap(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  Overlap o;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    o.a += a[i] != 0;
    o.b += b[i] != 0;
    o.both += a[i] && b[i];
  }
  return o;
}

/// Moves the hand onto the camera's optical axis, `share` of the way from the camera to what it
/// sees at the image centre: the arm then stands in front of the object.
MotionResult moveIntoView(RobotBridgeEnvironment& env, double share) {
  const Frame f = env.camera().capture();
  const std::size_t centre = std::size_t(f.height / 2) * f.width + f.width / 2;
  const Eigen::Vector3d eye = f.T_world_cam.translation();
  const Eigen::Vector3d seen = backProjectPixel(f, f.width / 2, f.height / 2, f.depth[centre]);
  Pose target = env.arm().endEffector();
  target.position = eye + share * (seen - eye);
  return env.arm().moveFree(target, 8);
}

/// The server's own frames (the simulator's mask: the arm's pixels by its link ids) with the
/// arm moved into view.
struct ArmInView {
  RobotBridgeEnvironment env;
  Frame frame;
  JointState joints;
  explicit ArmInView(const std::string& endpoint) : env(endpoint, plain()) {
    moveIntoView(env, 0.6);
    frame = env.camera().capture();
    joints = env.arm().jointState();
  }
  static RobotBridgeOptions plain() {
    RobotBridgeOptions o;
    o.selfMaskMode = SelfMaskMode::Off;
    return o;
  }
};

} // namespace

class TestRobotSelfMask : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void drawnMaskMatchesTheSimulatorsArmPixels() {
    for (const char* task : {"bottle", "door"}) {
      Server server(task, 0);
      QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
      ArmInView view(server.endpoint);
      const Frame& f = view.frame;
      const JointState& joints = view.joints;
      QCOMPARE(int(joints.positions.size()), 7);
      QCOMPARE(QString::fromStdString(joints.names.front()), QString("joint1"));
      QVERIFY(joints.gripperWidth > 0.05); // open
      sim::ArmSelfMask model;
      const std::vector<std::uint8_t> drawn = model.draw(f, joints);
      const Overlap o = overlap(drawn, f.selfMask);
      qInfo("%s: arm pixels by link id %zu, drawn from the joints %zu, both %zu: IoU %.4f", task, o.b, o.a, o.both,
            o.iou());
      QVERIFY2(o.b > 5000, "the arm is in view"); // a test of the mask, not of an empty picture
      QVERIFY2(o.iou() >= 0.9, qPrintable(QString("IoU %1").arg(o.iou())));
      JointState turned = joints; // the mask follows the joints: the base turned by 0.3 rad is elsewhere
      turned.positions[0] += 0.3;
      QVERIFY(overlap(model.draw(f, turned), f.selfMask).iou() < 0.8);

      // The bridge client draws the same into the frames it captures (Draw: in place of the server's).
      RobotBridgeOptions drawing;
      drawing.selfMask = std::make_shared<sim::ArmSelfMask>();
      drawing.selfMaskMode = SelfMaskMode::Draw;
      RobotBridgeEnvironment client(server.endpoint, drawing);
      QVERIFY(client.camera().name().find("self-mask: arm7.urdf") != std::string::npos);
      const Frame g = client.camera().capture();
      QVERIFY(overlap(g.selfMask, drawn).iou() > 0.999);
      QVERIFY(client.safetyEvents().empty());
    }
  }

  void armHiddenBehindTheSceneIsNotMasked() {
    // The same joints seen from behind a wall nearer than the arm: nothing of it is in view.
    Server server("bottle", 0);
    QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
    ArmInView view(server.endpoint);
    Frame& f = view.frame;
    sim::ArmSelfMask model;
    const std::size_t inView = overlap(model.draw(f, view.joints), f.selfMask).a;
    QVERIFY(inView > 5000);
    float nearest = 10;
    for (std::size_t i = 0; i < f.depth.size(); ++i)
      if (f.selfMask[i]) nearest = std::min(nearest, f.depth[i]);
    std::fill(f.depth.begin(), f.depth.end(), nearest / 2); // something nearer than the arm everywhere
    const std::size_t hidden = overlap(model.draw(f, view.joints), f.selfMask).a;
    QCOMPARE(hidden, std::size_t(0));
  }

  void jointsNamedLikeAPandasPoseTheModel() {
    // A Franka server reports panda_joint1..7: they pose the model's joint1..7.
    Server server("bottle", 0);
    QVERIFY2(!server.endpoint.empty(), "robot-server did not print its endpoint");
    ArmInView view(server.endpoint);
    const Frame& f = view.frame;
    JointState joints = view.joints;
    sim::ArmSelfMask model;
    const std::vector<std::uint8_t> byName = model.draw(f, joints);
    for (auto& n : joints.names) n = "panda_" + n;
    QVERIFY(overlap(model.draw(f, joints), byName).iou() > 0.999);
    joints.names.front() = "shoulder";
    QVERIFY_THROWS_EXCEPTION(Error, model.draw(f, joints));
  }

  void liftLeavesTheRobotsPixelsOut() {
    // A part mask that runs onto the arm lifts only the pixels that are not the robot's.
    Frame f;
    f.width = 40;
    f.height = 30;
    f.K = {50, 50, 20, 15, 40, 30};
    f.rgb.assign(std::size_t(40 * 30 * 3), 128);
    f.depth.assign(std::size_t(40 * 30), 1.0f);
    f.selfMask.assign(std::size_t(40 * 30), 0);
    Mask m;
    m.width = 40;
    m.height = 30;
    m.data.assign(std::size_t(40 * 30), 0);
    for (int v = 10; v < 20; ++v)
      for (int u = 5; u < 35; ++u) m.data[std::size_t(v * 40 + u)] = 1;
    for (int v = 0; v < 30; ++v)
      for (int u = 20; u < 40; ++u) f.selfMask[std::size_t(v * 40 + u)] = 1;
    PartCloudParams noCleaning;
    noCleaning.outlierNeighbours = 0;
    const PartCloud cloud = backProject(f, m, noCleaning);
    QCOMPARE(int(cloud.size()), 10 * 15);
    for (const auto& p : cloud.points) QVERIFY(p.x() < 0); // left of the optical axis: the part's side
    std::fill(f.selfMask.begin(), f.selfMask.end(), 1);
    try {
      backProject(f, m, noCleaning);
      QFAIL("a mask on the robot alone lifted points");
    } catch (const Error& e) {
      QVERIFY2(QString(e.what()).contains("self-mask"), e.what());
    }
  }

  void anEpisodeWithTheDrawnMaskGivesTheInProcessVerdict() {
    for (const char* task : {"bottle", "door", "microwave"}) {
      const QString t = task;
      const EpisodeRun local = testfix::runEpisode({"--task", t, "--seed", "1"});
      const EpisodeRun masked = testfix::runEpisode(
          {"--task", t, "--seed", "1", "--robot", "spawn", "--self-mask", "draw"});
      QCOMPARE(local.status, 0);
      QVERIFY2(masked.status == 0, masked.err.constData());
      QVERIFY(masked.record["backends"].toObject()["camera"].toString().contains("self-mask: arm7.urdf"));
      QVERIFY2(local.record["verdict"] == masked.record["verdict"], task);
      QVERIFY2(local.record["success"] == masked.record["success"], task);
    }
  }
};

QTEST_GUILESS_MAIN(TestRobotSelfMask)
#include "test_robot_self_mask.moc"
