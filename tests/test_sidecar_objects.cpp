// The sidecar of a real model: declared part names, start positions and limit overrides,
// orientation and placement, computed masses, joint damping, strict fields, the mesh cache and
// the material colours the camera draws.
#include "sim/ObjectFiles.h"
#include "sim/SimScene.h"
#include "tests/UrdfFixtures.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/physics/World.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace adarpg;
using namespace adarpg::sim;
using namespace adarpg::test;

namespace {

/// The cabinet sidecar with its parts replaced by `parts` (a JSON array).
std::string sidecarWithParts(const std::string& parts) {
  std::string s = cabinetSidecar();
  const std::string from = R"("parts": [{"link": "link_2", "kind": "handle", "surface": "+z"}])";
  s.replace(s.find(from), from.size(), "\"parts\": " + parts);
  return s;
}

} // namespace

class SidecarObjects : public QObject {
  Q_OBJECT

private Q_SLOTS:
  void declaredPartsCarryTheirNamesAndAliases() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(
        QDir(tmp.path()), cabinetUrdf(),
        sidecarWithParts(
            R"([{"link": "link_2", "kind": "handle", "name": "drawer handle", "aliases": ["pull", "drawer pull"]},
                             {"link": "link_1", "kind": "handle"}])"));
    SceneOptions opt;
    opt.objectFile = sidecar;
    SimScene scene("", 0, opt);
    const std::vector<DeclaredPart> parts = scene.declaredParts();
    QCOMPARE(parts.size(), std::size_t(2));
    QCOMPARE(parts[0].link, std::string("link_2"));
    QCOMPARE(parts[0].name, std::string("drawer handle"));
    QCOMPARE(parts[0].aliases, (std::vector<std::string>{"pull", "drawer pull"}));
    QCOMPARE(parts[1].name, std::string("handle")); // unnamed: called by its kind
    QVERIFY(parts[1].aliases.empty());
  }

  void builtInObjectsDeclareTheirParts() {
    for (const std::string& task : simulatedTasks()) {
      SimScene scene(task, 1);
      const std::vector<DeclaredPart> parts = scene.declaredParts();
      QVERIFY2(!parts.empty(), task.c_str());
      for (const auto& p : parts) {
        QVERIFY2(!p.link.empty() && !p.name.empty(), task.c_str());
        QVERIFY(scene.object().partGeometry(p.link).localBox.volume() > 0);
      }
    }
  }

  void badPartNamesAreRefusedNamingTheField() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(
        QDir(tmp.path()), cabinetUrdf(),
        sidecarWithParts(R"([{"link": "link_2", "kind": "handle", "aliases": ["pull", 3]}])"));
    World world;
    try {
      DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
      QFAIL("a non-string alias was accepted");
    } catch (const Error& e) {
      QVERIFY2(std::string(e.what()).find("parts[0].aliases[1]") != std::string::npos, e.what());
    }
  }

  void limitsNotContainingZeroStartInsideThem() {
    QTemporaryDir tmp;
    // PartNet-Mobility writes a button pressed in from 0.05 to 0.2: the drawer starts at 0.05.
    const std::string sidecar = writeCabinet(
        QDir(tmp.path()), cabinetUrdf("package://partnet/textured_objs/handle.obj", "lower=\"0.1\" upper=\"0.4\""));
    World world;
    DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
    QVERIFY2(std::abs(o.jointPosition("joint_0") - 0.05) < 1e-6, "starts at its scaled lower limit");
    for (int k = 0; k < 120; ++k) world.step();
    QVERIFY2(std::abs(o.jointPosition("joint_0") - 0.05) < 0.003, "a lock holds it at its start");
  }

  void startAndLimitOverridesApply() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(
        QDir(tmp.path()), cabinetUrdf(),
        cabinetSidecar(R"("start": {"joint_0": 0.1}, "limits": {"joint_0": [0.02, 0.15]},)"));
    World world;
    DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
    QVERIFY(std::abs(o.jointPosition("joint_0") - 0.1) < 1e-6);
    QVERIFY(o.judge().success); // the success check reads the absolute position
  }

  void badOverridesAreRefusedNamingTheField_data() {
    QTest::addColumn<QString>("extra");
    QTest::addColumn<QString>("expected");
    QTest::newRow("start outside") << R"("start": {"joint_0": 0.5},)"
                                   << "start.joint_0";
    QTest::newRow("unordered limits") << R"("limits": {"joint_0": [0.2, 0.1]},)"
                                      << "limits.joint_0";
    QTest::newRow("fixed joint") << R"("start": {"joint_1": 0.1},)"
                                 << "joint 'joint_1' is fixed";
    QTest::newRow("misspelled field") << R"("scal": 2,)"
                                      << "scal: unknown field (did you mean 'scale'?)";
    QTest::newRow("pose field at the top") << R"("density": 400, "placement": "origin", "up": "+y",)"
                                           << "up: unknown field";
    QTest::newRow("negative damping") << R"("placement": "table", "joint_damping": {"joint_0": -1},)"
                                      << "joint_damping.joint_0";
  }
  void badOverridesAreRefusedNamingTheField() {
    QFETCH(QString, extra);
    QFETCH(QString, expected);
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(QDir(tmp.path()), cabinetUrdf(), cabinetSidecar(extra.toStdString()));
    World world;
    try {
      DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
      QFAIL("accepted");
    } catch (const Error& e) {
      QVERIFY2(std::string(e.what()).find(expected.toStdString()) != std::string::npos, e.what());
      QVERIFY2(std::string(e.what()).find(sidecar) != std::string::npos, e.what());
    }
  }

  void missingSuccessValueIsRefused() {
    QTemporaryDir tmp;
    std::string s = cabinetSidecar();
    const std::string from = R"("value": "joint_0", )";
    s.erase(s.find(from), from.size());
    const std::string sidecar = writeCabinet(QDir(tmp.path()), cabinetUrdf(), s);
    World world;
    QVERIFY_THROWS_EXCEPTION(Error, DeclaredObject(world, readObjectFile(sidecar), sidecar, 0));
  }

  void upAxisAndPlacementStandTheModelOnTheTable() {
    QTemporaryDir tmp;
    // Laid on its back: the model's -x (its front) becomes world +z; the lowest point lands at 0.
    std::string s = cabinetSidecar();
    const std::string from = R"("pose": {"xyz": [0.75, 0, 0], "yaw": 0})";
    s.replace(s.find(from), from.size(), R"("pose": {"xyz": [0.6, 0.1, 0], "up": "-x"})");
    const std::string sidecar = writeCabinet(QDir(tmp.path()), cabinetUrdf(), s);
    World world;
    DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
    Body& body = world.body("cabinet");
    Eigen::AlignedBox3d box;
    for (const char* link : {"link_0", "link_1", "link_2"}) {
      const Eigen::Isometry3d T = world.linkPose(body, body.link(link));
      const std::int32_t id = body.visualIds[std::size_t(body.link(link) + 1)];
      for (const auto& shape : world.visuals()[std::size_t(id)].shapes) {
        const Eigen::AlignedBox3d b = boundsInLink(shape);
        for (int k = 0; k < 8; ++k) box.extend(T * b.corner(Eigen::AlignedBox3d::CornerType(k)));
      }
    }
    QVERIFY2(std::abs(box.min().z()) < 1e-6, qPrintable(QString::number(box.min().z())));
    QVERIFY((box.center().head<2>() - Eigen::Vector2d(0.6, 0.1)).norm() < 1e-6);
    // Lying on its back, it stands as high as it was deep: the body's 0.4 m from its back to
    // its front (z = -0.2 in the model, scaled) plus the drawer and handle in front, whose
    // face is at (0.42 + 0.04 + 0.03) * 0.5 = 0.245 m.
    QVERIFY2(std::abs(box.sizes().z() - 0.445) < 1e-3, qPrintable(QString::number(box.sizes().z())));
  }

  void massComesFromTheVolume() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(QDir(tmp.path()), cabinetUrdf(), cabinetSidecar(R"("density": 1000,)"));
    World world;
    DeclaredObject o(world, readObjectFile(sidecar), sidecar, 0);
    Body& body = world.body("cabinet");
    // The drawer: 0.35 x 0.1 x 0.025 m of water-dense material; the handle (12 x 2 x 3 cm).
    QVERIFY(std::abs(double(body.mb->getLinkMass(body.link("link_1"))) - 0.875) < 1e-3);
    QVERIFY(std::abs(double(body.mb->getLinkMass(body.link("link_2"))) - 0.12 * 0.02 * 0.03 * 1000) < 1e-3);
  }
};

QTEST_GUILESS_MAIN(SidecarObjects)
#include "test_sidecar_objects.moc"
