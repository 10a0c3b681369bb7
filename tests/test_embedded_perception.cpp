// The embedded grounder and segmenter on real simulator renders: the described part against
// the simulator's link masks, the text deciding which part is found, and what the backend
// must never read (link ids).
#include "sim/SimScene.h"
#include "tests/MaskFixtures.h"
#include "core/common/Error.h"
#include "sim/objects/ArticulatedObject.h"
#include "core/perception/EmbeddedPerception.h"
#include "core/reasoning/OfflineReasoner.h"

#include <QtTest>

#include <cmath>
#include <limits>

using namespace adarpg;
using namespace adarpg::test;

namespace {

struct Embedded {
  std::shared_ptr<PartRegionCache> cache = std::make_shared<PartRegionCache>();
  EmbeddedGrounder grounder{cache};
  EmbeddedSegmenter segmenter{cache};
  Mask find(const Frame& f, const std::string& text) {
    const auto boxes = grounder.ground(f, text);
    if (boxes.empty()) return Mask{f.width, f.height, std::vector<std::uint8_t>(std::size_t(f.width) * f.height, 0)};
    return segmenter.segment(f, boxes.front());
  }
};

Frame render(const std::string& task, std::uint64_t seed, std::string* instruction = nullptr,
             std::string* target = nullptr) {
  sim::SimScene scene(task, seed);
  if (instruction) *instruction = scene.instruction();
  if (target) *target = scene.object().parts().front().link;
  return scene.camera().capture();
}

} // namespace

class TestEmbeddedPerception : public QObject {
  Q_OBJECT
private Q_SLOTS:
  // The offline reasoner's description finds the declared part; the generic prompt does not.
  // Seeds 3000.. are used by no other test or tuning run.
  void describedPartMatchesTheTruth_data() {
    QTest::addColumn<QString>("task");
    for (const auto& t : sim::simulatedTasks()) QTest::newRow(t.c_str()) << QString::fromStdString(t);
  }
  void describedPartMatchesTheTruth() {
    QFETCH(QString, task);
    OfflineReasoner reasoner;
    Embedded e;
    const int scenes = 4;
    double described = 0, generic = 0;
    for (int s = 0; s < scenes; ++s) {
      std::string instruction, target;
      const Frame f = render(task.toStdString(), 3000 + s, &instruction, &target);
      const Mask truth = linkMask(f, target);
      QVERIFY2(truth.count() > 0, "the target part is visible");
      described += iou(e.find(f, reasoner.describePart(f, instruction).text), truth);
      generic += iou(e.find(f, "object part"), truth);
    }
    described /= scenes, generic /= scenes;
    qInfo("%s: IoU %.3f, generic prompt %.3f", qPrintable(task), described, generic);
    QVERIFY2(described >= 0.8, qPrintable(QString("mean IoU %1").arg(described)));
    QVERIFY2(generic < described - 0.3, qPrintable(QString("generic prompt IoU %1").arg(generic)));
  }

  // The second part a multi-part policy grounds by its plain name ("the button" on the
  // microwave, "the knob" on the safe): a 3 cm button is a part, not a speck.
  void laterPartFromThePolicyText_data() {
    QTest::addColumn<QString>("task");
    QTest::addColumn<QString>("link");
    QTest::addColumn<QString>("text");
    QTest::newRow("microwave button") << "microwave"
                                      << "button"
                                      << "the button";
    QTest::newRow("safe knob") << "safe"
                               << "knob"
                               << "the knob";
  }
  void laterPartFromThePolicyText() {
    QFETCH(QString, task);
    QFETCH(QString, link);
    QFETCH(QString, text);
    Embedded e;
    double sum = 0;
    int seen = 0;
    for (std::uint64_t s = 3000; s < 3004; ++s) {
      const Frame f = render(task.toStdString(), s);
      const Mask truth = linkMask(f, link.toStdString());
      if (truth.count() == 0) continue;
      sum += iou(e.find(f, text.toStdString()), truth);
      ++seen;
    }
    QVERIFY2(seen >= 3, "the part is visible in most scenes");
    qInfo("%s: IoU %.3f over %d scenes", qPrintable(text), sum / seen, seen);
    QVERIFY2(sum / seen >= 0.8, qPrintable(QString("mean IoU %1").arg(sum / seen)));
  }

  // The robot's own body (the frame's self-filter) is no part of the scene: an arm reaching
  // in front of the microwave neither becomes a part nor cuts the microwave in two.
  void robotBodyIsLeftOut() {
    Frame f = render("microwave", 3001);
    const Mask button = linkMask(f, "button");
    QVERIFY(button.count() > 0);
    // A band across the lower half of the image stands for the arm (below the button).
    int buttonBottom = 0;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (button.data[std::size_t(v) * f.width + u]) buttonBottom = std::max(buttonBottom, v);
    f.selfMask.assign(std::size_t(f.width) * f.height, 0);
    for (int v = buttonBottom + 8; v < std::min(f.height, buttonBottom + 60); ++v)
      for (int u = 0; u < f.width; ++u) f.selfMask[std::size_t(v) * f.width + u] = 1;
    const PartRegionMap map = proposePartRegions(f);
    for (std::size_t i = 0; i < f.selfMask.size(); ++i)
      if (f.selfMask[i]) QVERIFY2(map.label[i] < 0, "a robot pixel is in a part region");
    Embedded e;
    QVERIFY2(iou(e.find(f, "the button"), button) > 0.8, "the button is found beside the arm");
  }

