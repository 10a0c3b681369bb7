// External articulated objects: a PartNet-Mobility-style URDF with OBJ meshes and a JSON
// sidecar, loaded as is; the export of a task's object, which must behave as its source; and
// broken folders refused naming the file and the field.
#include "sim/ObjectFiles.h"
#include "sim/objects/Placement.h"
#include "tests/UrdfFixtures.h"
#include "tests/OracleEpisode.h"
#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/physics/World.h"
#include "core/perception/OraclePerception.h"

#include <algorithm>
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexShape.h>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <sstream>

using namespace adarpg;
using namespace adarpg::sim;

using namespace adarpg::test;

namespace {

/// The same box as ASCII STL (twelve triangles) and as ASCII PLY (eight vertices, six quads).
std::string boxStl(double x, double y, double z) {
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  auto corner = [&](int k) {
    std::ostringstream v;
    v << ((k & 1) ? x / 2 : -x / 2) << ' ' << ((k & 2) ? y / 2 : -y / 2) << ' ' << ((k & 4) ? z / 2 : -z / 2);
    return v.str();
  };
  std::ostringstream o;
  o << "solid box\n";
  for (const auto& f : faces)
    for (const auto& t : {std::array<int, 3>{f[0], f[1], f[2]}, std::array<int, 3>{f[0], f[2], f[3]}})
      o << " facet normal 0 0 0\n  outer loop\n   vertex " << corner(t[0]) << "\n   vertex " << corner(t[1])
        << "\n   vertex " << corner(t[2]) << "\n  endloop\n endfacet\n";
  o << "endsolid box\n";
  return o.str();
}
std::string boxPly(double x, double y, double z) {
  std::ostringstream o;
  o << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
       "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int k = 0; k < 8; ++k)
    o << ((k & 1) ? x / 2 : -x / 2) << ' ' << ((k & 2) ? y / 2 : -y / 2) << ' ' << ((k & 4) ? z / 2 : -z / 2) << "\n";
  o << "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  return o.str();
}

QString refusal(const std::string& sidecarPath) {
  World world;
  try {
    DeclaredObject o(world, readObjectFile(sidecarPath), sidecarPath, 0);
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

using testing::runOracle;

} // namespace

class TestUrdfObjects : public QObject {
  Q_OBJECT private Q_SLOTS : void partNetStyleFolderLoadsAsIs() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(QDir(tmp.path()));
    World world;
    DeclaredObject cabinet(world, readObjectFile(sidecar), sidecar, 0);
    QCOMPARE(cabinet.task(), std::string("cabinet"));

    // Scaled by 0.5: the handle mesh (0.24 x 0.04 x 0.06 in y-up model units) is 12 x 2 x 3 cm.
    const PartGeometry g = cabinet.partGeometry("link_2");
    const Eigen::Vector3d size = g.localBox.sizes();
    QVERIFY2((size - Eigen::Vector3d(0.12, 0.02, 0.03)).norm() < 1e-6,
             qPrintable(QString("handle box %1 %2 %3").arg(size.x()).arg(size.y()).arg(size.z())));
    // The fixed base joint turns the model's y up into z up: the handle's 3 cm side now spans
    // world x (it faces the robot) and the cabinet stands on the table.
    const Eigen::Vector3d handleInWorld = (g.T_world_link.linear() * Eigen::Vector3d(0, 0, 0.03)).cwiseAbs();
    QVERIFY(handleInWorld.x() > 0.029);
    Body& body = world.body("cabinet");
    const Eigen::Vector3d bodyCentre = world.linkPose(body, body.link("link_0")) * Eigen::Vector3d(0, 0.3 * 0.5, 0);
    QVERIFY2(std::abs(bodyCentre.z() - 0.15) < 1e-6, qPrintable(QString::number(bodyCentre.z())));

    // The meshes collide as their hulls: the drawer's collider spans its scaled box.
    btVector3 lo, hi;
    world.collider(body, body.link("link_1"))->getCollisionShape()->getAabb(btTransform::getIdentity(), lo, hi);
    const Eigen::Vector3d span(hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z());
    QVERIFY2((span - Eigen::Vector3d(0.35, 0.1, 0.025)).cwiseAbs().maxCoeff() < 0.004,
             qPrintable(QString("drawer hull %1 %2 %3").arg(span.x()).arg(span.y()).arg(span.z())));

    // Links without <inertial> get their mass from their collision volume at the default
    // density (300 kg/m^3; the drawer is 0.35 x 0.1 x 0.025 m); the prismatic limit is scaled.
    QVERIFY(std::abs(double(body.mb->getLinkMass(body.link("link_1"))) - 300 * 0.35 * 0.1 * 0.025) < 1e-4);
    const int slide = body.joint("joint_0");
    for (int k = 0; k < 240; ++k) {
      body.mb->addJointTorque(slide, 5.0);
      world.step();
    }
    QVERIFY2(std::abs(cabinet.jointPosition("joint_0")) < 0.003, "a locked drawer stays shut");
    QVERIFY(cabinet.locked("joint_0"));
  }

  void meshesCollideOnTheirOwnSurface() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(QDir(tmp.path()));
    // The handle as an octahedron with its tips 5 cm out along each axis (scaled: 2.5 cm).
    write(tmp.filePath("textured_objs/handle.obj"),
          "v 0.05 0 0\nv -0.05 0 0\nv 0 0.05 0\nv 0 -0.05 0\nv 0 0 0.05\nv 0 0 -0.05\n"
          "f 1 3 5\nf 3 2 5\nf 2 4 5\nf 4 1 5\nf 3 1 6\nf 2 3 6\nf 4 2 6\nf 1 4 6\n");
    World world;
    DeclaredObject cabinet(world, readObjectFile(sidecar), sidecar, 0);
    Body& body = world.body("cabinet");
    auto childOf = [&](const std::string& link) {
      const auto* compound = static_cast<const btCompoundShape*>(
          world.collider(body, body.link(link))->getCollisionShape());
      return static_cast<const btConvexShape*>(compound->getChildShape(0));
    };
    // A mesh that is a box collides as an exact box.
    QCOMPARE(childOf("link_1")->getShapeType(), int(BOX_SHAPE_PROXYTYPE));
    // Any other collides as its hull: its faces lie on the mesh's faces, where contacts with the
    // fingers (boxes) are found.
    const btConvexShape* hull = childOf("link_2");
    QCOMPARE(hull->getShapeType(), int(CONVEX_HULL_SHAPE_PROXYTYPE));
    for (const btVector3& normal : {btVector3(1, 1, 1), btVector3(-1, 1, -1), btVector3(1, -1, -1)}) {
      const double reach = hull->localGetSupportVertexWithoutMarginNonVirtual(normal.normalized())
                               .dot(normal.normalized());
      QVERIFY2(std::abs(reach - 0.025 / std::sqrt(3.0)) < 1e-4,
               qPrintable(QString("face at %1 m, the mesh's at %2 m").arg(reach).arg(0.025 / std::sqrt(3.0))));
    }
    const double tip = hull->localGetSupportVertexWithoutMarginNonVirtual(btVector3(1, 0, 0)).x();
    QVERIFY2(std::abs(tip - 0.025) < 1e-6, qPrintable(QString("tip at %1 m").arg(tip)));
  }

