// OBJ materials as the camera draws them: each material's Kd colour, a map_Kd texture through
// its texture coordinates, a URDF colour over both, and material files that cannot be used
// (missing, outside the object's folder, oversized, corrupt) drawn grey and reported once.
#include "core/common/Error.h"
#include "sim/ObjectFiles.h"
#include "sim/physics/MeshFile.h"
#include "sim/physics/MtlFile.h"
#include "sim/physics/World.h"
#include "sim/render/OffscreenRenderer.h"
#include "tests/UrdfFixtures.h"

#include <QBuffer>
#include <QImage>
#include <QTemporaryDir>
#include <QtTest>

#include <memory>

using namespace adarpg;
using namespace adarpg::sim;
using adarpg::test::write;

namespace {

constexpr int W = 320, H = 240;
constexpr std::int32_t kQuad = 3;
// The camera looks along world +x from (0, 0, 0.5), z up: world +y is the image's left.
const Eigen::Vector3d kEye(0, 0, 0.5), kTarget(1, 0, 0.5);
const Eigen::Vector3d kQuadAt(1.5, 0, 0.5);

// A 0.8 x 0.6 m quad in the mesh's x = 0 plane: the half at y > 0 (the image's left) uses
// material `left`, the other half `right`.
std::string twoMaterialObj(const std::string& library, const std::string& left = "red",
                           const std::string& right = "blue") {
  return "mtllib " + library +
         "\nv 0 0.4 -0.3\nv 0 0.4 0.3\nv 0 0 -0.3\nv 0 0 0.3\nv 0 -0.4 -0.3\nv 0 -0.4 0.3\n"
         "usemtl " +
         left + "\nf 1 3 4 2\nusemtl " + right + "\nf 3 5 6 4\n";
}
const char* kTwoMtl = "# two colours\nnewmtl red\nKd 0.9 0.1 0.1\nKs 0.1 0.1 0.1\n\nnewmtl blue\nKd 0.1 0.2 0.9\n";

// The same quad in one piece, textured: u grows to the image's right, v upwards.
std::string texturedObj(const std::string& library) {
  return "mtllib " + library +
         "\nv 0 0.4 -0.3\nv 0 -0.4 -0.3\nv 0 -0.4 0.3\nv 0 0.4 0.3\n"
         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nusemtl pic\nf 1/1 2/2 3/3 4/4\n";
}

// Quadrants of the texture image as it is seen (top left, top right, bottom left, bottom right).
const QColor kQuadrant[4] = {QColor(220, 40, 40), QColor(40, 200, 40), QColor(40, 40, 220), QColor(220, 220, 40)};

QByteArray quadrantPng() {
  QImage image(64, 64, QImage::Format_RGB888);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) image.setPixelColor(x, y, kQuadrant[(y >= 32 ? 2 : 0) + (x >= 32 ? 1 : 0)]);
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

void writeBytes(const QString& path, const QByteArray& bytes) { write(path, bytes.toStdString()); }

VisualLink linkOf(const std::shared_ptr<const TriangleMesh>& mesh, const Eigen::Vector3f& rgb = {0.7f, 0.7f, 0.7f},
                  bool meshMaterials = true) {
  VisualShape s;
  s.kind = VisualShape::Kind::Mesh;
  s.mesh = mesh;
  s.rgb = rgb;
  s.meshMaterials = meshMaterials;
  VisualLink link;
  link.id = kQuad;
  link.name = "quad/body";
  link.shapes.push_back(s);
  return link;
}

// A thin box whose front face lies where the quad is, in one colour: the reference shading.
VisualLink boxOf(const Eigen::Vector3f& rgb) {
  VisualShape s;
  s.kind = VisualShape::Kind::Box;
  s.size = Eigen::Vector3d(0.002, 0.8, 0.6);
  s.rgb = rgb;
  VisualLink link;
  link.id = kQuad;
  link.name = "quad/body";
  link.shapes.push_back(s);
  return link;
}

struct Rgb {
  int r = 0, g = 0, b = 0;
};

Rgb pixelAt(const Frame& f, const Eigen::Vector3d& world) {
  const Eigen::Vector3d c = f.T_world_cam.inverse() * world;
  const int u = int(f.K.fx * c.x() / c.z() + f.K.cx), v = int(f.K.fy * c.y() / c.z() + f.K.cy);
  const std::uint8_t* p = f.rgb.data() + 3 * (std::size_t(v) * std::size_t(f.width) + std::size_t(u));
  return {p[0], p[1], p[2]};
}

QString str(const Rgb& c) { return QString("(%1, %2, %3)").arg(c.r).arg(c.g).arg(c.b); }

bool near(const Rgb& a, const Rgb& b, int tolerance) {
  return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance && std::abs(a.b - b.b) <= tolerance;
}

// Where the image's left and right halves of the quad are, and its four quadrants.
const Eigen::Vector3d kLeft = kQuadAt + Eigen::Vector3d(0, 0.2, 0), kRight = kQuadAt + Eigen::Vector3d(0, -0.2, 0);
Eigen::Vector3d quadrant(int k) { return kQuadAt + Eigen::Vector3d(0, k % 2 ? -0.2 : 0.2, k < 2 ? 0.15 : -0.15); }

bool mentions(const std::vector<std::string>& warnings, const std::string& a, const std::string& b = {}) {
  for (const auto& w : warnings)
    if (w.find(a) != std::string::npos && w.find(b) != std::string::npos) return true;
  return false;
}

QString joined(const std::vector<std::string>& warnings) {
  QStringList out;
  for (const auto& w : warnings) out << QString::fromStdString(w);
  return out.join(" | ");
}

} // namespace