  // The text decides: on the pressure cooker the lid handle and the pot's handles are both
  // dark handles, told apart only by what the description says about them.
  void pressureCookerHandlesFollowTheText() {
    Embedded e;
    int compared = 0, onPotHandles = 0;
    for (std::uint64_t s = 3000; s < 3006; ++s) {
      const Frame f = render("pressure_cooker", s);
      const Mask lid = linkMask(f, "lid_handle"), pot = linkMask(f, "fixed_pot_handles");
      if (lid.count() == 0 || pot.count() == 0) continue; // a pot handle hidden behind the pot
      const Mask upper = e.find(f, "the upper movable lid handle");
      const Mask fixed = e.find(f, "the fixed handle on the pot body");
      QVERIFY2(inside(upper, lid) > 0.9, qPrintable(QString("seed %1: lid handle prompt").arg(s)));
      QVERIFY2(iou(upper, lid) > 0.8, qPrintable(QString("seed %1: lid handle IoU %2").arg(s).arg(iou(upper, lid))));
      // Always a different part from the lid handle; on the pot's handles in most scenes (a
      // handle seen end-on can lose to the pot's side: the figure is printed).
      QCOMPARE(inside(fixed, lid), 0.0);
      QVERIFY(fixed.count() > 0);
      onPotHandles += inside(fixed, pot) > 0.9;
      ++compared;
    }
    qInfo("pot handle prompt on the pot's handles in %d of %d scenes", onPotHandles, compared);
    QVERIFY2(2 * onPotHandles > compared, "the pot handle prompt finds the pot's handles in most scenes");
    QVERIFY2(compared >= 3, "enough scenes show both kinds of handle");
  }

  // A grey handle on a door of the same grey is a part of its own that stands out of the
  // door, and its box takes its rose or base plate with it.
  void handleStandsOutOfTheDoor() {
    for (std::uint64_t s = 3000; s < 3004; ++s) {
      std::string target;
      const Frame f = render("door", s, nullptr, &target);
      const Mask truth = linkMask(f, target);
      const PartRegionMap map = proposePartRegions(f);
      // The region holding most of the handle, and the share of the handle its assembly covers.
      std::vector<std::size_t> onHandle(map.regions.size(), 0);
      for (std::size_t i = 0; i < truth.data.size(); ++i)
        if (truth.data[i] && map.label[i] >= 0) ++onHandle[std::size_t(map.label[i])];
      const auto best = std::max_element(onHandle.begin(), onHandle.end()) - onHandle.begin();
      const PartRegion& handle = map.regions[std::size_t(best)];
      QVERIFY2(handle.id != map.bodyRegion, qPrintable(QString("seed %1: the handle is merged into the door").arg(s)));
      QVERIFY2(handle.standoff > 0.01f && handle.standoff < 0.1f,
               qPrintable(QString("seed %1: handle standoff %2 m").arg(s).arg(handle.standoff)));
      std::size_t covered = 0;
      for (int piece : handle.assembly) covered += onHandle[std::size_t(piece)];
      QVERIFY2(
          double(covered) >= 0.9 * double(truth.count()),
          qPrintable(
              QString("seed %1: the assembly covers %2 of %3 handle pixels").arg(s).arg(covered).arg(truth.count())));
    }
  }

  // Link ids are ground truth: the embedded backend must give the same mask without them.
  void readsNoGroundTruth() {
    std::string instruction;
    Frame f = render("lamp", 3001, &instruction);
    Embedded withTruth, without;
    const std::string text = OfflineReasoner().describePart(f, instruction).text;
    const Mask a = withTruth.find(f, text);
    f.linkIds.clear();
    f.labels.clear();
    const Mask b = without.find(f, text);
    QVERIFY(a.count() > 0);
    QVERIFY(a.data == b.data);
  }

  // Box-prompted refinement: a loose box from another grounder still gives the part inside it.
  void looseBoxStillSegmentsThePart() {
    std::string instruction, target;
    const Frame f = render("bottle", 3002, &instruction, &target);
    const Mask truth = linkMask(f, target);
    int x0 = f.width, y0 = f.height, x1 = 0, y1 = 0;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (truth.data[std::size_t(v) * f.width + u])
          x0 = std::min(x0, u), y0 = std::min(y0, v), x1 = std::max(x1, u + 1), y1 = std::max(y1, v + 1);
    const double mx = 0.15 * (x1 - x0), my = 0.15 * (y1 - y0);
    Box loose;
    loose.x0 = x0 - mx, loose.y0 = y0 - my, loose.x1 = x1 + mx, loose.y1 = y1 + my;
    Embedded e;
    const Mask m = e.segmenter.segment(f, loose);
    QVERIFY2(iou(m, truth) > 0.8, qPrintable(QString("IoU %1").arg(iou(m, truth))));
  }

  void frameWithoutDepthIsAnError() {
    Frame f = render("bottle", 3000);
    f.depth.clear();
    Embedded e;
    try {
      e.grounder.ground(f, "the cap");
      QFAIL("no error");
    } catch (const Error& err) {
      QCOMPARE(std::string(err.stage()), std::string("ground"));
    }
  }

  void boxOutsideTheImageIsAnError() {
    const Frame f = render("bottle", 3000);
    Box b;
    b.x0 = f.width + 10, b.x1 = f.width + 20, b.y0 = 0, b.y1 = 10;
    Embedded e;
    QVERIFY_THROWS_EXCEPTION(Error, e.segmenter.segment(f, b));
  }
};

QTEST_GUILESS_MAIN(TestEmbeddedPerception)
#include "test_embedded_perception.moc"
