// Small parts pressed on objects the tests build (URDF, box meshes, sidecar): a button standing
// a millimetre and a half proud of a panel, pressed by a touch that must stop on its face, not
// short of a point inside it; a rocker switch, pressed on its raised end.
#include "tests/BoxObjects.h"

#include <QtTest>

#include <algorithm>
#include <array>

using namespace adarpg;
using namespace adarpg::test;

class TestSmallParts : public QObject {
  Q_OBJECT private Q_SLOTS : void aTouchStopsOnAButtonAMillimetreProudAndPressesIt() {
    // A 14 cm panel; an 11 mm button standing 1.5 mm above its top, pressed 8 mm down at most.
    // clang-format off
    const EpisodeRecord r = runSmallPart({{0.06, 0.14, 0.12}, {0.011, 0.011, 0.0015}, "0 0 0.06", "0 0 0.12075", "0 0 -1",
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
    const EpisodeRecord r = runSmallPart(rocker);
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