class ObjectMaterials : public QObject {
  Q_OBJECT

  QTemporaryDir tmp_;
  QDir folder_; // the object's folder: obj/ holds the meshes and libraries, images/ the textures
  std::unique_ptr<OffscreenRenderer> renderer_;

  QString obj(const QString& name) const { return folder_.filePath("obj/" + name); }
  std::shared_ptr<const TriangleMesh> load(const QString& name) const {
    return loadMesh(obj(name).toStdString(), folder_.absolutePath().toStdString());
  }
  /// The links at kQuadAt, turned by `yaw` about the vertical.
  Frame render(const std::vector<VisualLink>& links, double yaw = 0) {
    renderer_->setLinks(links);
    return renderer_->render([yaw](std::int32_t) {
      Eigen::Isometry3d T(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      T.translation() = kQuadAt;
      return T;
    });
  }
  void needCamera() {
    if (!renderer_) QSKIP("no headless EGL context on this machine");
  }

private Q_SLOTS:
  void initTestCase() {
    QVERIFY(tmp_.isValid());
    QDir(tmp_.path()).mkpath("object/obj");
    folder_ = QDir(tmp_.filePath("object"));
    write(obj("two.obj"), twoMaterialObj("two.mtl"));
    write(obj("two.mtl"), kTwoMtl);
    write(obj("tex.obj"), texturedObj("tex.mtl"));
    write(obj("tex.mtl"), "newmtl pic\nKd 1 1 1\nmap_Kd ../images/pic.png\n");
    writeBytes(folder_.filePath("images/pic.png"), quadrantPng());
    try {
      renderer_ = std::make_unique<OffscreenRenderer>(W, H);
      renderer_->setView(kEye, kTarget, Eigen::Vector3d::UnitZ(), 50.0);
    } catch (const Error&) {
      renderer_.reset(); // the loader's cases still run
    }
  }

  void readsEachMaterialsColour() {
    const auto mesh = load("two.obj");
    QVERIFY2(mesh->warnings.empty(), qPrintable(joined(mesh->warnings)));
    QCOMPARE(mesh->materials.size(), std::size_t(2));
    QCOMPARE(mesh->materials[0].name, std::string("red"));
    QVERIFY(mesh->materials[0].defined);
    QVERIFY(mesh->materials[0].rgb.isApprox(Eigen::Vector3f(0.9f, 0.1f, 0.1f)));
    QVERIFY(mesh->materials[1].rgb.isApprox(Eigen::Vector3f(0.1f, 0.2f, 0.9f)));
    QCOMPARE(mesh->triangleMaterials, (std::vector<std::int32_t>{0, 0, 1, 1})); // two quads, triangulated
  }

  void drawsEachMaterialInItsColour() {
    needCamera();
    const Frame f = render({linkOf(load("two.obj"))});
    const Rgb left = pixelAt(f, kLeft), right = pixelAt(f, kRight);
    // Shaded exactly like a box of that colour in the same place.
    const Rgb red = pixelAt(render({boxOf({0.9f, 0.1f, 0.1f})}), kLeft);
    const Rgb blue = pixelAt(render({boxOf({0.1f, 0.2f, 0.9f})}), kRight);
    QVERIFY2(near(left, red, 3), qPrintable(str(left) + " vs " + str(red)));
    QVERIFY2(near(right, blue, 3), qPrintable(str(right) + " vs " + str(blue)));
    QVERIFY2(left.r > 2 * left.b && right.b > 2 * right.r, qPrintable(str(left) + " " + str(right)));
    // Still one link: its ids cover both halves.
    QCOMPARE(f.linkIds[std::size_t(H / 2) * W + W / 2 - 20], kQuad);
    QCOMPARE(f.linkIds[std::size_t(H / 2) * W + W / 2 + 20], kQuad);
  }

  void drawsTheTextureThroughItsCoordinates() {
    needCamera();
    const auto mesh = load("tex.obj");
    QVERIFY2(mesh->warnings.empty(), qPrintable(joined(mesh->warnings)));
    QVERIFY(mesh->materials.at(0).texture);
    QCOMPARE(mesh->materials[0].texture->width, 64);
    const Frame f = render({linkOf(mesh)});
    // The texture scales the lit colour of a white surface in the same place.
    const Frame white = render({linkOf(mesh, {1, 1, 1}, false)});
    for (int k = 0; k < 4; ++k) {
      const Rgb got = pixelAt(f, quadrant(k)), lit = pixelAt(white, quadrant(k));
      const Rgb want{lit.r * kQuadrant[k].red() / 255, lit.g * kQuadrant[k].green() / 255,
                     lit.b * kQuadrant[k].blue() / 255};
      QVERIFY2(near(got, want, 8), qPrintable(QString("quadrant %1: %2, expected %3").arg(k).arg(str(got), str(want))));
    }
  }

  void aDoubleSidedFaceShowsTheSideFacingTheCamera() {
    needCamera();
    // Each face twice, as PartNet-Mobility writes them: the front red, its reversed back blue.
    write(obj("sides.obj"), "mtllib two.mtl\nv 0 0.4 -0.3\nv 0 -0.4 -0.3\nv 0 -0.4 0.3\nv 0 0.4 0.3\n"
                            "usemtl red\nf 1 2 3 4\nusemtl blue\nf 4 3 2 1\n");
    const auto mesh = load("sides.obj");
    QCOMPARE(mesh->twinned, (std::vector<bool>(4, true)));
    const Rgb red = pixelAt(render({boxOf({0.9f, 0.1f, 0.1f})}), kQuadAt);
    const Rgb blue = pixelAt(render({boxOf({0.1f, 0.2f, 0.9f})}), kQuadAt);
    const Frame front = render({linkOf(mesh)}), back = render({linkOf(mesh)}, M_PI);
    // Not a mix of the two over the same pixels: the whole face in one colour.
    for (const auto& at : {kLeft, kQuadAt, kRight}) {
      QVERIFY2(near(pixelAt(front, at), red, 4), qPrintable(str(pixelAt(front, at)) + " vs " + str(red)));
      QVERIFY2(near(pixelAt(back, at), blue, 4), qPrintable(str(pixelAt(back, at)) + " vs " + str(blue)));
    }
  }

  void aUrdfColourWinsOverTheFiles() {
    needCamera();
    const std::string urdf = R"(<robot name="q"><link name="body"><visual><geometry><mesh filename="obj/two.obj"/>
      </geometry><material name="green"><color rgba="0.1 0.8 0.2 1"/></material></visual></link></robot>)";
    World world;
    world.addUrdf("quad", *World::parseUrdf(urdf, "q.urdf"), Eigen::Isometry3d::Identity(), true, kGroupObject,
                  folder_.absolutePath().toStdString());
    std::vector<VisualLink> links;
    for (auto link : world.visuals())
      if (link.name == "quad/body") links.push_back(link);
    QCOMPARE(links.size(), std::size_t(1));
    links[0].id = kQuad;
    const Frame f = render(links);
    const Rgb green = pixelAt(render({boxOf({0.1f, 0.8f, 0.2f})}), kLeft);
    QVERIFY2(near(pixelAt(f, kLeft), green, 3), qPrintable(str(pixelAt(f, kLeft)) + " vs " + str(green)));
    QVERIFY2(near(pixelAt(f, kRight), pixelAt(render({boxOf({0.1f, 0.8f, 0.2f})}), kRight), 3),
             qPrintable(str(pixelAt(f, kRight))));
  }

