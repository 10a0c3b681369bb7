// Tier 1: which recorded artifacts a console re-run from a selected stage hands to the fresh
// episode, and which it leaves for the backends to compute again.
#include "widgets/session/StageRerun.h"

#include <QTest>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

EpisodeRecord recorded(const std::string& codeSource) {
  EpisodeRecord r;
  r.task = "bottle";
  r.seed = 5;
  r.variant = Variant::NoAffordance;
  r.description = {"the cap on top of the bottle", "cap"};
  r.boxes = {Box{10, 20, 60, 80, 0.9, "cap"}};
  r.mask.width = 4;
  r.mask.height = 2;
  r.mask.data = {0, 1, 1, 0, 0, 1, 1, 0};
  r.code.code = "grasp_part()\n";
  r.codeSource = codeSource;
  return r;
}

} // namespace

class TestStageRerun : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void earlierStagesAreRecordedLaterOnesAfresh() {
    const EpisodeRecord r = recorded("offline");
    EpisodeConfig base;
    base.skills.scoreThreshold = 0.7;

    const EpisodeConfig describe = rerunFromStage(r, Stage::Describe, base);
    QVERIFY(!describe.description && !describe.box && !describe.mask && !describe.policyCode);
    QCOMPARE(describe.seed, std::uint64_t(5));
    QCOMPARE(describe.skills.scoreThreshold, 0.7);

    const EpisodeConfig segment = rerunFromStage(r, Stage::Segment, base);
    QVERIFY(segment.description && segment.box && !segment.mask && !segment.policyCode);
    QCOMPARE(segment.description->text, r.description.text);
    QCOMPARE(segment.box->x1, 60.0);
    QCOMPARE(segment.givenBy.at("describe"), std::string("recorded"));
    QCOMPARE(segment.givenBy.at("ground"), std::string("recorded"));

    // Lift re-lifts the recorded mask; the reasoner writes new code at plan.
    const EpisodeConfig lift = rerunFromStage(r, Stage::Lift, base);
    QVERIFY(lift.mask && !lift.policyCode);
    QCOMPARE(lift.mask->count(), std::size_t(4));
    QCOMPARE(lift.givenBy.at("segment"), std::string("recorded"));

    const EpisodeConfig execute = rerunFromStage(r, Stage::Execute, base);
    QVERIFY(execute.policyCode);
    QCOMPARE(*execute.policyCode, r.code.code);
    QCOMPARE(execute.policyCodeSource, std::string("recorded"));
    for (const auto& [stage, label] : execute.givenBy) QCOMPARE(label, std::string("recorded"));
  }

  void givenCodeStaysAnInput() {
    const EpisodeRecord r = recorded("operator");
    const EpisodeConfig plan = rerunFromStage(r, Stage::Ground, {});
    QVERIFY(plan.policyCode);
    QCOMPARE(plan.policyCodeSource, std::string("operator"));
    // From capture everything is asked for again, code included.
    QVERIFY(!rerunFromStage(r, Stage::Capture, {}).policyCode);
  }

  void aRecordWithoutArtifactsRerunsFromTheStart() {
    EpisodeRecord r;
    r.task = "bottle";
    const EpisodeConfig c = rerunFromStage(r, Stage::Execute, {});
    QVERIFY(!c.description && !c.box && !c.mask && !c.policyCode);
  }
};

QTEST_MAIN(TestStageRerun)
#include "test_stage_rerun.moc"
