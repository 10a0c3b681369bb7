// Objects that are none of the nine tasks: the offline reasoner describes a declared part and
// writes the general policy (labelled "general", the nine keep "task:<name>"), the general
// policy opens small stand-ins of every kind of hidden mechanism the simulator models from
// the skills' feedback alone, and the oracle grounds declared parts only, never a fixture.
#include "core/common/Error.h"
#include "core/perception/OraclePerception.h"
#include "core/policy/PolicyRunner.h"
#include "core/reasoning/OfflineReasoner.h"

#include <QtTest>

#include <memory>
#include <random>

using namespace adarpg;

namespace {

bool mentions(const std::string& text, const std::string& word) { return text.find(word) != std::string::npos; }

/// An object with a target part (a handle, lid, button...) and maybe a release part. The
/// default part (grasp_part()) is the target.
class StandIn : public SkillHandler {
public:
  enum Open { Pull, MovePositive, MoveNegative, Push, Press, Unscrew, Swing };
  std::string target = "handle", release; // the words the policy names them by
  Open open = Pull;
  int turnRange = 0;     ///< turns of the target before it opens (0: no turn needed); a lever's stop each way
  bool clockwise = true; ///< the way the target (or the release lever) turns
  bool releaseIsButton = true;
  int releaseTurns = 3;        ///< turns of a release lever to unlock
  int reach = 0;               ///< steps one grasp can move the part before the hand cannot follow (0: any)
  int wristTurns = 0;          ///< turns one grasp can make before the wrist runs out (0: any)
  bool freeBothWays = false;   ///< the target turns the other way too, undoing its turns (a cap on a free thread)
  bool firstGraspOnly = false; ///< a grasp of the target afresh closes on nothing (only the first found its knob)
  int needed = 4;              ///< steps that open it
  bool locked = false;
  bool letGoMoved = false; ///< the part was let go after it had moved
  int turned = 0, leverTurned = 0, moved = 0, calls = 0, sinceGrasp = 0, turnsSinceGrasp = 0, targetGrasps = 0;
  std::string held, touched, lines;

  bool invoke(const SkillCall& c) override {
    ++calls;
    const std::string part = c.part.empty() ? target : c.part;
    if (c.name == "grasp_part") {
      // The hand's approach knocks a lever turned out of the middle one step back (a faucet's
      // lever was left at 0.23 rad of the 1.53 it had been turned after three grasps more).
      if (open == Swing && mentions(part, target) && turned != 0) turned += turned > 0 ? -1 : 1;
      touched.clear();
      held.clear();
      if (firstGraspOnly && mentions(part, target) && targetGrasps++ > 0) return false;
      held = part;
      sinceGrasp = turnsSinceGrasp = 0;
      return true;
    }
    if (c.name == "touch_part") {
      held.clear();
      touched = part;
      return true;
    }
    if (c.name == "release_part") {
      letGoMoved = letGoMoved || (moved > 0 && mentions(held, target));
      held.clear();
      touched.clear();
      return true;
    }
    const bool onTarget = mentions(held, target) || mentions(touched, target);
    const bool onRelease = !release.empty() && (mentions(held, release) || mentions(touched, release));
    if (c.name == "push_part" && onRelease && releaseIsButton && !touched.empty()) return !(locked = false);
    if (c.name == "rotate_part" && onRelease && !releaseIsButton && !held.empty()) {
      if (c.flag != clockwise || leverTurned >= releaseTurns) return false;
      if (++leverTurned >= releaseTurns) locked = false;
      return true;
    }
    if (!onTarget) return false;
    if (open == Press) {
      if (c.name == "push_part" && !touched.empty() && !locked) return ++moved > 0;
      return false;
    }
    if (held.empty()) return false;
    if (c.name == "rotate_part" && open == Swing) { // a lever: either way, to its stop each side
      const int next = turned + (c.flag ? 1 : -1);
      if (std::abs(next) > turnRange || (wristTurns > 0 && turnsSinceGrasp >= wristTurns)) return false;
      turned = next;
      ++turnsSinceGrasp;
      return true;
    }
    if (c.name == "rotate_part") {
      if (wristTurns > 0 && turnsSinceGrasp >= wristTurns) return false;
      if (c.flag != clockwise && !freeBothWays) return false;
      if (c.flag == clockwise && turned >= turnRange && open != Unscrew) return false;
      turned += c.flag == clockwise ? 1 : -1;
      ++turnsSinceGrasp;
      return true;
    }
    const bool matches = (c.name == "pull_part" && open == Pull) || (c.name == "push_part" && open == Push) ||
                         (c.name == "move_part" && c.flag && open == MovePositive) ||
                         (c.name == "move_part" && !c.flag && open == MoveNegative);
    if (!matches || locked || turned < turnRange || (reach > 0 && sinceGrasp >= reach)) return false;
    ++moved;
    ++sinceGrasp;
    return true;
  }
  void log(const std::string& m, int) override { lines += m + "\n"; }
  bool opened() const {
    if (open == Swing) return std::abs(turned) >= needed; // where it was left, not how far it went
    return open == Unscrew ? turned >= turnRange : moved >= (open == Press ? 1 : needed);
  }
};

Frame labelledFrame() {
  // Three links side by side: the table (a fixture), a drawer handle and a button.
  Frame f;
  f.width = 30;
  f.height = 10;
  f.rgb.assign(std::size_t(f.width * f.height * 3), 0);
  f.linkIds.assign(std::size_t(f.width * f.height), 0);
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) f.linkIds[std::size_t(v * f.width + u)] = u / 10;
  f.labels = {{0, "table/top"}, {1, "cabinet/link_2"}, {2, "cabinet/link_5"}};
  return f;
}

} // namespace