  void aMissingLibraryIsDrawnGreyAndReported() {
    write(obj("lost.obj"), twoMaterialObj("lost.mtl"));
    const auto mesh = load("lost.obj");
    QCOMPARE(mesh->warnings.size(), std::size_t(1));
    QVERIFY2(mentions(mesh->warnings, "lost.mtl", "not found"), qPrintable(joined(mesh->warnings)));
    QCOMPARE(mesh->triangles.size(), std::size_t(4)); // the mesh itself loads
    needCamera();
    const Frame f = render({linkOf(mesh)});
    const Frame grey = render({boxOf({0.7f, 0.7f, 0.7f})});
    for (const auto& at : {kLeft, kRight})
      QVERIFY2(near(pixelAt(f, at), pixelAt(grey, at), 3), qPrintable(str(pixelAt(f, at))));
  }

  void unusableFilesLeaveWarningsNotErrors_data() {
    QTest::addColumn<QString>("library"); // the .mtl text before blue's, or a library path outside
    QTest::addColumn<QString>("image");   // what goes into images/bad.png
    QTest::addColumn<QString>("expect");  // words of the warning
    QTest::addColumn<bool>("redDrawn");   // the left half keeps its colour
    QTest::addColumn<bool>("blueDrawn");  // the right half keeps its colour
    const QString bad = "newmtl red\nKd 1 0 0\nmap_Kd ../images/bad.png\n";
    QTest::newRow("library outside the folder") << "../../outside.mtl"
                                                << ""
                                                << "outside the object's folder" << false << false;
    QTest::newRow("texture outside the folder") << "newmtl red\nKd 1 0 0\nmap_Kd ../../pic.png\n"
                                                << ""
                                                << "outside the object's folder" << false << true;
    QTest::newRow("missing texture") << "newmtl red\nmap_Kd ../images/none.png\n"
                                     << ""
                                     << "none.png not found" << false << true;
    QTest::newRow("texture is text") << bad << "text"
                                     << "not a PNG or JPEG" << false << true;
    QTest::newRow("corrupt PNG") << bad << "corrupt"
                                 << "bad.png" << false << true;
    QTest::newRow("truncated PNG") << bad << "truncated"
                                   << "bad.png" << false << true;
    QTest::newRow("oversized image") << bad << "huge"
                                     << "over the limit" << false << true;
    QTest::newRow("material not in its library") << "newmtl other\nKd 1 0 0\n"
                                                 << ""
                                                 << "'red' is in none" << false << true;
    // VTK 9.1's own .mtl parser crashes on this first line.
    QTest::newRow("map_Kd before newmtl") << "map_Kd x.png\nnewmtl red\nKd 1 0 0\n"
                                          << ""
                                          << "before any newmtl" << true << true;
  }

