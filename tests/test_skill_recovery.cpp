// How grasp_part recovers from an approach that went wrong, against a scripted arm: the arm
// left hiding the part is moved clear before the part is looked for again, a grasp whose last
// approach stops well short of the part tries the part's next face, and a hand turned a long way
// since it took hold unwinds its wrist on the next grasp of a round part.
#include "core/common/Error.h"
#include "core/skills/PrimitiveSkills.h"

#include <QtTest>
#include <functional>

using namespace adarpg;

namespace {

/// An arm that goes where it is told unless `blocker` stops it short: it returns the point the
/// hand stops at for a motion from `from` to `to`, or nothing when the motion is free.
class ScriptedArm : public Arm {
public:
  std::function<std::optional<Eigen::Vector3d>(const Eigen::Vector3d& from, const Eigen::Vector3d& to)> blocker;
  Pose hand;
  Pose clear; ///< the start posture's hand pose
  bool closed = false, holds = false;
  int clears = 0;
  std::function<bool(const Pose&)> holdsAt;      ///< whether closing the gripper here takes hold
  std::function<Pose(const Pose&, double)> roll; ///< roomiestRoll(), when set
  std::function<bool(const Pose&)> reaches;      ///< whether a target can be held at all, when set
  mutable int rolls = 0;

  std::string name() const override { return "scripted"; }
  Pose endEffector() const override { return hand; }
  MotionResult moveTo(const Pose& target, double) override {
    MotionResult r;
    if (reaches && !reaches(target)) {
      r.note = "out of reach";
      return r;
    }
    const auto stop = blocker ? blocker(hand.position, target.position) : std::nullopt;
    hand.orientation = target.orientation;
    hand.position = stop ? *stop : target.position;
    r.reached = !stop;
    if (stop) r.note = "blocked";
    return r;
  }
  MotionResult moveClear(double) override {
    ++clears;
    hand = clear;
    MotionResult r;
    r.reached = true;
    return r;
  }
  void setGripper(bool c) override {
    closed = c;
    holds = c && holdsAt && holdsAt(hand);
  }
  Pose roomiestRoll(const Pose& target, double symmetry) const override {
    ++rolls;
    return roll ? roll(target, symmetry) : target;
  }
  bool holding() const override { return holds; }
  void holdHere() override {}
};

/// A bar handle 10 cm long along y at `centre`: its front (normals -x) and its top (normals +z),
/// the top with more points, so the grasp from above comes first.
LocatedPart barHandle(const Eigen::Vector3d& centre) {
  LocatedPart p;
  p.text = "the handle";
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 6; ++j) {
      const double y = -0.05 + 0.1 * i / 20.0, t = -0.01 + 0.02 * j / 6.0;
      p.cloud.points.push_back((centre + Eigen::Vector3d(t, y, 0.01)).cast<float>()); // top
      p.cloud.normals.emplace_back(0.f, 0.f, 1.f);
      if (j % 2 == 0) {
        p.cloud.points.push_back((centre + Eigen::Vector3d(-0.01, y, t)).cast<float>()); // front
        p.cloud.normals.emplace_back(-1.f, 0.f, 0.f);
      }
    }
  p.scores.assign(p.cloud.size(), 1.0f);
  return p;
}

Pose lookingDown(const Eigen::Vector3d& at) {
  Pose p;
  p.position = at;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  return p;
}

/// An upright bar 10 cm tall and 12 mm wide facing the arm (normals -x) at `centre`.
LocatedPart uprightBar(const Eigen::Vector3d& centre) {
  LocatedPart p;
  p.text = "the handle";
  for (int i = -3; i <= 3; ++i)
    for (int j = -25; j <= 25; ++j) {
      p.cloud.points.push_back((centre + Eigen::Vector3d(0, 0.002 * i, 0.002 * j)).cast<float>());
      p.cloud.normals.emplace_back(-1.f, 0.f, 0.f);
    }
  p.scores.assign(p.cloud.size(), 1.0f);
  return p;
}

/// A round knob 25 mm in radius facing the arm (normals -x) at `centre`.
LocatedPart roundKnob(const Eigen::Vector3d& centre) {
  LocatedPart p;
  p.text = "the knob";
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j) {
      const double y = 0.0025 * i, z = 0.0025 * j;
      if (y * y + z * z > 0.025 * 0.025) continue;
      p.cloud.points.push_back((centre + Eigen::Vector3d(0, y, z)).cast<float>());
      p.cloud.normals.emplace_back(-1.f, 0.f, 0.f);
    }
  p.scores.assign(p.cloud.size(), 1.0f);
  return p;
}