class TestNovelObjects : public QObject {
  Q_OBJECT
  PolicyRunner runner_;
  const std::vector<DeclaredPart> cabinet_ = {{"link_2", "handle", "drawer handle", {"top drawer"}, {}},
                                              {"link_5", "button", "release button", {}, {}}};

private Q_SLOTS:
  void describesTheDeclaredPartTheInstructionNames() {
    OfflineReasoner r;
    r.setScene("cabinet", cabinet_);
    const PartDescription d = r.describePart(Frame{}, "press the release button");
    QCOMPARE(d.partName, std::string("release button"));
    QVERIFY(d.text.find("release button") < d.text.find("drawer handle"));
    const PartDescription top = r.describePart(Frame{}, "open the top drawer");
    QCOMPARE(top.partName, std::string("drawer handle"));
    // Named by none: the first declared part.
    QCOMPARE(r.describePart(Frame{}, "open it").partName, std::string("drawer handle"));
  }

  void describesThePartByTheInstructionsWordsAndItsAliases() {
    OfflineReasoner r;
    r.setScene("cabinet", {{"link_2", "handle", "drawer", {"top drawer", "top right drawer"}, {}},
                           {"link_3", "handle", "drawer", {"top left drawer"}, {}},
                           {"link_0", "handle", "door", {}, {}}});
    const PartDescription d = r.describePart(Frame{}, "open the top drawer");
    QCOMPARE(d.partName, std::string("drawer"));
    QVERIFY2(mentions(d.text, "The functional part is the top drawer, also called the top right drawer, a handle,"),
             d.text.c_str());
    QVERIFY2(!mentions(d.text, "top left"), d.text.c_str()); // another part's words are not this one's
    // Words that do not hold its name are listed as aliases, the name kept.
    r.setScene("cabinet", cabinet_);
    const std::string top = r.describePart(Frame{}, "open the top drawer").text;
    QVERIFY2(mentions(top, "the drawer handle, also called the top drawer, a handle,"), top.c_str());
  }