  // A crate's walls as one open-topped mesh: on a body that never moves they collide as the
  // mesh's own triangles, so a box set on the crate's floor rests there (the walls' hull would
  // fill the crate and throw it out); the same mesh on a link that moves collides as its hull.
  void aStillConcaveMeshCollidesAsItsTriangles() {
    QTemporaryDir tmp;
    // Floor and four walls of a 20 cm crate, 10 cm tall, open at the top.
    write(tmp.filePath("crate.obj"), "v -0.1 -0.1 0\nv 0.1 -0.1 0\nv 0.1 0.1 0\nv -0.1 0.1 0\n"
                                     "v -0.1 -0.1 0.1\nv 0.1 -0.1 0.1\nv 0.1 0.1 0.1\nv -0.1 0.1 0.1\n"
                                     "f 1 3 2\nf 1 4 3\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
                                     "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n");
    const std::string mesh = "<geometry><mesh filename=\"crate.obj\"/></geometry>";
    const std::string inertial = "<inertial><mass value=\"0.5\"/><inertia ixx=\"1e-3\" iyy=\"1e-3\" "
                                 "izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
    const std::string crate = "<robot name=\"crate\"><link name=\"base\"><collision>" + mesh +
                              "</collision></link><link name=\"lid\">" + inertial + "<collision>" + mesh +
                              "</collision></link><joint name=\"hinge\" type=\"revolute\"><parent link=\"base\"/>"
                              "<child link=\"lid\"/><origin xyz=\"0 0 0.5\"/><axis xyz=\"0 1 0\"/>"
                              "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>";
    const std::string box = "<robot name=\"box\"><link name=\"base\">" + inertial +
                            "<collision><geometry><box size=\"0.04 0.04 0.04\"/></geometry></collision></link></robot>";
    World world;
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Eigen::Vector3d(0.6, 0, 0.05);
    Body& c = world.addUrdf("crate", *World::parseUrdf(crate, "crate"), at, true, kGroupObject,
                            tmp.path().toStdString());
    const auto childType = [&](int link) {
      return static_cast<const btCompoundShape*>(world.collider(c, link)->getCollisionShape())
          ->getChildShape(0)
          ->getShapeType();
    };
    QCOMPARE(childType(-1), int(SCALED_TRIANGLE_MESH_SHAPE_PROXYTYPE));
    QCOMPARE(childType(c.link("lid")), int(CONVEX_HULL_SHAPE_PROXYTYPE));
    at.translation() = Eigen::Vector3d(0.6, 0, 0.05 + 0.025);
    Body& b = world.addUrdf("box", *World::parseUrdf(box, "box"), at, false, kGroupObject);
    world.step(240);
    const Eigen::Vector3d p = world.linkPose(b, -1).translation();
    QVERIFY2((p - Eigen::Vector3d(0.6, 0, 0.07)).norm() < 0.005,
             qPrintable(QString("the box is at (%1, %2, %3)").arg(p.x()).arg(p.y()).arg(p.z())));
  }

  // A finger pushed against the side of a bottle cap a centimetre and a half across stops at the
  // cap's surface. Bullet's distance test (GJK) misjudges shapes this small by several
  // millimetres when their sides meet, and the finger sank into the cap, touching what lies
  // inside it instead (a bottle's neck); the world finds such contacts between the shapes' faces.
  void aFingerPushedOnASmallCapsSideStopsAtItsSurface_data() {
    QTest::addColumn<double>("turn"); // the finger's turn about the vertical, radians
    QTest::addColumn<bool>("mesh");   // the cap a mesh that stands still: it collides as its triangles
    QTest::newRow("square on") << 0.0 << false;
    QTest::newRow("turned 45 degrees") << M_PI / 4 << false;
    QTest::newRow("square on a mesh's triangles") << 0.0 << true;
    QTest::newRow("turned 2 degrees on a mesh's triangles") << 0.035 << true;
    QTest::newRow("turned 45 degrees on a mesh's triangles") << M_PI / 4 << true;
  }
  void aFingerPushedOnASmallCapsSideStopsAtItsSurface() {
    QFETCH(double, turn);
    QFETCH(bool, mesh);
    QTemporaryDir tmp;
    // A 64-sided prism, open at the bottom: concave to the loader, so a mesh of triangles.
    std::ostringstream obj;
    for (int k = 0; k < 64; ++k)
      for (double z : {0.0, 0.016})
        obj << "v " << 0.015 * std::cos(k * M_PI / 32) << ' ' << 0.015 * std::sin(k * M_PI / 32) << ' ' << z << "\n";
    for (int k = 0; k < 64; ++k) {
      const int a = 2 * k + 1, b = 2 * ((k + 1) % 64) + 1;
      obj << "f " << a << ' ' << b << ' ' << b + 1 << "\nf " << a << ' ' << b + 1 << ' ' << a + 1 << "\n";
      if (k > 0 && k < 63) obj << "f 2 " << a + 1 << ' ' << b + 1 << "\n";
    }
    write(tmp.filePath("cap.obj"), obj.str());
    const std::string cap =
        "<robot name=\"cap\"><link name=\"base\"><collision>" +
        std::string(
            mesh ? "<geometry><mesh filename=\"cap.obj\"/></geometry>"
                 : "<origin xyz=\"0 0 0.008\"/><geometry><cylinder radius=\"0.015\" length=\"0.016\"/></geometry>") +
        "</collision></link></robot>";
    const std::string finger = "<robot name=\"finger\"><link name=\"base\"><inertial><mass value=\"0.1\"/><inertia "
                               "ixx=\"1e-4\" iyy=\"1e-4\" izz=\"1e-4\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"
                               "<collision><geometry><box size=\"0.02 0.015 0.054\"/></geometry></collision></link>"
                               "</robot>";
    World world;
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = Eigen::Vector3d(0.5, 0, 0);
    Body& c = world.addUrdf("cap", *World::parseUrdf(cap, "cap"), at, true, kGroupObject, tmp.path().toStdString());
    QCOMPARE(
        static_cast<const btCompoundShape*>(world.collider(c, -1)->getCollisionShape())->getChildShape(0)->isConcave(),
        mesh);
    // The finger's face 2 mm off the cap's side, pushed toward the cap's axis along its thin side.
    const Eigen::Vector3d toward(-std::sin(turn), std::cos(turn), 0);
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    f.translation() = Eigen::Vector3d(0.5, 0, 0.0275) - toward * (0.015 + 0.0075 + 0.002);
    Body& b = world.addUrdf("finger", *World::parseUrdf(finger, "finger"), f, false, kGroupObject);
    for (int k = 0; k < 240; ++k) {
      b.mb->addBaseForce(btVector3(btScalar(4 * toward.x()), btScalar(4 * toward.y()), 0));
      world.step();
    }
    const Eigen::Vector3d p = world.linkPose(b, -1).translation();
    const double face = (p - Eigen::Vector3d(0.5, 0, p.z())).norm() - 0.0075; // from the cap's axis
    if (mesh && turn == 0.0)
      QEXPECT_FAIL("",
                   "a vertical ridge of triangles met square on by a face whose edges it parallels is missed, "
                   "by Bullet's own face clipping too; two degrees off, it holds",
                   Continue);
    QVERIFY2(std::abs(face - 0.015) < 0.001,
             qPrintable(QString("the finger's face stopped %1 mm from the cap's axis; its side is at 15 mm")
                            .arg(face * 1000, 0, 'f', 2)));
  }

