// The affordance-selected grasp (chooseGrasp) on synthetic part clouds with known geometry:
// where the selected points put the grasp, how deep it reaches, and its errors.
#include "core/common/Error.h"
#include "core/skills/PrimitiveSkills.h"

#include <QtTest>
#include <cmath>

using namespace adarpg;

namespace {

/// A cap: a cylinder of radius r and height h standing on z = 0, seen from above: its top
/// disk (normals +z) and its side (normals radial). `top` marks which points are on the disk.
PartCloud cap(double r, double h, std::vector<bool>& top) {
  PartCloud c;
  top.clear();
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double x = -r + 2 * r * i / 20.0, y = -r + 2 * r * j / 20.0;
      if (x * x + y * y > r * r) continue;
      c.points.emplace_back(float(x), float(y), float(h));
      c.normals.emplace_back(0.f, 0.f, 1.f);
      top.push_back(true);
    }
  for (int k = 0; k < 36; ++k)
    for (int m = 0; m < 10; ++m) {
      const double a = k * M_PI / 18, z = h * m / 10.0;
      c.points.emplace_back(float(r * std::cos(a)), float(r * std::sin(a)), float(z));
      c.normals.emplace_back(float(std::cos(a)), float(std::sin(a)), 0.f);
      top.push_back(false);
    }
  return c;
}

Pose lookingDown() {
  Pose p;
  p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  return p;
}

} // namespace

