// Small parts pressed on objects the tests build (URDF, box meshes, sidecar): a button standing
// a millimetre and a half proud of a panel, pressed by a touch that must stop on its face, not
// short of a point inside it; a rocker switch, pressed on its raised end.
#include "tests/OracleEpisode.h"
#include "tests/UrdfFixtures.h"

#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <array>

using namespace adarpg;
using namespace adarpg::test;

namespace {

/// A fixed body and a part on a prismatic joint (z up, metres): box sizes, where each box's
/// centre lies, the joint's axis and travel, and what the sidecar says. A revolute part turns
/// about `axis` through `pivot` (its box centred there), from `start` within [lower, travel].
struct SmallPart {
  std::array<double, 3> body, part;
  std::string bodyAt, partAt, axis;
  double travel = 0;
  std::string instruction, kind, surface;
  double threshold = 0;
  std::string type = "prismatic", pivot = "0 0 0";
  double lower = 0, start = 0;
};

std::string link(const std::string& name, const std::string& mesh, const std::string& xyz) {
  const std::string geometry = "<origin xyz=\"" + xyz + "\"/><geometry><mesh filename=\"" + mesh + "\"/></geometry>";
  return " <link name=\"" + name + "\">\n  <visual>" + geometry + "</visual>\n  <collision>" + geometry +
         "</collision>\n </link>\n";
}

/// The general policy's episode on the object, with the oracle grounder (a stand-in for the
/// real grounder: the part's mask from the simulator's labels) and uniform scores.
EpisodeRecord run(const SmallPart& o) {
  QTemporaryDir tmp;
  const QDir dir(tmp.path());
  write(dir.filePath("body.obj"), boxObj(o.body[0], o.body[1], o.body[2]));
  write(dir.filePath("part.obj"), boxObj(o.part[0], o.part[1], o.part[2]));
  write(dir.filePath("mobility.urdf"),
        "<?xml version=\"1.0\"?>\n<robot name=\"small_part\">\n <link name=\"base\"/>\n" +
            link("link_0", "body.obj", o.bodyAt) + link("link_1", "part.obj", o.partAt) +
            " <joint name=\"fixed\" type=\"fixed\"><parent link=\"base\"/><child link=\"link_0\"/></joint>\n"
            " <joint name=\"joint_0\" type=\"" +
            o.type + "\"><origin xyz=\"" + o.pivot + "\"/><axis xyz=\"" + o.axis +
            "\"/><parent link=\"link_0\"/><child link=\"link_1\"/><limit lower=\"" + std::to_string(o.lower) +
            "\" upper=\"" + std::to_string(o.travel) + "\"/></joint>\n</robot>\n");
  const std::string threshold = std::to_string(o.threshold);
  write(dir.filePath("adarpg.json"), R"J({"task": "small_part", "instruction": ")J" + o.instruction +
                                         R"J(", "urdf": "mobility.urdf", "pose": {"xyz": [0.6, 0, 0]},
  "start": {"joint_0": )J" + std::to_string(o.start) +
                                         R"J(},
  "parts": [{"link": "link_1", "kind": ")J" +
                                         o.kind + R"J(", "surface": ")J" + o.surface + R"J("}],
  "success": {"when": "joint_0 > )J" + threshold +
                                         R"J(", "value": "joint_0", "threshold": )J" + threshold +
                                         R"J(, "quantity": "travel (m)"}})J");
  return testing::runNoAffordance("small_part", 0, dir.filePath("adarpg.json").toStdString(), std::nullopt);
}

QString calls(const EpisodeRecord& r) {
  QString out = QString::fromStdString(r.error);
  for (const auto& e : r.skillEvents)
    out += QString("\n  %1: %2 (%3)")
               .arg(QString::fromStdString(e.call.name), e.result ? "ok" : "failed", QString::fromStdString(e.note));
  return out;
}

} // namespace

class TestSmallParts : public QObject {
  Q_OBJECT private Q_SLOTS : void aTouchStopsOnAButtonAMillimetreProudAndPressesIt() {
    // A 14 cm panel; an 11 mm button standing 1.5 mm above its top, pressed 8 mm down at most.
    // clang-format off
    const EpisodeRecord r = run({{0.06, 0.14, 0.12}, {0.011, 0.011, 0.0015}, "0 0 0.06", "0 0 0.12075", "0 0 -1",
                                 0.008, "press the button on the panel", "button", "+z", 0.0008});
    // clang-format on
    QVERIFY2(!r.skillEvents.empty(), qPrintable(calls(r)));
    const SkillEvent& touch = r.skillEvents.front();
    QCOMPARE(touch.call.name, std::string("touch_part"));
    // The closed fingers' ends meet the button's face: the touch says so.
    QVERIFY2(touch.result, qPrintable(calls(r)));
    QVERIFY2(r.success(), qPrintable(calls(r)));
  }

  void aRockerSwitchIsPressedOnItsRaisedEnd() {
    // A 6 cm rocker on a pivot across its middle, 1.6 cm above the panel, resting tilted 0.25 rad
    // with one end raised 7 mm; pressed near the pivot it stops level, pressed on the raised end
    // it turns on past 0.15 rad.
    SmallPart rocker{{0.06, 0.14, 0.12},
                     {0.02, 0.06, 0.008},
                     "0 0 0.06",
                     "0 0 0",
                     "1 0 0",
                     0.25,
                     "press the rocker switch",
                     "switch",
                     "+z",
                     0.15};
    rocker.type = "revolute";
    rocker.pivot = "0 0 0.136";
    rocker.lower = -0.25;
    rocker.start = -0.25;
    const EpisodeRecord r = run(rocker);
    QVERIFY2(!r.skillEvents.empty(), qPrintable(calls(r)));
    QCOMPARE(r.skillEvents.front().call.name, std::string("touch_part"));
    QVERIFY2(r.success(), qPrintable(calls(r)));
    QVERIFY2(std::any_of(r.skillEvents.begin(), r.skillEvents.end(),
                         [](const SkillEvent& e) { return e.note.find("raised end") != std::string::npos; }),
             qPrintable(calls(r)));
  }
};

QTEST_GUILESS_MAIN(TestSmallParts)
#include "test_small_parts.moc"