  void stlAndPlyMeshesLoadToo() {
    QTemporaryDir tmp;
    std::string urdf = cabinetUrdf("textured_objs/handle.stl");
    urdf.replace(urdf.find("drawer.obj"), 10, "drawer.ply");
    urdf.replace(urdf.find("drawer.obj"), 10, "drawer.ply");
    const std::string sidecar = writeCabinet(QDir(tmp.path()), urdf);
    write(tmp.filePath("textured_objs/handle.stl"), boxStl(0.24, 0.04, 0.06));
    write(tmp.filePath("textured_objs/drawer.ply"), boxPly(0.7, 0.2, 0.05));
    World world;
    DeclaredObject cabinet(world, readObjectFile(sidecar), sidecar, 0);
    QVERIFY((cabinet.partGeometry("link_2").localBox.sizes() - Eigen::Vector3d(0.12, 0.02, 0.03)).norm() < 1e-6);
    Body& body = world.body("cabinet");
    const auto* drawer = static_cast<const btCompoundShape*>(
        world.collider(body, body.link("link_1"))->getCollisionShape());
    QCOMPARE(drawer->getChildShape(0)->getShapeType(), int(BOX_SHAPE_PROXYTYPE));
    btVector3 lo, hi;
    drawer->getAabb(btTransform::getIdentity(), lo, hi);
    QVERIFY2(std::abs((hi.x() - lo.x()) - 0.35) < 0.003, qPrintable(QString::number(hi.x() - lo.x())));
  }

  void partNetDrawerSlidesToItsScaledLimitOnceUnlocked() {
    QTemporaryDir tmp;
    const std::string sidecar = writeCabinet(QDir(tmp.path()), cabinetUrdf(),
                                             cabinetSidecar(R"("masses": {"link_1": 1.5},)"));
    // The same folder with the lock rule never holding.
    std::string text = readObjectFile(sidecar);
    text.replace(text.find("\"locked\": 1"), 11, "\"locked\": 0");
    World world;
    DeclaredObject cabinet(world, text, sidecar, 0);
    Body& body = world.body("cabinet");
    QCOMPARE(double(body.mb->getLinkMass(body.link("link_1"))), 1.5);
    for (int k = 0; k < 720; ++k) {
      body.mb->addJointTorque(body.joint("joint_0"), 10.0);
      world.step();
    }
    const double q = cabinet.jointPosition("joint_0");
    QVERIFY2(std::abs(q - 0.2) < 0.005, qPrintable(QString("drawer at %1 m, limit 0.4 x 0.5 = 0.2 m").arg(q)));
    QVERIFY(cabinet.judge().success);
  }