Pose facingForward(const Eigen::Vector3d& at) {
  Pose p;
  p.position = at;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  return p;
}

double turnBetween(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(a.orientation * b.orientation.conjugate()).angle();
}

const Eigen::Vector3d kHandle(0.6, 0.0, 0.6);

} // namespace

class TestSkillRecovery : public QObject {
  Q_OBJECT
private Q_SLOTS:
  // A shelf 4 cm above the handle stops every approach from above 9 cm out: the grasp backs out
  // and comes in from the front instead of closing on nothing.
  void anApproachStoppedShortTriesTheNextFace() {
    ScriptedArm arm;
    arm.hand = arm.clear = lookingDown({0.4, 0.0, 0.8});
    arm.blocker = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to) -> std::optional<Eigen::Vector3d> {
      if (from.z() > kHandle.z() + 0.04 && to.z() < kHandle.z() + 0.04 && std::abs(to.x() - kHandle.x()) < 0.03)
        return Eigen::Vector3d(to.x(), to.y(), kHandle.z() + 0.09);
      return std::nullopt;
    };
    arm.holdsAt = [](const Pose& p) { return (p.position - kHandle).norm() < 0.02; };
    PrimitiveSkills skills(arm, [](const std::string&) { return barHandle(kHandle); });
    QVERIFY(skills.invoke({"grasp_part", "the handle", true, 1}));
    const SkillEvent& e = skills.events().back();
    QVERIFY2(e.grasp && e.grasp->normal.x() < -0.9, e.note.c_str()); // from the front
    QVERIFY2(e.note.find("normal 2") != std::string::npos && e.note.find("before the grasp") != std::string::npos,
             e.note.c_str());
    QCOMPARE(arm.clears, 0);
  }

  // A knob turned a long way is grasped again with the wrist unwound: the arm's roll of the
  // grasp is taken once the hand has turned more than a sixth of a turn since it took hold,
  // not on the first grasp; where the unwound pre-grasp is blocked, the grasp as held follows.
  // An upright handle low on a door that the arm cannot hold with a level hand: the grasp comes
  // at it tilted 20 degrees down along the bar, the fingers still across it.
  void aBarNotReachedStraightIsApproachedTilted() {
    ScriptedArm arm;
    arm.hand = arm.clear = facingForward({0.4, 0.0, 0.6});
    arm.reaches = [](const Pose& p) { return std::abs(p.axis(2).z()) > 0.2; };
    arm.holdsAt = [](const Pose& p) { return (p.position - kHandle).norm() < 0.02; };
    PrimitiveSkills skills(arm, [](const std::string&) { return uprightBar(kHandle); });
    QVERIFY(skills.invoke({"grasp_part", "the handle", true, 1}));
    const SkillEvent& e = skills.events().back();
    QVERIFY(e.grasp);
    QVERIFY2(std::abs(e.grasp->pose.axis(2).z() + std::sin(20 * M_PI / 180)) < 1e-6, e.note.c_str());
    QVERIFY(std::abs(e.grasp->pose.axis(1).z()) < 1e-6); // closing across the bar
    QVERIFY2(e.note.find("tilted 20 deg down along the part after: out of reach") != std::string::npos, e.note.c_str());
    // A hand that reaches nothing tilted either: no grasp, every attempt named.
    arm.hand = facingForward({0.4, 0.0, 0.6});
    arm.reaches = [](const Pose&) { return false; };
    QVERIFY(!skills.invoke({"grasp_part", "the handle", true, 2}));
    QVERIFY2(skills.events().back().note.find("tilted 20 deg up along the part: out of reach") != std::string::npos,
             skills.events().back().note.c_str());
  }

  void aGraspAfterALongTurnUnwindsTheWrist() {
    const Eigen::Vector3d knob(0.6, 0.0, 0.6);
    ScriptedArm arm;
    arm.hand = arm.clear = facingForward({0.45, 0.0, 0.6});
    arm.holdsAt = [&](const Pose& p) { return (p.position - knob).norm() < 0.03; };
    const double unwound = -1.2;
    arm.roll = [&](const Pose& t, double) {
      Pose p = t;
      p.orientation = t.orientation * Eigen::AngleAxisd(unwound, Eigen::Vector3d::UnitZ());
      return p;
    };
    PrimitiveSkills skills(arm, [&](const std::string&) { return roundKnob(knob); });
    QVERIFY2(skills.invoke({"grasp_part", "the knob", true, 1}), skills.events().back().note.c_str());
    QCOMPARE(arm.rolls, 0);
    const Pose held = arm.hand;

    // Turned 90 degrees about the approach axis (two turns of the dial), let go, grasped again.
    arm.hand.orientation = held.orientation * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    QVERIFY2(skills.invoke({"grasp_part", "the knob", true, 2}), skills.events().back().note.c_str());
    QCOMPARE(arm.rolls, 1);
    QVERIFY2(skills.events().back().note.find("with the wrist unwound") != std::string::npos,
             skills.events().back().note.c_str());
    QVERIFY(turnBetween(arm.hand, held) < M_PI / 2 - 1.0); // unwound by 1.2 rad of the 1.57

    // The same, with every unwound pre-grasp blocked: the grasp as held.
    arm.hand.orientation = arm.hand.orientation * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
    const Pose turned = arm.hand;
    bool blocked = false;
    arm.blocker = [&](const Eigen::Vector3d& from, const Eigen::Vector3d&) -> std::optional<Eigen::Vector3d> {
      if (arm.rolls < 2 || blocked) return std::nullopt;
      blocked = true; // the first motion after the roll: the unwound pre-grasp
      return from;
    };
    QVERIFY2(skills.invoke({"grasp_part", "the knob", true, 3}), skills.events().back().note.c_str());
    QVERIFY2(skills.events().back().note.find("after: with the wrist unwound: blocked") != std::string::npos,
             skills.events().back().note.c_str());
    QVERIFY(turnBetween(arm.hand, turned) < 1e-6);
  }

  // A hold that moved nothing, though pulled, came from the wrong face: the next grasp of the
  // part comes along its other face first. A touch (a lock's button pressed) forgets that.
  void aFaceThatHeldButMovedNothingIsTriedLast() {
    ScriptedArm arm;
    arm.hand = arm.clear = lookingDown({0.4, 0.0, 0.8});
    arm.holdsAt = [](const Pose& p) { return (p.position - kHandle).norm() < 0.02; };
    arm.blocker = [&](const Eigen::Vector3d& from, const Eigen::Vector3d&) -> std::optional<Eigen::Vector3d> {
      if (arm.holds) return from; // held, the part moves no way
      return std::nullopt;
    };
    PrimitiveSkills skills(arm, [](const std::string&) { return barHandle(kHandle); });
    const auto graspFrom = [&](int line) {
      const bool held = skills.invoke({"grasp_part", "", false, line});
      const SkillEvent& e = skills.events().back();
      return held && e.grasp ? e.grasp->normal : Eigen::Vector3d::Zero();
    };
    QVERIFY(graspFrom(1).z() > 0.9); // from above, the most supported face
    QVERIFY(!skills.invoke({"rotate_part", "", true, 2}));
    QVERIFY(skills.invoke({"release_part", "", false, 3}));
    QVERIFY(graspFrom(4).z() > 0.9); // turned in vain, never pulled: the same face again
    QVERIFY(!skills.invoke({"pull_part", "", false, 5}));
    QVERIFY(skills.invoke({"release_part", "", false, 6}));
    QVERIFY(graspFrom(7).x() < -0.9); // pulled in vain: now from the front
    QVERIFY(!skills.invoke({"pull_part", "", false, 8}));
    QVERIFY(skills.invoke({"release_part", "", false, 9}));
    QVERIFY(skills.invoke({"touch_part", "", false, 10}));
    QVERIFY(graspFrom(11).z() > 0.9); // after a press, from above again

    // Fingers that closed on nothing from above try the front first at the next grasp.
    ScriptedArm front;
    front.hand = front.clear = lookingDown({0.4, 0.0, 0.8});
    front.holdsAt = [](const Pose& p) { return p.axis(2).x() > 0.9 && (p.position - kHandle).norm() < 0.02; };
    PrimitiveSkills again(front, [](const std::string&) { return barHandle(kHandle); });
    QVERIFY(!again.invoke({"grasp_part", "", false, 1}));
    QVERIFY(again.events().back().note.find("closed on nothing") != std::string::npos);
    QVERIFY2(again.invoke({"grasp_part", "", false, 2}), again.events().back().note.c_str());
    QVERIFY(again.events().back().grasp->normal.x() < -0.9);
  }

  // A door grasped at the middle of its flat face closes on nothing; the next grasp goes for its
  // bar handle, the one thing standing proud of the face, and holds.
  void fingersThatClosedOnAFlatFaceGoNextForWhatStandsProud() {
    const Eigen::Vector3d bar(0.57, 0.0, 0.72); // 3 cm proud of the door's face at x = 0.6
    const auto door = [&](const std::string&) {
      LocatedPart p;
      p.text = "the door";
      for (int i = -15; i <= 15; ++i)
        for (int j = -15; j <= 15; ++j) {
          p.cloud.points.emplace_back(0.6f, float(0.01 * i), float(0.6 + 0.01 * j));
          p.cloud.normals.emplace_back(-1.f, 0.f, 0.f);
        }
      for (int i = -10; i <= 10; ++i)
        for (int j = -1; j <= 1; ++j) {
          p.cloud.points.push_back((bar + Eigen::Vector3d(0, 0.01 * i, 0.005 * j)).cast<float>());
          p.cloud.normals.emplace_back(-1.f, 0.f, 0.f);
        }
      p.scores.assign(p.cloud.size(), 1.0f);
      return p;
    };
    ScriptedArm arm;
    arm.hand = arm.clear = facingForward({0.4, 0.0, 0.6});
    arm.holdsAt = [&](const Pose& p) { return std::abs(p.position.z() - bar.z()) < 0.01 && p.position.x() < 0.6; };
    PrimitiveSkills skills(arm, door);
    QVERIFY(!skills.invoke({"grasp_part", "", false, 1}));
    const SkillEvent& first = skills.events().back();
    QVERIFY2(first.note.find("closed on nothing") != std::string::npos, first.note.c_str());
    QVERIFY(first.grasp && first.grasp->point.z() < 0.65); // the middle of the face
    QVERIFY2(skills.invoke({"grasp_part", "", false, 2}), skills.events().back().note.c_str());
    const SkillEvent& second = skills.events().back();
    QVERIFY2(second.note.find("stands proud") != std::string::npos, second.note.c_str());
    QVERIFY(std::abs(second.grasp->point.z() - bar.z()) < 0.01);
    // Held once, the next grasp takes the points chosen again.
    QVERIFY(skills.invoke({"release_part", "", false, 3}));
    QVERIFY(!skills.invoke({"grasp_part", "", false, 4}));
    QVERIFY(skills.events().back().note.find("stands proud") == std::string::npos);
  }

  // The hand left in front of the part hides it: the part is found once the arm is clear.
  void aHiddenPartIsSoughtAgainWithTheArmClear() {
    ScriptedArm arm;
    arm.clear = lookingDown({0.3, 0.0, 0.8});
    arm.hand = lookingDown({0.55, 0.0, 0.6}); // where a failed approach left it
    arm.holdsAt = [](const Pose& p) { return (p.position - kHandle).norm() < 0.02; };
    int looks = 0;
    PrimitiveSkills skills(arm, [&](const std::string&) {
      ++looks;
      if ((arm.hand.position - arm.clear.position).norm() > 0.05)
        throw Error("ground", "nothing in the image matches \"the handle\"");
      return barHandle(kHandle);
    });
    QVERIFY2(skills.invoke({"grasp_part", "the handle", true, 1}), skills.events().back().note.c_str());
    QCOMPARE(arm.clears, 1);
    QCOMPARE(looks, 2);

    // Already clear, a part the camera does not see is looked for once, and the note says why.
    looks = 0;
    arm.hand = arm.clear;
    PrimitiveSkills blind(arm, [&](const std::string&) -> LocatedPart {
      ++looks;
      throw Error("ground", "nothing in the image matches \"the handle\"");
    });
    QVERIFY(!blind.invoke({"grasp_part", "the handle", true, 2}));
    QCOMPARE(looks, 1);
    QVERIFY(blind.events().back().note.find("nothing in the image matches") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestSkillRecovery)
#include "test_skill_recovery.moc"