  void unusableFilesLeaveWarningsNotErrors() {
    QFETCH(QString, library);
    QFETCH(QString, image);
    QFETCH(QString, expect);
    QFETCH(bool, redDrawn);
    QFETCH(bool, blueDrawn);
    static int n = 0;
    const QString name = QString("case%1").arg(++n); // a file of its own: meshes are cached per file
    write(tmp_.filePath("outside.mtl"), "newmtl red\nKd 1 0 0\n");
    writeBytes(tmp_.filePath("pic.png"), quadrantPng());
    const QString badPath = folder_.filePath("images/bad.png");
    const QByteArray png = quadrantPng();
    QFile::remove(badPath);
    if (image == "text") writeBytes(badPath, "hello, not an image\n");
    if (image == "corrupt") writeBytes(badPath, png.left(16) + QByteArray(400, '\x5a'));
    if (image == "truncated") writeBytes(badPath, png.left(png.size() / 2));
    if (image == "huge") {
      QImage big(4097, 4096, QImage::Format_Grayscale8);
      big.fill(128);
      QVERIFY(big.save(badPath, "PNG"));
    }
    const bool outside = library.startsWith("../");
    const QString mtl = outside ? library : name + ".mtl";
    if (!outside) write(obj(mtl), library.toStdString() + "newmtl blue\nKd 0.1 0.2 0.9\n");
    write(obj(name + ".obj"), twoMaterialObj(mtl.toStdString()));

    std::shared_ptr<const TriangleMesh> mesh;
    try {
      mesh = load(name + ".obj");
    } catch (const Error& e) {
      QFAIL(qPrintable(QString("the mesh was refused: %1").arg(e.what())));
    }
    QVERIFY2(mentions(mesh->warnings, expect.toStdString()), qPrintable(joined(mesh->warnings)));
    QCOMPARE(mesh->triangles.size(), std::size_t(4));
    QCOMPARE(mesh->materials.size(), std::size_t(2));
    QCOMPARE(mesh->materials[0].defined, redDrawn);
    QCOMPARE(mesh->materials[1].defined, blueDrawn);
    if (redDrawn) QVERIFY(mesh->materials[0].rgb.isApprox(Eigen::Vector3f(1, 0, 0)));
  }