  // PartNet-Mobility's screw cap: a slide and a turn on one axis with a link between them that
  // has nothing of its own. The thread holds the slide until the cap has been unscrewed one
  // turn the right-hand way about the direction the slide opens in; turned the other way, or
  // less, it stays on; `thread_turns: 0` frees the slide from the start.
  void aScrewCapIsHeldOnItsThreadUntilUnscrewed_data() {
    QTest::addColumn<double>("axisSign"); // the turn's axis along (+1) or against (-1) the slide's
    QTest::newRow("axes alike") << 1.0;
    QTest::newRow("turn's axis reversed") << -1.0;
  }
  void aScrewCapIsHeldOnItsThreadUntilUnscrewed() {
    QFETCH(double, axisSign);
    QTemporaryDir tmp;
    const std::string cylinder = "<geometry><cylinder radius=\"0.015\" length=\"0.02\"/></geometry>";
    const std::string urdf =
        "<robot name=\"bottle\"><link name=\"body\"><collision><origin xyz=\"0 0 0.05\"/><geometry><cylinder "
        "radius=\"0.03\" length=\"0.1\"/></geometry></collision></link>"
        "<link name=\"helper\"/><joint name=\"lift\" type=\"prismatic\"><parent link=\"body\"/><child "
        "link=\"helper\"/><origin xyz=\"0 0 0.11\"/><axis xyz=\"0 0 1\"/><limit lower=\"0\" upper=\"0.05\"/></joint>"
        "<link name=\"cap\"><visual>" +
        cylinder + "</visual><collision>" + cylinder +
        "</collision></link>"
        "<joint name=\"twist\" type=\"continuous\"><parent link=\"helper\"/><child link=\"cap\"/><axis xyz=\"0 0 " +
        std::to_string(axisSign) + "\"/></joint></robot>";
    write(tmp.filePath("bottle.urdf"), urdf);
    const std::string sidecar = tmp.filePath("adarpg.json").toStdString();
    auto sidecarWith = [&](const std::string& extra) {
      return "{\"task\": \"bottle_cap\", \"instruction\": \"open the bottle\", \"urdf\": \"bottle.urdf\", " + extra +
             "\"pose\": {\"xyz\": [0.5, 0, 0]}, \"parts\": [{\"link\": \"cap\", \"kind\": \"cap\", \"surface\": "
             "\"+z\"}], \"success\": {\"when\": \"lift > 0.02\", \"value\": \"lift\", \"threshold\": 0.02, "
             "\"quantity\": \"cap lift (m)\"}}";
    };
    // Turns the cap by `turns` full turns (counter-clockwise seen from above: the way that
    // unscrews) with the slide pushed up all along; returns where the slide got to.
    auto turnAndLift = [&](World& world, DeclaredObject& bottle, double turns) {
      Body& body = world.body("bottle_cap");
      const int twist = body.joint("twist"), lift = body.joint("lift");
      const double goal = bottle.jointPosition("twist") + axisSign * 2 * M_PI * turns;
      for (int k = 0; k < 2400 && std::abs(bottle.jointPosition("twist") - goal) > 0.05; ++k) {
        body.mb->addJointTorque(twist, btScalar(std::clamp(goal - bottle.jointPosition("twist"), -1.0, 1.0) * 0.5 -
                                                0.05 * body.mb->getJointVel(twist)));
        body.mb->addJointTorque(lift, 2.0);
        world.step();
      }
      for (int k = 0; k < 240; ++k) {
        body.mb->addJointTorque(lift, 2.0);
        world.step();
      }
      return bottle.jointPosition("lift");
    };
    {
      write(tmp.filePath("adarpg.json"), sidecarWith(""));
      World world;
      DeclaredObject bottle(world, readObjectFile(sidecar), sidecar, 0);
      QVERIFY(bottle.locked("lift"));
      QVERIFY2(turnAndLift(world, bottle, -1.5) < 0.002, "tightened, the cap came off");
      QVERIFY2(turnAndLift(world, bottle, 2.0) < 0.002, "half a turn short of unscrewed, the cap came off");
      QVERIFY2(turnAndLift(world, bottle, 1.0) > 0.045, "unscrewed, the cap stayed on");
      QVERIFY(!bottle.locked("lift"));
      QVERIFY(bottle.judge().success);
    }
    {
      write(tmp.filePath("adarpg.json"), sidecarWith("\"thread_turns\": 0, "));
      World world;
      DeclaredObject bottle(world, readObjectFile(sidecar), sidecar, 0);
      QVERIFY(!bottle.locked("lift"));
      QVERIFY2(turnAndLift(world, bottle, 0) > 0.045, "with no thread, the cap stayed on");
    }
    {
      write(tmp.filePath("adarpg.json"), sidecarWith("\"thread_turns\": -1, "));
      QVERIFY(refusal(sidecar).contains("thread_turns: must not be negative"));
    }
  }

  void theCameraSeesTheMeshes() {
    QTemporaryDir tmp;
    SceneOptions options;
    options.objectFile = writeCabinet(QDir(tmp.path()));
    SimScene scene("", 0, options);
    QCOMPARE(scene.task(), std::string("cabinet"));
    const Frame f = scene.camera().capture();
    std::int32_t handle = -1, body = -1;
    for (const auto& l : f.labels) {
      if (l.name == "cabinet/link_2") handle = l.id;
      if (l.name == "cabinet/link_0") body = l.id;
    }
    QVERIFY(handle >= 0 && body >= 0);
    int handlePixels = 0, bodyPixels = 0;
    for (const auto id : f.linkIds) {
      handlePixels += id == handle;
      bodyPixels += id == body;
    }
    QVERIFY2(handlePixels > 100 && bodyPixels > 5000,
             qPrintable(QString("%1 handle, %2 body pixels").arg(handlePixels).arg(bodyPixels)));
    // The live scene view gets the same meshes, shared rather than copied.
    int meshes = 0;
    for (const auto& p : scene.sceneSnapshot().shapes)
      if (p.kind == ScenePrimitive::Kind::Mesh) {
        QVERIFY(p.mesh && !p.mesh->triangles.empty());
        ++meshes;
      }
    QCOMPARE(meshes, 3);
  }

