// Declarative object files: expressions, a small object built from a file, and bad files
// refused with the file and the field named.
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/objects/Expression.h"
#include "sim/physics/World.h"
#include "sim/SimScene.h"

#include <QFile>
#include <QtTest>

using namespace adarpg;
using namespace adarpg::sim;

namespace {

/// A small drawer object with a lock released by turning its knob: tests/data/drawer.json.
std::string drawerFile() {
  QFile f(qEnvironmentVariable("ADARPG_SOURCE_DIR") + "/tests/data/drawer.json");
  if (!f.open(QIODevice::ReadOnly)) qFatal("tests/data/drawer.json is missing");
  return f.readAll().toStdString();
}

/// Writes JSON fragments with single quotes so they read cleanly here.
std::string dq(std::string s) {
  for (auto& c : s)
    if (c == '\'') c = '"';
  return s;
}

std::string withReplaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

QString refusal(const std::string& json) {
  World world;
  try {
    DeclaredObject o(world, json, "drawer.json", 1);
  } catch (const Error& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

} // namespace

class TestObjectFiles : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void expressions() {
    ExpressionContext c(1);
    c.set("a", 2);
    QCOMPARE(c.eval("1 + 2 * a ^ 2"), 9.0);
    QCOMPARE(c.eval("-(a - 5) / 3"), 1.0);
    QCOMPARE(c.eval("min(a, 1) + max(a, 1)"), 3.0);
    QCOMPARE(c.eval("a > 1 && !(a == 3) || 0"), 1.0);
    QVERIFY(qAbs(c.eval("cos(pi)") + 1) < 1e-12);
    for (int k = 0; k < 100; ++k) {
      const double u = c.eval("uniform(0.2, 0.3)"), p = c.eval("pick(3)");
      QVERIFY(u >= 0.2 && u <= 0.3);
      QVERIFY(p == 0 || p == 1 || p == 2);
    }
    ExpressionContext c1(7), c2(7);
    QCOMPARE(c1.eval("uniform(0, 1)"), c2.eval("uniform(0, 1)")); // seeded
    for (const char* bad : {"1 +", "b * 2", "sqrt(-1)", "min(1)", "1 / 0", "foo(1)", "(1", "1e999", "10 ^ 400",
                            "pick(1e12)", "uniform(0, 10 ^ 400)"})
      QVERIFY_THROWS_EXCEPTION(Error, c.eval(bad));
    // A hostile file's nesting is an error, not the end of the stack (a crash before).
    std::string powers = "2";
    for (int i = 0; i < 100000; ++i) powers += "^1";
    for (const std::string& deep :
         {std::string(200000, '(') + "1" + std::string(200000, ')'), std::string(200000, '-') + "1", powers}) {
      try {
        c.eval(deep);
        QFAIL("a deeply nested expression was evaluated");
      } catch (const Error& e) {
        QVERIFY2(QString(e.what()).contains("nested more than 200 deep") && std::string(e.what()).size() < 300,
                 e.what());
      }
    }
    QCOMPARE(c.eval(std::string(90, '(') + "-a" + std::string(90, ')')), -2.0); // nesting a file might use
  }

  void drawerFromAFileFollowsItsRules() {
    World world;
    DeclaredObject drawer(world, drawerFile(), "drawer.json", 3);
    QCOMPARE(QString::fromStdString(drawer.task()), QString("drawer"));
    QVERIFY(drawer.locked("slide"));
    QVERIFY(!drawer.judge().success);
    QCOMPARE(int(drawer.parts().size()), 1);
    QVERIFY(QString::fromStdString(drawer.urdf()).contains("<joint name=\"turn\" type=\"revolute\">"));
    const double w = drawer.value("w");
    QVERIFY(w >= 0.2 && w <= 0.3);
  }

  void badFilesAreRefusedNamingTheField_data() {
    QTest::addColumn<QString>("json");
    QTest::addColumn<QString>("expected");
    const std::string d = drawerFile();
    QTest::newRow("malformed JSON") << QString::fromStdString(d.substr(0, 40)) << "malformed JSON";
    QTest::newRow("missing joint") << QString::fromStdString(withReplaced(
                                          d,
                                          dq("],\n     'joint': {'name': 'slide', 'type': 'prismatic', "
                                             "'parent': 'cabinet', 'axis': [0, -1, 0], 'lower': 0, 'upper': 0.2}"),
                                          "]"))
                                   << "links[1].joint: missing";
    QTest::newRow("negative limit") << QString::fromStdString(withReplaced(d, dq("'lower': 0, 'upper': 0.2"),
                                                                           dq("'lower': 0.1, 'upper': -0.2")))
                                    << "links[1].joint: limits must satisfy";
    QTest::newRow("unknown part kind") << QString::fromStdString(
                                              withReplaced(d, dq("'kind': 'knob'"), dq("'kind': 'lever arm'")))
                                       << "parts[0].kind: unknown part kind 'lever arm'";
    QTest::newRow("bad affordance surface")
        << QString::fromStdString(withReplaced(d, dq("'kind': 'knob'"), dq("'kind': 'knob', 'surface': 'front'")))
        << "parts[0].surface: 'front' is not one of";
    QTest::newRow("unknown parent") << QString::fromStdString(
                                           withReplaced(d, dq("'parent': 'drawer'"), dq("'parent': 'lid'")))
                                    << "links[2].joint.parent: 'lid' is not a link declared before";
    QTest::newRow("unknown rule") << QString::fromStdString(withReplaced(d, dq("'type': 'set'"), dq("'type': 'magic'")))
                                  << "mechanism[0].type: unknown rule 'magic'";
    QTest::newRow("bad expression") << QString::fromStdString(
                                           withReplaced(d, dq("'uniform(0.2, 0.3)'"), dq("'uniform(0.2, 0.3'")))
                                    << "parameters.w: in expression";
    QTest::newRow("zero size") << QString::fromStdString(
                                      withReplaced(d, dq("'box': ['w', 0.3, 0.2]"), dq("'box': ['w', 0, 0.2]")))
                               << "links[0].shapes[0]: shape dimensions must be positive";
    QTest::newRow("unknown joint in a rule")
        << QString::fromStdString(withReplaced(d, dq("'joint': 'slide', 'while'"), dq("'joint': 'hinge', 'while'")))
        << "mechanism[1].joint: no joint named 'hinge'";
    QTest::newRow("a billion copies") // made them one by one, for minutes, before
        << QString::fromStdString(
               withReplaced(d, dq("'box': ['w', 0.3, 0.2]"), dq("'box': ['w', 0.3, 0.2], 'repeat': 1e9")))
        << "links[0].shapes[0].repeat: must be a whole number from 0 to 1000";
    QTest::newRow("broken success check")
        << QString::fromStdString(withReplaced(d, dq("'when': 'slide > 0.05'"), dq("'when': 'slidr > 0.05'")))
        << "unknown name 'slidr'";
  }

  void badFilesAreRefusedNamingTheField() {
    QFETCH(QString, json);
    QFETCH(QString, expected);
    const QString why = refusal(json.toStdString());
    QVERIFY2(why.startsWith("drawer.json") || why.contains("drawer.json"), qPrintable(why));
    QVERIFY2(why.contains(expected), qPrintable(why));
  }

  void declaredSurfaceIsTheNamedFaceOfThePart() {
    World world;
    DeclaredObject o(world, embeddedObjectFile("bottle"), "bottle", 3);
    const PartGeometry g = o.partGeometry("cap");
    QVERIFY(!g.localBox.isEmpty());
    // The cap's top face: an upward normal, at the top of the cap's box in the world.
    QVERIFY(g.worldNormal().z() > 0.99);
    const double top = (g.T_world_link *
                        Eigen::Vector3d(g.localBox.center().x(), g.localBox.center().y(), g.localBox.max().z()))
                           .z();
    QCOMPARE(g.worldOffset(), top);
    QVERIFY(top > 0.05);
    QVERIFY_THROWS_EXCEPTION(adarpg::Error, o.partGeometry("body"));
  }

  void everyEmbeddedObjectBuildsForManySeeds() {
    for (const std::string& task : adarpg::sim::simulatedTasks()) {
      const std::string file = embeddedObjectFile(task);
      QVERIFY2(!file.empty(), task.c_str());
      for (std::uint64_t seed = 0; seed < 25; ++seed) {
        World world;
        DeclaredObject o(world, file, task, seed);
        QVERIFY(!o.judge().success); // every object starts closed
      }
    }
  }
};

QTEST_GUILESS_MAIN(TestObjectFiles)
#include "test_object_files.moc"