  void libraryStatements() {
    std::vector<std::string> problems;
    const auto entries = parseMtl("# a library\nnewmtl a\nKd 0.5\nKa 1 1 1\nmap_Kd -s 2 2 1 -o 0 0 0 wood.png\n"
                                  "newmtl b c\n  Kd 2 -1 0.25\nmap_Kd my texture.png\n"
                                  "newmtl a\nKd 0 0 0\nnewmtl d\nKd nan 0 0\nKd 0.1 0.2\nmap_Kd\n",
                                  problems);
    QCOMPARE(entries.size(), std::size_t(3)); // the second 'a' is ignored
    QCOMPARE(entries[0].name, std::string("a"));
    QVERIFY(entries[0].kd && entries[0].kd->isApprox(Eigen::Vector3f::Constant(0.5f)));
    QCOMPARE(entries[0].mapKd, std::string("wood.png")); // options dropped
    QCOMPARE(entries[1].name, std::string("b c"));
    QVERIFY(entries[1].kd && entries[1].kd->isApprox(Eigen::Vector3f(1, 0, 0.25f))); // clamped to 0..1
    QCOMPARE(entries[1].mapKd, std::string("my texture.png"));
    QVERIFY(!entries[2].kd && entries[2].mapKd.empty());
    QCOMPARE(problems.size(), std::size_t(3));
    QVERIFY2(problems[0].rfind("line 12: Kd needs", 0) == 0, problems[0].c_str());
    QVERIFY2(problems[1].rfind("line 13: Kd needs", 0) == 0, problems[1].c_str());
    QVERIFY2(problems[2].rfind("line 14: map_Kd without a file name", 0) == 0, problems[2].c_str());
  }

  void aProblemInManyMeshesIsReportedOnce() {
    QTemporaryDir tmp;
    const QDir dir(tmp.path());
    adarpg::test::writeCabinet(dir);
    const std::string withMaterial = "mtllib wood.mtl\nusemtl wood\n";
    write(dir.filePath("textured_objs/body.obj"), withMaterial + adarpg::test::boxObj(0.8, 0.6, 0.8));
    write(dir.filePath("textured_objs/drawer.obj"), withMaterial + adarpg::test::boxObj(0.7, 0.2, 0.05));
    write(dir.filePath("textured_objs/wood.mtl"), "newmtl wood\nKd 1 1 1\nmap_Kd ../images/wood.jpg\n");
    const ObjectSummary summary = inspectObjectFile(dir.filePath("adarpg.json").toStdString(), 0);
    QCOMPARE(summary.warnings.size(), std::size_t(1));
    QVERIFY2(mentions(summary.warnings, "images/wood.jpg", "not found"), qPrintable(joined(summary.warnings)));
    QVERIFY(summary.warnings[0].find("drawn grey") != std::string::npos);
  }

  void cleanupTestCase() { renderer_.reset(); }
};

QTEST_MAIN(ObjectMaterials)
#include "test_object_materials.moc"