  // A door panel 30 x 25 cm on a wide cabinet, where the arm's hand hangs in front of it in the
  // object's usual view: the camera takes another of its places, where the arm hides little of it.
  void theCameraLooksPastAnArmThatHidesMuchOfThePart() {
    QTemporaryDir tmp;
    const QDir dir(tmp.path());
    write(dir.filePath("body.obj"), boxObj(0.4, 0.9, 0.7));
    write(dir.filePath("door.obj"), boxObj(0.02, 0.3, 0.25));
    const auto mesh = [](const char* file, const char* xyz) {
      const std::string g = std::string("<origin xyz=\"") + xyz + "\"/><geometry><mesh filename=\"" + file +
                            "\"/></geometry>";
      return "<visual>" + g + "</visual><collision>" + g + "</collision>";
    };
    write(
        dir.filePath("mobility.urdf"),
        "<?xml version=\"1.0\"?>\n<robot name=\"wide\"><link name=\"base\"/>\n<link name=\"link_0\">" +
            mesh("body.obj", "0 0 0.35") + "</link>\n<link name=\"link_1\">" + mesh("door.obj", "-0.01 0.21 0.465") +
            "</link>\n<joint name=\"fixed\" type=\"fixed\"><parent link=\"base\"/><child link=\"link_0\"/></joint>\n"
            "<joint name=\"joint_0\" type=\"revolute\"><origin xyz=\"-0.2 -0.425 0.05\"/><axis xyz=\"0 0 1\"/>"
            "<parent link=\"link_0\"/><child link=\"link_1\"/><limit lower=\"0\" upper=\"1.5\"/></joint>\n</robot>\n");
    write(dir.filePath("adarpg.json"), R"J({"task": "wide_door", "instruction": "open the door",
      "urdf": "mobility.urdf", "pose": {"xyz": [0.75, 0, 0]},
      "parts": [{"link": "link_1", "kind": "handle", "surface": "-x"}],
      "success": {"when": "joint_0 > 0.5", "value": "joint_0", "threshold": 0.5, "quantity": "door opening (rad)"}})J");
    SceneOptions options;
    options.objectFile = dir.filePath("adarpg.json").toStdString();
    SimScene scene("", 0, options);
    const Frame f = scene.camera().capture();
    std::int32_t door = -1;
    for (const auto& l : f.labels)
      if (l.name == "wide_door/link_1") door = l.id;
    QVERIFY(door >= 0);
    // The arm's pixels within the door's box in the image, against the door's own.
    int u0 = f.width, u1 = -1, v0 = f.height, v1 = -1, doorPixels = 0;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (f.linkIds[std::size_t(v * f.width + u)] == door)
          ++doorPixels, u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    int armPixels = 0;
    for (int v = v0; v <= v1; ++v)
      for (int u = u0; u <= u1; ++u) armPixels += f.selfMask[std::size_t(v * f.width + u)] != 0;
    QVERIFY2(doorPixels > 1000 && armPixels < doorPixels / 4,
             qPrintable(QString("door %1 pixels, the arm %2 within its box").arg(doorPixels).arg(armPixels)));
  }

  void objectCheckFramesThePartAndSaysWhetherTheArmReachesIt() {
    // A sidecar that names no camera: the camera frames its first part wherever the model
    // stands; the check reports the bounds, the masses, the pixels and the reach.
    auto sidecarAt = [](const std::string& xyz) {
      std::string s = cabinetSidecar();
      const std::string
          camera = R"("pose": {"xyz": [0.75, 0, 0], "yaw": 0}, "look_at": [-0.1, 0, 0.2], "camera": [-0.45, 0.1, 0.3],)";
      const auto at = s.find(camera);
      if (at == std::string::npos) qFatal("the cabinet sidecar changed");
      return s.replace(at, camera.size(), "\"pose\": {\"xyz\": [" + xyz + "]},");
    };
    QTemporaryDir near, far;
    const ObjectSummary s = inspectObjectFile(writeCabinet(QDir(near.path()), cabinetUrdf(), sidecarAt("0.6, 0.25, 0")),
                                              0);
    QCOMPARE(int(s.parts.size()), 1);
    QVERIFY2(s.parts[0].pixels > 500, qPrintable(QString("%1 handle pixels").arg(s.parts[0].pixels)));
    QVERIFY(s.parts[0].reachable);
    QVERIFY(s.parts[0].surfaceNormal.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-6)); // the drawer faces the arm
    QVERIFY(std::abs(s.worldBounds.min().z()) < 1e-6);                           // standing on the table
    QVERIFY(std::abs(s.worldBounds.center().x() - 0.6) < 1e-6 && std::abs(s.worldBounds.center().y() - 0.25) < 1e-6);
    QCOMPARE(int(s.masses.size()), 4); // base, body, drawer, handle
    for (std::size_t i = 1; i < s.masses.size(); ++i) QVERIFY2(s.masses[i].second > 0, s.masses[i].first.c_str());
    // Two metres out the camera still frames it, and the arm does not reach it.
    const ObjectSummary out = inspectObjectFile(writeCabinet(QDir(far.path()), cabinetUrdf(), sidecarAt("2.0, 0, 0")),
                                                0);
    QVERIFY(out.parts[0].pixels > 100);
    QVERIFY(!out.parts[0].reachable);
    QVERIFY(out.parts[0].reachableIfMoved.isZero()); // no small move brings it in reach
    // At the edge of the arm's reach only an approach tilted from the normal reaches it, as a
    // grasp on a bar tries next.
    QTemporaryDir edge, beyond, moved;
    const ObjectSummary e = inspectObjectFile(writeCabinet(QDir(edge.path()), cabinetUrdf(), sidecarAt("1.15, 0, 0")),
                                              0);
    QVERIFY(e.parts[0].reachable && e.parts[0].reachedTilted);
    // Just beyond, the check names the move that brings it in: moved so, it is reached.
    const ObjectSummary b = inspectObjectFile(writeCabinet(QDir(beyond.path()), cabinetUrdf(), sidecarAt("1.25, 0, 0")),
                                              0);
    QVERIFY(!b.parts[0].reachable);
    const Eigen::Vector3d m = b.parts[0].reachableIfMoved;
    QVERIFY(!m.isZero());
    const QString at = QString("%1, 0, %2").arg(1.25 + m.x()).arg(m.z());
    const ObjectSummary r = inspectObjectFile(
        writeCabinet(QDir(moved.path()), cabinetUrdf(), sidecarAt(at.toStdString())), 0);
    QVERIFY2(r.parts[0].reachable, qPrintable("moved to " + at));
  }

  void aCameraLeftToTheSceneLooksPastWhatHidesThePart() {
    // A screen fixed to the cabinet stands 0.2 m in front of the handle, on the line from it to
    // where the camera frames a part facing the arm (up, and toward +y): the camera tries its
    // other places and takes one that shows the handle.
    std::string urdf = cabinetUrdf();
    const std::string screen = R"( <link name="screen">
  <visual><origin xyz="-0.176 0.476 0.776"/><geometry><box size="0.25 0.25 0.25"/></geometry></visual>
 </link>
 <joint name="joint_screen" type="fixed"><parent link="link_0"/><child link="screen"/></joint>
</robot>)";
    urdf.replace(urdf.find("</robot>"), std::string("</robot>").size(), screen);
    std::string sidecar = cabinetSidecar();
    const std::string camera = R"("look_at": [-0.1, 0, 0.2], "camera": [-0.45, 0.1, 0.3],)";
    sidecar.replace(sidecar.find(camera), camera.size(), "");
    QTemporaryDir dir;
    const ObjectSummary s = inspectObjectFile(writeCabinet(QDir(dir.path()), urdf, sidecar), 0);
    QVERIFY2(s.parts[0].pixels > 300, qPrintable(QString("%1 handle pixels").arg(s.parts[0].pixels)));
  }

  void aPartMayBeTheHandleRegionOfItsLink() {
    // PartNet-Mobility puts a drawer's handle in the drawer's link, its visuals named after
    // their parts; "visuals": "handle" makes the part the handle alone, for the camera's
    // labels and the oracle, while the drawer link is what moves.
    std::string urdf = cabinetUrdf();
    const std::string drawerVisual =
        R"(<visual><origin xyz="0 0 0"/><geometry><mesh filename="textured_objs/drawer.obj"/></geometry></visual>)";
    const auto at = urdf.find(drawerVisual);
    QVERIFY(at != std::string::npos);
    urdf.replace(
        at, drawerVisual.size(),
        R"(<visual name="drawer_front-3"><origin xyz="0 0 0"/><geometry><mesh filename="textured_objs/drawer.obj"/></geometry></visual>
  <visual name="handle-4"><origin xyz="0 0 0.04"/><geometry><mesh filename="textured_objs/handle.obj"/></geometry></visual>)");
    std::string sidecar = cabinetSidecar();
    const std::string part = R"("parts": [{"link": "link_2", "kind": "handle", "surface": "+z"}])";
    QVERIFY(sidecar.find(part) != std::string::npos);
    const auto withPart = [&](const std::string& visuals) {
      std::string s = sidecar;
      return s.replace(
          s.find(part), part.size(),
          R"("parts": [{"link": "link_1", "kind": "handle", "name": "drawer handle", "surface": "+z", "visuals": ")" +
              visuals + R"("}])");
    };
    QTemporaryDir tmp;
    SceneOptions options;
    options.objectFile = writeCabinet(QDir(tmp.path()), urdf, withPart("handle"));
    SimScene scene("", 0, options);
    const Frame f = scene.camera().capture();
    std::int32_t region = -1, drawer = -1;
    for (const auto& l : f.labels) {
      if (l.name == "cabinet/link_1:handle") region = l.id;
      if (l.name == "cabinet/link_1") drawer = l.id;
    }
    QVERIFY(region >= 0 && drawer >= 0 && region != drawer);
    OracleGrounder grounder;
    grounder.setDeclaredParts(scene.declaredParts());
    const std::vector<Box> boxes = grounder.ground(f, "the drawer handle");
    QCOMPARE(int(boxes.size()), 1);
    const Mask m = OracleSegmenter().segment(f, boxes[0]);
    int inMask = 0;
    for (std::size_t i = 0; i < m.data.size(); ++i)
      if (m.data[i]) {
        ++inMask;
        QCOMPARE(f.linkIds[i], region); // the handle's pixels only, not the drawer's front around it
      }
    QVERIFY2(inMask > 100, qPrintable(QString("%1 handle pixels").arg(inMask)));
    // The part's box is the handle's alone (0.24 x 0.04 x 0.06 at scale 0.5), not the drawer's
    // around it (0.35 m wide): object check tests the arm's reach there, the camera frames it.
    const ObjectSummary s = inspectObjectFile(options.objectFile, 0);
    QCOMPARE(s.parts[0].pixels, inMask);
    Eigen::Vector3d size = s.parts[0].size;
    std::sort(size.data(), size.data() + 3);
    QVERIFY2((size - Eigen::Vector3d(0.02, 0.03, 0.12)).norm() < 1e-6,
             qPrintable(QString("part box %1 x %2 x %3").arg(size.x()).arg(size.y()).arg(size.z())));
    // A prefix that no visual of the link has is refused, listing the link's visuals.
    QTemporaryDir bad;
    const QString why = refusal(writeCabinet(QDir(bad.path()), urdf, withPart("knob")));
    QVERIFY2(why.contains("parts[0].visuals: link 'link_1' has no visual whose name begins with 'knob' (its visuals: "
                          "drawer_front-3, handle-4)"),
             qPrintable(why));
  }

  void objectCheckSaysWhereADropDownDoorMeetsTheTable() {
    // A box-built cabinet standing on the table with a door hinged along its lower front edge:
    // the door reaches as low as the cabinet, so the cabinet stands kPartClearance up (the door
    // would drag on the table). Opening toward the arm, the door's inner bottom edge sinks below
    // the hinge, so the door meets the table part way down. The check finds where, and the raise
    // it names clears the first half of the way; a drawer meets nothing.
    const auto check = [&](const QTemporaryDir& dir, double hingeHeight, const std::string& pose) {
      write(QDir(dir.path()).filePath("cabinet.urdf"), dropDoorCabinetUrdf(hingeHeight));
      write(QDir(dir.path()).filePath("adarpg.json"), dropDoorCabinetSidecar(pose));
      return inspectObjectFile(QDir(dir.path()).filePath("adarpg.json").toStdString(), 0);
    };
    QTemporaryDir low, raised;
    const ObjectSummary cabinet = check(low, 0.0, "0.6, 0, 0");
    QCOMPARE(cabinet.standsUp, kPartClearance);
    QVERIFY(std::abs(cabinet.worldBounds.min().z() - kPartClearance) < 1e-6);
    const ObjectSummary::Part& atTable = cabinet.parts.at(0);
    QCOMPARE(atTable.joint, std::string("hinge"));
    QCOMPARE(int(atTable.sweep.size()), 1); // the other way, toward 0, is no way at all
    const SweepContact& c = atTable.sweep[0];
    QCOMPARE(c.to, -1.5);
    // The inner edge, 2 cm behind the hinge, sinks 2 cm * sin(angle): the clearance and half a
    // millimetre at asin(5.5 / 20) = 0.28 rad.
    QVERIFY2(c.meetsAt < -0.26 && c.meetsAt > -0.30, qPrintable(QString("meets at %1 rad").arg(c.meetsAt)));
    QVERIFY2(c.halfway > 0.007 && c.halfway < 0.010,
             qPrintable(QString("%1 m by half way").arg(c.halfway))); // 2 cm * sin(0.75), less the clearance
    QVERIFY2(c.deepest > 0.014 && c.deepest < 0.016, qPrintable(QString("%1 m at the end").arg(c.deepest)));
    // Raised by what clears the first half of the way (and a millimetre), the door meets the
    // table only beyond it.
    const ObjectSummary::Part up = check(raised, 0.0, "0.6, 0, " + std::to_string(c.halfway + 0.001)).parts.at(0);
    QCOMPARE(int(up.sweep.size()), 1);
    QVERIFY2(up.sweep[0].halfway == 0 && up.sweep[0].meetsAt < -0.75,
             qPrintable(QString("meets at %1 rad").arg(up.sweep[0].meetsAt)));
    // Hinged 3 cm above the table, the cabinet stands on it and the door opens all the way
    // without meeting it.
    QTemporaryDir clear;
    const ObjectSummary high = check(clear, 0.03, "0.6, 0, 0");
    QCOMPARE(high.standsUp, 0.0);
    QVERIFY(high.parts.at(0).sweep.empty());
    // A drawer slides level: the cabinet's drawer meets nothing.
    QTemporaryDir drawer;
    const ObjectSummary d = inspectObjectFile(writeCabinet(QDir(drawer.path())), 0);
    QCOMPARE(d.parts[0].joint, std::string("joint_0"));
    QVERIFY(d.parts[0].sweep.empty());
  }

  void objectCheckSaysWhereTheHandWouldMeetTheTable() {
    // A drawer's bar handle 4 cm above the table, 16 cm long and level: the fingers close across
    // it, up and down, and the hand, 20 cm along that axis, would reach 6 cm below the table top.
    // The check says so, and raised by what it names, the hand clears the table. A knob as
    // low leaves the hand free to close level, clear of the table.
    const auto check = [&](const QTemporaryDir& dir, const std::string& handle, const std::string& pose) {
      write(QDir(dir.path()).filePath("chest.urdf"), lowDrawerUrdf(handle));
      write(QDir(dir.path()).filePath("adarpg.json"), lowDrawerSidecar(pose));
      return inspectObjectFile(QDir(dir.path()).filePath("adarpg.json").toStdString(), 0).parts.at(0);
    };
    QTemporaryDir bar, raised, knob;
    const ObjectSummary::Part low = check(bar, "0.02 0.16 0.015", "0.55, 0, 0");
    QVERIFY(low.reachable);
    QVERIFY2(low.handClearance < -0.05 && low.handClearance > -0.07, qPrintable(QString::number(low.handClearance)));
    const double raise = std::ceil(100 * (0.01 - low.handClearance)) / 100;
    const ObjectSummary::Part up = check(raised, "0.02 0.16 0.015", "0.55, 0, " + std::to_string(raise));
    QVERIFY2(up.handClearance >= 0.01, qPrintable(QString::number(up.handClearance)));
    QVERIFY2(check(knob, "0.02 0.025 0.025", "0.55, 0, 0").handClearance > 0.01, "a knob's grasp may close level");
  }

  void aLargeMeshWeighsWhatItsVolumeSays() {
    // A 40,000-vertex sphere (a scan-sized mesh) without <inertial>: its hull comes from its
    // extreme points, and the mass from that hull is the solid sphere's at the default density.
    QTemporaryDir tmp;
    const QDir dir(tmp.path());
    std::ostringstream obj;
    const int rings = 200, around = 200;
    const double r = 0.05;
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j < around; ++j) {
        const double th = M_PI * i / rings, ph = 2 * M_PI * j / around;
        obj << "v " << r * std::sin(th) * std::cos(ph) << ' ' << r * std::sin(th) * std::sin(ph) << ' '
            << r * std::cos(th) << "\n";
      }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < around; ++j) {
        const int a = i * around + j + 1, b = i * around + (j + 1) % around + 1, c = a + around, d = b + around;
        obj << "f " << a << ' ' << c << ' ' << d << "\nf " << a << ' ' << d << ' ' << b << "\n";
      }
    write(dir.filePath("ball.obj"), obj.str());
    write(dir.filePath("ball.urdf"), R"(<?xml version="1.0"?>
<robot name="ball"><link name="base"/>
 <link name="ball"><visual><geometry><mesh filename="ball.obj"/></geometry></visual>
  <collision><geometry><mesh filename="ball.obj"/></geometry></collision></link>
 <joint name="fix" type="fixed"><parent link="base"/><child link="ball"/></joint>
 <link name="knob"><visual><origin xyz="0 0 0.06"/><geometry><box size="0.02 0.02 0.02"/></geometry></visual></link>
 <joint name="turn" type="revolute"><axis xyz="0 0 1"/><parent link="ball"/><child link="knob"/><limit lower="-1" upper="1"/></joint>
</robot>)");
    write(dir.filePath("ball.json"), R"J({"task": "ball", "instruction": "turn the knob", "urdf": "ball.urdf",
 "parts": [{"link": "knob", "kind": "knob"}],
 "success": {"when": "turn > 0.5", "value": "turn", "threshold": 0.5, "quantity": "knob angle (rad)"}})J");
    const ObjectSummary s = inspectObjectFile(dir.filePath("ball.json").toStdString(), 0);
    double ball = 0;
    for (const auto& [link, kg] : s.masses)
      if (link == "ball") ball = kg;
    const double solid = 300.0 * 4.0 / 3.0 * M_PI * r * r * r; // the default density, 300 kg/m^3
    QVERIFY2(std::abs(ball - solid) < 0.015 * solid, qPrintable(QString("%1 kg, %2 expected").arg(ball).arg(solid)));
  }

  void exportedObjectBehavesAsItsSource_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<int>("seed");
    QTest::newRow("door seed 3 (lever, hidden direction)") << "door" << 3;
    QTest::newRow("safe seed 5 (knob then handle)") << "safe" << 5;
  }
  void exportedObjectBehavesAsItsSource() {
    QFETCH(QString, task);
    QFETCH(int, seed);
    QTemporaryDir tmp;
    const std::string dir = tmp.filePath("export").toStdString();
    const std::string sidecar = exportTaskObject(task.toStdString(), std::uint64_t(seed), dir);
    QVERIFY(QFile::exists(QString::fromStdString(dir) + "/mobility.urdf"));
    QVERIFY(!QDir(QString::fromStdString(dir) + "/textured_objs").entryList({"*.obj"}).isEmpty());

    const ObjectSummary source = inspectObjectFile(
        QString("%1/resources/objects/%2.json").arg(qEnvironmentVariable("ADARPG_SOURCE_DIR"), task).toStdString(),
        std::uint64_t(seed));
    // Built with another seed, the export is still the exported seed's object.
    const ObjectSummary exported = inspectObjectFile(sidecar, std::uint64_t(seed) + 11);
    QCOMPARE(exported.task, source.task);
    QCOMPARE(exported.mechanism, source.mechanism);
    QCOMPARE(exported.parts.size(), source.parts.size());
    for (std::size_t i = 0; i < source.parts.size(); ++i) {
      QCOMPARE(exported.parts[i].link, source.parts[i].link);
      QVERIFY((exported.parts[i].size - source.parts[i].size).norm() < 1e-6);
    }

    const EpisodeRecord a = runOracle(task.toStdString(), std::uint64_t(seed), "");
    const EpisodeRecord b = runOracle(task.toStdString(), std::uint64_t(seed), sidecar);
    QVERIFY2(a.success(), a.verdict ? a.verdict->mechanism.c_str() : a.error.c_str());
    QVERIFY2(b.success(), b.verdict ? b.verdict->mechanism.c_str() : b.error.c_str());
  }

  void exportReplacesOnlyAnExport() {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath("kept");
    write(dir + "/notes.txt", "mine");
    QVERIFY_THROWS_EXCEPTION(Error, exportTaskObject("bottle", 0, dir.toStdString()));
    QVERIFY(QFile::exists(dir + "/notes.txt"));
    const QString again = tmp.filePath("again");
    exportTaskObject("bottle", 0, again.toStdString());
    exportTaskObject("bottle", 1, again.toStdString()); // an export is replaced whole
    QVERIFY(QFile::exists(again + "/adarpg.json"));
    QCOMPARE(QDir(tmp.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden).size(), 2);
  }

  void brokenFoldersAreRefusedNamingFileAndField_data() {
    QTest::addColumn<QString>("urdf");
    QTest::addColumn<QString>("sidecar");
    QTest::addColumn<QString>("expected");
    const QString okUrdf = QString::fromStdString(cabinetUrdf()), okSidecar = QString::fromStdString(cabinetSidecar());
    QTest::newRow("missing mesh") << QString::fromStdString(cabinetUrdf("textured_objs/gone.obj")) << okSidecar
                                  << "urdf: link 'link_2' collision: mesh 'textured_objs/gone.obj' not found";
    QTest::newRow("mesh of another kind") << QString::fromStdString(cabinetUrdf("textured_objs/handle.dae"))
                                          << okSidecar << "handle.dae: mesh files are read as .obj, .stl or .ply";
    QTest::newRow("malformed urdf") << "<robot name='x'><link name='a'>" << okSidecar << "urdf: ";
    // Limits that do not contain 0 are PartNet-Mobility's own and load (the joint starts inside
    // them); unordered ones are refused.
    QTest::newRow("unordered limits") << QString::fromStdString(cabinetUrdf("package://p/textured_objs/handle.obj",
                                                                            "lower=\"0.4\" upper=\"0.1\""))
                                      << okSidecar
                                      << "urdf: joint 'joint_0': limits [0.200000, 0.050000] must be ordered";
    QTest::newRow("links and urdf") << okUrdf << QString(okSidecar).replace("\"scale\"", "\"links\": [], \"scale\"")
                                    << "urdf: give the object's links or a URDF file, not both";
    QTest::newRow("urdf file missing") << okUrdf << QString(okSidecar).replace("mobility.urdf", "other.urdf")
                                       << "urdf: cannot read";
    QTest::newRow("unknown link in a part")
        << okUrdf << QString(okSidecar).replace("\"link_2\"", "\"link_9\"") << "parts[0].link: no link named 'link_9'";
    QTest::newRow("part without visuals") << okUrdf << QString(okSidecar).replace("\"link_2\"", "\"base\"")
                                          << "parts[0].link: link 'base' has no visual geometry";
    QTest::newRow("mass of no link") << okUrdf
                                     << QString(okSidecar).replace("\"scale\"", "\"masses\": {\"lid\": 1}, \"scale\"")
                                     << "masses.lid: the URDF has no link 'lid'";
    QTest::newRow("rule on no joint") << okUrdf
                                      << QString(okSidecar).replace("\"joint\": \"joint_0\"", "\"joint\": \"joint_9\"")
                                      << "mechanism[0].joint: no joint named 'joint_9'";
    QTest::newRow("unknown part kind") << okUrdf
                                       << QString(okSidecar).replace("\"kind\": \"handle\"", "\"kind\": \"lever\"")
                                       << "parts[0].kind: unknown part kind 'lever'";
    QTest::newRow("negative scale") << okUrdf << QString(okSidecar).replace("0.5,", "-1,") << "scale: must be positive";
    QTest::newRow("rule on a fixed joint")
        << okUrdf << QString(okSidecar).replace("\"joint\": \"joint_0\"", "\"joint\": \"joint_1\"")
        << "mechanism[0].joint: joint 'joint_1' is fixed";
    QTest::newRow("zero joint axis") << QString(okUrdf).replace("<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>")
                                     << okSidecar
                                     << "urdf: joint 'joint_0': the joint axis must be a finite, non-zero vector";
    // urdfdom accepts both: walking a link with two parents never ended (a crash before they were
    // checked), and links in a loop hang from nothing and were left out of the object unsaid.
    QTest::newRow("link with two parents")
        << QString(okUrdf).replace("</robot>", "<joint name=\"joint_2\" type=\"fixed\"><parent link=\"link_0\"/><child "
                                               "link=\"link_2\"/></joint>\n</robot>")
        << okSidecar << "link 'link_2' is the child of two joints ('joint_1' and 'joint_2')";
    QTest::newRow("joints in a loop")
        << QString(okUrdf).replace(
               "</robot>",
               "<link name=\"x\"/><link name=\"y\"/>"
               "<joint name=\"jx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint>"
               "<joint name=\"jy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>\n</robot>")
        << okSidecar << "link 'x' does not hang from the root link 'base' (its joints form a loop)";
    QTest::newRow("box of no size")
        << QString(okUrdf).replace(
               "<collision><origin xyz=\"0 0 0\"/><geometry><mesh filename=\"textured_objs/drawer.obj\"/>",
               "<collision><origin xyz=\"0 0 0\"/><geometry><box size=\"0.2 -0.1 0.2\"/>")
        << okSidecar << "must be positive";
  }
  void brokenFoldersAreRefusedNamingFileAndField() {
    QFETCH(QString, urdf);
    QFETCH(QString, sidecar);
    QFETCH(QString, expected);
    QTemporaryDir tmp;
    const std::string path = writeCabinet(QDir(tmp.path()), urdf.toStdString(), sidecar.toStdString());
    const QString why = refusal(path);
    QVERIFY2(why.startsWith(QString::fromStdString(path) + ": "), qPrintable(why));
    QVERIFY2(why.contains(expected), qPrintable(why));
  }

  void aMeshWithANaNVertexIsRefused() {
    QTemporaryDir tmp;
    const std::string path = writeCabinet(QDir(tmp.path()));
    write(tmp.filePath("textured_objs/drawer.obj"), "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
    const QString why = refusal(path);
    QVERIFY2(why.contains("drawer.obj: line 2: a vertex needs three finite coordinates ('v nan 0 0')"), qPrintable(why));
  }
};

QTEST_GUILESS_MAIN(TestUrdfObjects)
#include "test_urdf_objects.moc"
