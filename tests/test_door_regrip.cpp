// A drop-down door pulled open by a bar handle near its top, on an object the test builds: as
// the door swings down it turns the hand with it, until the wrist has no turn left. The hand
// then grips the handle afresh, turned back about it, and pulls on.
#include "tests/BoxObjects.h"

#include <QtTest>

#include <algorithm>

using namespace adarpg;
using namespace adarpg::test;

class TestDoorRegrip : public QObject {
  Q_OBJECT private Q_SLOTS : void aDoorPulledPastTheWristsTurnIsGrippedAfreshAndOpened() {
    // A 60 cm tall body; a 36 cm door hinged across its front 24 cm up, opening down to 1.4 rad;
    // a 30 cm bar of 12 mm 2 cm in front of the door, 33 cm above the hinge.
    SmallPart oven{{0.2, 0.5, 0.6},
                   {0.02, 0.45, 0.36},
                   "0.1 0 0.3",
                   "-0.01 0 0.18",
                   "0 -1 0",
                   1.4,
                   "open the oven door",
                   "handle",
                   "-x",
                   0.7};
    oven.type = "revolute";
    oven.pivot = "-0.01 0 0.24";
    oven.handle = {0.012, 0.3, 0.012};
    oven.handleAt = "-0.05 0 0.33";
    const EpisodeRecord r = runSmallPart(oven);
    QVERIFY2(!r.skillEvents.empty(), qPrintable(calls(r)));
    QCOMPARE(r.skillEvents.front().call.name, std::string("grasp_part"));
    // The door opens past 0.7 rad, and a pull that gripped the handle afresh moved it on.
    QVERIFY2(r.success(), qPrintable(calls(r)));
    QVERIFY2(std::any_of(r.skillEvents.begin(), r.skillEvents.end(),
                         [](const SkillEvent& e) {
                           return e.call.name == "pull_part" && e.result &&
                                  e.note.find("gripped the handle afresh") != std::string::npos &&
                                  e.note.find("lost it") == std::string::npos;
                         }),
             qPrintable(calls(r)));
  }
};

QTEST_GUILESS_MAIN(TestDoorRegrip)
#include "test_door_regrip.moc"