  void writesTheGeneralPolicyForANovelObject() {
    OfflineReasoner r;
    r.setScene("cabinet", cabinet_);
    // A noun of the nine in the instruction does not pick that task's policy: the object does.
    const std::string instruction = "open the cabinet door";
    const PolicyCode code = r.writePolicy(instruction, r.describePart(Frame{}, instruction));
    QCOMPARE(code.policy, std::string("general"));
    QVERIFY(mentions(code.code, "KIND = \"handle\""));
    QVERIFY(mentions(code.code, "\"the release button\", \"button\""));
    const auto issues = runner_.check(code.code);
    for (const auto& i : issues) qWarning("line %d: %s", i.line, i.message.c_str());
    QVERIFY(issues.empty());
  }

  // The general policy is told whether the turn itself is what the instruction asks for.
  void theGoalIsTheTurnWhenTheInstructionAsksForNothingElse() {
    for (const char* turn : {"turn the faucet lever to one side", "Rotate the dial.", "twist the knob"})
      QCOMPARE(OfflineReasoner::goalOf(turn), std::string("turn"));
    for (const char* open : {"open the lid", "turn the handle and pull the door open", "unscrew the cap",
                             "press the button", "turnover the box"})
      QCOMPARE(OfflineReasoner::goalOf(open), std::string("open"));
    OfflineReasoner r;
    r.setScene("faucet", {{"link_0", "handle", "faucet lever", {}, {}}});
    const std::string instruction = "turn the faucet lever to one side";
    QVERIFY(mentions(r.writePolicy(instruction, r.describePart(Frame{}, instruction)).code, "GOAL = \"turn\""));
  }

  void theNineTasksKeepTheirPolicies() {
    OfflineReasoner r;
    r.setScene("microwave", cabinet_);
    const PolicyCode code = r.writePolicy("open the cabinet door", r.describePart(Frame{}, "open the cabinet door"));
    QCOMPARE(code.policy, std::string("task:microwave"));
    OfflineReasoner none; // no scene: the instruction's noun, as before
    QCOMPARE(none.writePolicy("open the door", {}).policy, std::string("task:door"));
  }

  void refusesAnObjectWithoutDeclaredParts() {
    OfflineReasoner r;
    r.setScene("kettle", {});
    QVERIFY_THROWS_EXCEPTION(Error, r.describePart(Frame{}, "open the kettle"));
    QVERIFY_THROWS_EXCEPTION(Error, r.writePolicy("open the kettle", {}));
  }