class TestGraspChoice : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void scoredTopGraspsAroundTheBody() {
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    std::vector<float> s(c.size());
    std::size_t nTop = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
      s[i] = top[i] ? 0.9f : 0.1f;
      nTop += top[i];
    }
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QCOMPARE(g.selected, nTop);
    QVERIFY(g.normal.z() > 0.99); // approach from above, against the top's normal
    QVERIFY(std::hypot(g.point.x(), g.point.y()) < 1e-3);
    // The top disk alone would put the grasp at z = h; the body under it is the whole cap, so
    // the grasp goes in below the top, between the top and the cap's mid-height.
    QVERIFY2(g.point.z() < 0.03 - 0.005, qPrintable(QString::number(g.point.z())));
    QVERIFY(g.point.z() > 0.0);
    QVERIFY(g.pose.position.z() < g.point.z()); // fingertip centre past the grasp point
  }

  void sideScoresStillApproachTheTop() {
    // High scores on a band of the cap's side 10-20 mm below its 30 mm top (false positives a
    // part model gives): the band's own normals point sideways all round, but the surface
    // around it is mostly the top, so the hand still comes from above, not into the side.
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    std::vector<float> s(c.size(), 0.1f);
    std::size_t band = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!top[i] && c.points[i].z() >= 0.01f && c.points[i].z() <= 0.02f) {
        s[i] = 0.9f;
        ++band;
      }
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QCOMPARE(g.selected, band);
    QVERIFY2(g.normal.z() > 0.99,
             qPrintable(QStringLiteral("normal %1 %2 %3").arg(g.normal.x()).arg(g.normal.y()).arg(g.normal.z())));
  }

  void edgeScoresTakeThePartsMainFace() {
    // A block seen from the front: a 40 x 24 mm front face (normals -y, toward the camera) and
    // a 40 x 16 mm top (normals +z). High scores on the top and the front's upper row (a part
    // model's spill over the edge): the surface near those points is mostly the top, yet the
    // part's main face is the front, so the hand meets the front, at the scored edge, and the
    // top is the next face to try.
    PartCloud c;
    std::vector<float> s;
    for (int i = 0; i <= 20; ++i)
      for (int k = 0; k <= 12; ++k) {
        c.points.emplace_back(float(-0.02 + 0.002 * i), 0.f, float(0.002 * k));
        c.normals.emplace_back(0.f, -1.f, 0.f);
        s.push_back(k == 12 ? 0.9f : 0.1f);
      }
    for (int i = 0; i <= 20; ++i)
      for (int j = 1; j <= 8; ++j) {
        c.points.emplace_back(float(-0.02 + 0.002 * i), float(0.002 * j), 0.024f);
        c.normals.emplace_back(0.f, 0.f, 1.f);
        s.push_back(0.9f);
      }
    Pose front;
    front.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()));
    const std::vector<GraspChoice> g = graspCandidates(c, s, SkillParams{}, front, 2);
    QCOMPARE(g.size(), std::size_t(2));
    QVERIFY2(
        g[0].normal.y() < -0.99,
        qPrintable(QStringLiteral("normal %1 %2 %3").arg(g[0].normal.x()).arg(g[0].normal.y()).arg(g[0].normal.z())));
    QVERIFY(g[1].normal.z() > 0.99);
    QVERIFY2(g[0].point.z() > 0.018,
             qPrintable(QString::number(g[0].point.z()))); // at the scored edge, not the face's middle
  }

  void uniformScoresTakeTheWholeMean() {
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    const std::vector<float> s(c.size(), 1.0f);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : c.points) mean += p.cast<double>();
    mean /= double(c.size());
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QCOMPARE(g.selected, c.size());
    QVERIFY((g.point - mean).norm() < 1e-6);
  }

  void aModelThatMarksNothingLeavesTheWholePart() {
    // Scores near zero everywhere (a model that learnt handles, shown a door with none), its best
    // tenth under a quarter of the threshold: the best of them is noise, and the grasp takes the
    // whole part as with uniform scores. A weak mark, under the threshold but not near zero,
    // still selects the best tenth; points at the threshold select themselves.
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& p : c.points) mean += p.cast<double>();
    mean /= double(c.size());
    std::vector<float> s(c.size(), 0.001f);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (top[i]) s[i] = 0.1f;
    const GraspChoice flat = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QCOMPARE(flat.selected, c.size());
    QVERIFY((flat.point - mean).norm() < 1e-6);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = 0.4f * float(i) / float(s.size());
    QCOMPARE(chooseGrasp(c, s, SkillParams{}, lookingDown()).selected, c.size() / 10);
    std::size_t marked = 0;
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = top[i] ? (++marked, 0.5f) : 0.001f;
    QCOMPARE(chooseGrasp(c, s, SkillParams{}, lookingDown()).selected, marked);
  }

  void pointsOutsideTheFootprintDoNotDeepen() {
    // A front plate 5 cm to the side, far below the cap's top, must not pull the grasp down.
    std::vector<bool> top;
    PartCloud c = cap(0.02, 0.03, top);
    std::vector<float> s(c.size(), 0.1f);
    for (std::size_t i = 0; i < s.size(); ++i) s[i] = top[i] ? 0.9f : 0.1f;
    const GraspChoice alone = chooseGrasp(c, s, SkillParams{}, lookingDown());
    for (int i = 0; i < 200; ++i) {
      c.points.emplace_back(0.08f + 0.0001f * i, 0.f, -0.2f);
      c.normals.emplace_back(0.f, 0.f, 1.f);
      s.push_back(0.1f);
    }
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QVERIFY(std::abs(g.point.z() - alone.point.z()) < 1e-6);
  }

  void fingersCloseAcrossABarWhereverItIsScored() {
    // A handle bar 100 mm long (x) and 16 mm wide (y), seen from above; only a small patch in
    // its middle scores high, itself round. The fingers still close across the bar's width.
    PartCloud c;
    std::vector<float> s;
    for (int i = 0; i <= 50; ++i)
      for (int j = 0; j <= 8; ++j) {
        const float x = -0.05f + 0.002f * i, y = -0.008f + 0.002f * j;
        c.points.emplace_back(x, y, 0.f);
        c.normals.emplace_back(0.f, 0.f, 1.f);
        s.push_back(std::hypot(x, y) < 0.005f ? 0.9f : 0.1f);
      }
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    QVERIFY(g.selected > 3 && g.selected < 40);
    QCOMPARE(g.symmetry, M_PI);
    const Eigen::Vector3d closing = g.pose.orientation * Eigen::Vector3d::UnitY();
    QVERIFY2(std::abs(closing.y()) > 0.99, qPrintable(QString::number(closing.y())));
  }

  void fingersCloseAcrossTheBarOnARoundLid() {
    // A round lid 160 mm across with a handle bar 70 mm long (y) and 6 mm wide standing 30 mm
    // on it, every point scored alike: the lid is round, yet the fingers, held along the bar
    // before, turn to close across it.
    PartCloud c;
    for (int i = -40; i <= 40; ++i)
      for (int j = -40; j <= 40; ++j) {
        const float x = 0.002f * i, y = 0.002f * j;
        if (std::hypot(x, y) > 0.08f) continue;
        c.points.emplace_back(x, y, 0.f);
        c.normals.emplace_back(0.f, 0.f, 1.f);
      }
    for (int i = 0; i <= 35; ++i)
      for (int j = 0; j <= 3; ++j) {
        c.points.emplace_back(-0.003f + 0.002f * j, -0.035f + 0.002f * i, 0.03f);
        c.normals.emplace_back(0.f, 0.f, 1.f);
      }
    Pose alongTheBar = lookingDown(); // finger axis along world -y, the bar's length
    const GraspChoice g = chooseGrasp(c, std::vector<float>(c.size(), 1.f), SkillParams{}, alongTheBar);
    QCOMPARE(g.symmetry, M_PI);
    const Eigen::Vector3d closing = g.pose.axis(1);
    QVERIFY2(std::abs(closing.x()) > 0.99, qPrintable(QString::number(closing.x())));
    // Without the bar the lid is round: the fingers keep their turn.
    PartCloud bare;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (c.points[i].z() < 0.01f) {
        bare.points.push_back(c.points[i]);
        bare.normals.push_back(c.normals[i]);
      }
    const GraspChoice plain = chooseGrasp(bare, std::vector<float>(bare.size(), 1.f), SkillParams{}, alongTheBar);
    QCOMPARE(plain.symmetry, 0.0);
    QVERIFY(std::abs(plain.pose.axis(1).y()) > 0.99);
  }

  void theOpenFingersStopOnADomeAroundItsKnob() {
    // A domed lid 200 mm across, 60 mm high in the middle (z = 0.06 (1 - r^2 / R^2)), with a
    // knob 30 mm wide standing 20 mm on its top, scored over the middle 140 mm: the body under
    // the scored region lies below the dome 40 mm out, where the open fingers come down, so
    // the grasp stops where they meet it and closes on the knob between them.
    PartCloud c;
    std::vector<float> scores;
    const auto dome = [](double r) { return 0.06 * (1 - r * r / 0.01); };
    for (int i = -50; i <= 50; ++i)
      for (int j = -50; j <= 50; ++j) {
        const double x = 0.002 * i, y = 0.002 * j, r = std::hypot(x, y);
        if (r > 0.1) continue;
        c.points.emplace_back(float(x), float(y), float(r < 0.015 ? 0.08 : dome(r)));
        c.normals.emplace_back(0.f, 0.f, 1.f);
        scores.push_back(r < 0.07 ? 1.f : 0.f);
      }
    const GraspChoice g = chooseGrasp(c, scores, SkillParams{}, lookingDown());
    const double underFingers = dome(0.04);
    QVERIFY2(
        g.point.z() >= underFingers - 1e-3,
        qPrintable(
            QString("grasp point at %1 m, the dome under the open fingers at %2 m").arg(g.point.z()).arg(underFingers)));
    QVERIFY2(g.point.z() < 0.08, qPrintable(QString::number(g.point.z()))); // below the knob's top: it closes on it
  }

  void aPressGoesAgainWhereThePartSankOrStandsRaised() {
    // A rocker's top, 60 mm along y and 20 mm across, its pivot across its middle, seen from
    // above at a tilt of `angle` (the +y end down for a positive one).
    const auto rocker = [](double angle) {
      PartCloud c;
      for (int i = -15; i <= 15; ++i)
        for (int j = -5; j <= 5; ++j) {
          const double y = 0.002 * i;
          c.points.emplace_back(float(0.002 * j), float(y * std::cos(angle)), float(0.01 - y * std::sin(angle)));
          c.normals.emplace_back(0.f, float(std::sin(angle)), float(std::cos(angle)));
        }
      return c;
    };
    const PartCloud level = rocker(0), turned = rocker(0.2);
    GraspChoice touch = chooseGrasp(level, std::vector<float>(level.size(), 1.f), SkillParams{}, lookingDown());
    // Level, nothing stands raised; turned by the press, the +y end sank 6 mm: pressed again there.
    QVERIFY(!raisedEnd(level, touch));
    const std::optional<GraspChoice> sank = sunkenEnd(level, turned, touch);
    QVERIFY(sank);
    QVERIFY2(sank->point.y() > 0.01, qPrintable(QString::number(sank->point.y())));
    // Pressed home evenly (a button 4 mm down), nothing sank off the pad's middle.
    PartCloud home = level;
    for (auto& q : home.points) q.z() -= 0.004f;
    QVERIFY(!sunkenEnd(level, home, touch));
    // Resting tilted in a panel, touched against the panel's face (the surface it stands on),
    // the raised (-y) end is pressed, seen at the touch itself.
    const PartCloud resting = rocker(0.25);
    touch = graspCandidates(resting, std::vector<float>(resting.size(), 1.f), SkillParams{}, lookingDown(), 3,
                            Eigen::Vector3d::UnitZ())
                .front();
    const std::optional<GraspChoice> raised = raisedEnd(resting, touch);
    QVERIFY(raised);
    QVERIFY2(raised->point.y() < -0.01, qPrintable(QString::number(raised->point.y())));
  }

  void aLongPartIsOfferedItsFreeEnd() {
    // A pen's cap 50 mm tall and 6 mm in radius standing on z = 0, seen from the side (+y):
    // its side, and a little of its top (normals +z); its joined bottom shows nothing. The
    // faces are the side's; the free end's axis comes last, against the top.
    const auto capSeenFromTheSide = [](bool withTop) {
      PartCloud c;
      for (int k = 0; k <= 18; ++k)
        for (int m = 0; m <= 25; ++m) {
          const double a = k * M_PI / 18;
          c.points.emplace_back(float(0.006 * std::cos(a)), float(0.006 * std::sin(a)), float(0.002 * m));
          c.normals.emplace_back(float(std::cos(a)), float(std::sin(a)), 0.f);
        }
      for (int i = -3; withTop && i <= 3; ++i)
        for (int j = 0; j <= 5; ++j) {
          c.points.emplace_back(0.0015f * i, 0.001f * j, 0.05f);
          c.normals.emplace_back(0.f, 0.f, 1.f);
        }
      return c;
    };
    const PartCloud c = capSeenFromTheSide(true);
    const auto faces = graspCandidates(c, std::vector<float>(c.size(), 1.f), SkillParams{}, lookingDown());
    QVERIFY(faces.size() >= 2);
    QVERIFY2(faces.front().normal.z() < 0.5, qPrintable(QString::number(faces.front().normal.z())));
    QVERIFY2(faces.back().normal.z() > 0.99, qPrintable(QString::number(faces.back().normal.z())));
    QVERIFY(faces.back().pose.axis(2).z() < -0.99); // approached from above
    // A sleeve open at both ends (no end face seen) has no free end to come along.
    const PartCloud open = capSeenFromTheSide(false);
    for (const auto& g : graspCandidates(open, std::vector<float>(open.size(), 1.f), SkillParams{}, lookingDown()))
      QVERIFY(std::abs(g.normal.z()) < 0.5);
    // A squat cap is not long: it gets no extra approach beyond its faces.
    std::vector<bool> top;
    const PartCloud squat = cap(0.02, 0.03, top);
    for (const auto& g : graspCandidates(squat, std::vector<float>(squat.size(), 1.f), SkillParams{}, lookingDown()))
      QVERIFY(g.normal.z() > 0.99 || std::abs(g.normal.z()) < 0.2);
  }

  void theWidthBetweenTheFingersIsTheBarsNotItsLength() {
    // The same bar: between the fingers closing across it lie its 16 mm, not its 100 mm; a
    // wall 40 mm beside the grasp point is outside the fingers' reach and does not count.
    PartCloud c;
    std::vector<float> s;
    for (int i = 0; i <= 50; ++i)
      for (int j = 0; j <= 8; ++j) {
        c.points.emplace_back(-0.05f + 0.002f * i, -0.008f + 0.002f * j, 0.f);
        c.normals.emplace_back(0.f, 0.f, 1.f);
        s.push_back(0.5f);
      }
    for (int i = 0; i <= 10; ++i) {
      c.points.emplace_back(0.f, 0.04f, -0.002f * i);
      c.normals.emplace_back(0.f, -1.f, 0.f);
      s.push_back(0.f);
    }
    const GraspChoice g = chooseGrasp(c, s, SkillParams{}, lookingDown());
    const double w = widthBetweenFingers(c, g, 0.03);
    QVERIFY2(std::abs(w - 0.016) < 0.001, qPrintable(QString::number(w)));
    QCOMPARE(widthBetweenFingers(PartCloud{}, g, 0.03), 0.0);
  }

  // A round bar standing upright on a door front (facing -x), seen from a camera off to +y: the
  // points that face the camera are the most, so the bar's first face leans toward it; the door
  // front around it (mount) gives the face, unless it lies more than 45 degrees away.
  void theMountGivesARoundBarsFace() {
    PartCloud c;
    for (int k = -60; k <= 120; k += 2) {
      const double a = k * M_PI / 180;
      const int seen = int(std::lround(10 * std::max(0.0, std::cos(a - M_PI / 6)))); // pixels per strip
      for (int m = 0; m < seen; ++m)
        for (int h = 0; h <= 10; ++h) {
          c.normals.emplace_back(float(-std::cos(a)), float(std::sin(a)), 0.f);
          c.points.push_back(c.normals.back() * 0.008f + Eigen::Vector3f(0, 0, 0.01f * h));
        }
    }
    const std::vector<float> s(c.size(), 1.f);
    const Pose front = lookingDown();
    const GraspChoice leaning = graspCandidates(c, s, SkillParams{}, front).front();
    QVERIFY2(leaning.normal.y() > 0.3, qPrintable(QString::number(leaning.normal.y())));
    QVERIFY(!leaning.onMount);
    const std::vector<GraspChoice> both = graspCandidates(c, s, SkillParams{}, front, 3, Eigen::Vector3d(-1, 0, 0));
    const GraspChoice& g = both.front();
    QVERIFY(g.onMount);
    QVERIFY(both.at(1).normal.isApprox(leaning.normal)); // its own face next
    QVERIFY2(g.normal.x() < -0.999, qPrintable(QString::number(g.normal.x())));
    QVERIFY(g.pose.axis(2).x() > 0.999); // the hand comes along the door's normal
    QCOMPARE(g.symmetry, M_PI);          // across the bar still
    const GraspChoice far = graspCandidates(c, s, SkillParams{}, front, 3, Eigen::Vector3d(0, 0, 1)).front();
    QVERIFY(!far.onMount);
    QVERIFY(far.normal.isApprox(leaning.normal));
  }

  // A small handle near a door's far edge, seen side-on: the camera sees only its side (facing
  // -y), which the arm may not reach from there; the door front it stands on (facing -x) shows
  // no face of its own, yet is a way to come at it, tried after the side.
  void aPartSeenSideOnIsStillOfferedItsMountsFace() {
    PartCloud c;
    for (int i = 0; i <= 10; ++i)
      for (int j = 0; j <= 15; ++j) {
        c.points.emplace_back(-0.002f * float(i), -0.015f, 0.002f * float(j));
        c.normals.emplace_back(0.f, -1.f, 0.f);
      }
    const std::vector<float> s(c.size(), 1.f);
    const std::vector<GraspChoice> shown = graspCandidates(c, s, SkillParams{}, lookingDown());
    const std::vector<GraspChoice> g = graspCandidates(c, s, SkillParams{}, lookingDown(), 3, Eigen::Vector3d(-1, 0, 0));
    QCOMPARE(g.size(), shown.size() + 1);
    QVERIFY(g.front().normal.isApprox(Eigen::Vector3d(0, -1, 0), 1e-6)); // the face it shows first
    QVERIFY(!g.front().onMount);
    QVERIFY(g.back().normal.isApprox(Eigen::Vector3d(-1, 0, 0), 1e-6));
    QVERIFY(g.back().pose.axis(2).x() > 0.999); // the hand comes along the door's normal
  }

  // Tilted along the bar, the hand keeps its closing axis and the grasp point.
  void aTiltAlongTheBarKeepsTheFingersAcrossIt() {
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    const GraspChoice g = chooseGrasp(c, std::vector<float>(c.size(), 1.f), SkillParams{}, lookingDown());
    const GraspChoice t = tiltedAlongBar(g, 0.3, SkillParams{});
    QVERIFY(t.pose.axis(1).isApprox(g.pose.axis(1)));
    QVERIFY(std::abs(std::acos(t.pose.axis(2).dot(g.pose.axis(2))) - 0.3) < 1e-9);
    QVERIFY((t.pose.position - t.point).isApprox(SkillParams{}.graspDepth * t.pose.axis(2)));
  }

  void errors() {
    const Pose p = lookingDown();
    QVERIFY_THROWS_EXCEPTION(Error, chooseGrasp(PartCloud{}, {}, SkillParams{}, p));
    std::vector<bool> top;
    const PartCloud c = cap(0.02, 0.03, top);
    QVERIFY_THROWS_EXCEPTION(Error, chooseGrasp(c, std::vector<float>(3, 1.f), SkillParams{}, p));
  }
};

QTEST_GUILESS_MAIN(TestGraspChoice)
#include "test_grasp_choice.moc"