  void generalPolicyOpensEveryKindOfMechanism_data() {
    QTest::addColumn<int>("family");
    QTest::newRow("plain pull (drawer)") << 0;
    QTest::newRow("slide") << 1;
    QTest::newRow("push") << 2;
    QTest::newRow("turn then pull, unknown way and extent") << 3;
    QTest::newRow("lid turned then lifted") << 4;
    QTest::newRow("lock released by a button") << 5;
    QTest::newRow("lock released by a lever") << 6;
    QTest::newRow("a button to press") << 7;
    QTest::newRow("a door whose arc leaves the hand's reach") << 8;
    QTest::newRow("a cap unscrewed further than one grasp turns") << 9;
    QTest::newRow("a lever turned to one side, the turn asked for") << 10;
    QTest::newRow("a lid lifted straight off, lost once let go") << 11;
  }
  void generalPolicyOpensEveryKindOfMechanism() {
    QFETCH(int, family);
    std::mt19937 rng(7);
    const auto coin = [&] { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; };
    const auto between = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
    int opened = 0, worst = 0;
    const int trials = 10;
    for (int trial = 0; trial < trials; ++trial) {
      StandIn m;
      std::vector<DeclaredPart> parts = {{"link_1", "handle", "", {}, {}}};
      std::string instruction = "operate it";
      m.clockwise = coin();
      switch (family) {
      case 1: m.open = coin() ? StandIn::MovePositive : StandIn::MoveNegative; break;
      case 2: m.open = StandIn::Push; break;
      case 3: m.turnRange = between(1, 5); break;
      case 4:
        parts = {{"link_1", "lid", "", {}, {}}};
        m.target = "lid";
        m.turnRange = between(2, 6);
        break;
      case 5:
        parts.push_back({"link_2", "button", "", {}, {}});
        m.release = "button";
        m.locked = true;
        break;
      case 6:
        parts.push_back({"link_2", "knob", "", {}, {}});
        m.release = "knob";
        m.releaseIsButton = false;
        m.releaseTurns = between(1, 5);
        m.locked = true;
        break;
      case 7:
        parts = {{"link_1", "button", "", {}, {}}};
        m.target = "button";
        m.open = StandIn::Press;
        break;
      case 8: // each grasp swings it 3 steps: opened by grasping afresh
        m.reach = 3;
        m.needed = 8;
        break;
      case 9: // a right-hand thread, free either way: the wrist turns 5 steps a grasp
        parts = {{"link_1", "cap", "", {}, {}}};
        m.target = "cap";
        m.open = StandIn::Unscrew;
        m.clockwise = false;
        m.freeBothWays = true;
        m.turnRange = between(7, 12);
        m.wristTurns = 5;
        break;
      case 10: // a faucet's lever: free either way to its stops, the wrist turning 2 steps a grasp
        parts = {{"link_1", "handle", "lever", {}, {}}};
        m.target = "lever";
        m.open = StandIn::Swing;
        m.turnRange = between(2, 4);
        m.needed = 2;
        m.wristTurns = coin() ? 2 : 0;
        instruction = "turn the lever to one side";
        break;
      case 11: // a pot's lid: no turn, and a grasp afresh misses its knob (a stock pot's was never lifted)
        parts = {{"link_1", "lid", "", {}, {}}};
        m.target = "lid";
        m.firstGraspOnly = true;
        break;
      default: break;
      }
      OfflineReasoner r;
      r.setScene("novel_object", parts);
      const std::string code = r.writePolicy(instruction, r.describePart(Frame{}, instruction)).code;
      PolicyLimits l;
      l.seed = std::uint64_t(trial);
      l.wallSeconds = 60;
      const PolicyResult res = runner_.run(code, m, l);
      QVERIFY2(res.ok(), res.summary().c_str());
      if (family == 4 || family == 11) QVERIFY(!m.letGoMoved); // a lift let go would fall back
      worst = std::max(worst, res.skillCalls);
      if (m.opened())
        ++opened;
      else
        qWarning("trial %d did not open:\n%s", trial, m.lines.c_str());
    }
    qInfo("%d/%d opened, at most %d skill calls", opened, trials, worst);
    QCOMPARE(opened, trials);
    QVERIFY(worst <= 130);
    // A turn asked for is done once the part stops: no pulls, pushes and fresh grasps after it,
    // each of which could knock it back (at most 101 calls when the policy went on to open it).
    if (family == 10) QVERIFY2(worst <= 20, qPrintable(QString::number(worst)));
  }

  void oracleGroundsDeclaredPartsOnly() {
    const Frame f = labelledFrame();
    OracleGrounder g;
    g.setDeclaredParts(cabinet_);
    // "top" names the table's link, but the table is a fixture: the drawer's alias wins.
    auto boxes = g.ground(f, "the handle of the top drawer");
    QCOMPARE(int(boxes.size()), 1);
    QCOMPARE(boxes[0].phrase, std::string("link_2"));
    QCOMPARE(int(boxes[0].x0), 10);
    QCOMPARE(int(boxes[0].x1), 20);
    boxes = g.ground(f, "the button");
    QCOMPARE(int(boxes.size()), 1);
    QCOMPARE(boxes[0].phrase, std::string("link_5"));
    QVERIFY(g.ground(f, "the top of the table").empty());
    const Mask m = OracleSegmenter().segment(f, g.ground(f, "the release button").front());
    QCOMPARE(int(m.count()), 100);
    QCOMPARE(int(m.data[std::size_t(25)]), 1);
  }
};

QTEST_GUILESS_MAIN(TestNovelObjects)
#include "test_novel_objects.moc"
