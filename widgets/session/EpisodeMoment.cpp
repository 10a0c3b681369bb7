#include "widgets/session/EpisodeMoment.h"

#include "widgets/panels/SkillCallsPanel.h"

#include <QCoreApplication>

#include <stdexcept>

namespace adarpg::widgets {
namespace {

/// The translation context of the texts below (lupdate reads the tr() calls of this class).
class MomentText {
  Q_DECLARE_TR_FUNCTIONS(adarpg::widgets::EpisodeMoment)
};

} // namespace

EpisodeMoment momentAfterStage(const EpisodeRecord& r, Stage s) {
  EpisodeMoment m;
  m.record = r;
  EpisodeRecord& at = m.record;
  // Each stage's artifacts are cleared when the chosen stage comes before it.
  const auto before = [s](Stage later) { return static_cast<int>(s) < static_cast<int>(later); };
  if (before(Stage::Judge)) at.verdict.reset();
  if (before(Stage::Execute)) {
    at.skillEvents.clear();
    at.partGroundings.clear();
    at.policyLog.clear();
    at.grasp.reset();
    at.policy = PolicyResult{};
  }
  if (before(Stage::Plan)) at.code = PolicyCode{};
  if (before(Stage::Afford)) at.scores.clear();
  if (before(Stage::Lift)) at.cloud = PartCloud{};
  if (before(Stage::Segment)) at.mask = Mask{};
  if (before(Stage::Ground)) at.boxes.clear();
  if (before(Stage::Describe)) at.description = PartDescription{};
  if (before(Stage::Capture)) at.frame = Frame{};
  return m;
}

EpisodeMoment momentAtCall(const EpisodeRecord& r, int index) {
  if (index < 0 || index >= static_cast<int>(r.skillEvents.size()))
    throw std::out_of_range("the record has no skill call " + std::to_string(index));
  EpisodeMoment m;
  m.record = r;
  EpisodeRecord& at = m.record;
  at.skillEvents.resize(static_cast<std::size_t>(index) + 1);
  at.verdict.reset();
  // Groundings follow the named grasp/touch calls in order (as the episode pairs them):
  // the latest one at or before this call is the part the arm was working on.
  std::size_t next = 0;
  std::optional<GraspChoice> grasp;
  for (int i = 0; i <= index; ++i) {
    const SkillEvent& e = r.skillEvents[static_cast<std::size_t>(i)];
    if (e.grasp) grasp = e.grasp;
    const bool named = (e.call.name == "grasp_part" || e.call.name == "touch_part") && !e.call.part.empty();
    if (named && next < r.partGroundings.size() && r.partGroundings[next].text == e.call.part)
      m.partGrounding = static_cast<int>(next++);
  }
  at.grasp = grasp;
  at.partGroundings.resize(next);
  if (m.partGrounding >= 0) {
    const PartGrounding& g = r.partGroundings[static_cast<std::size_t>(m.partGrounding)];
    if (!g.frame.rgb.empty()) at.frame = g.frame; // a record folder may keep no image of it
    at.boxes = g.boxes;
    at.mask = g.mask;
    at.cloud = g.cloud;
    at.scores = g.scores;
  }
  return m;
}

QString describeCall(const EpisodeRecord& r, const EpisodeMoment& m, int index) {
  const SkillEvent& e = r.skillEvents.at(static_cast<std::size_t>(index));
  const QString call = QStringLiteral("%1(%2)").arg(QString::fromStdString(e.call.name),
                                                    SkillCallsPanel::argumentsOf(e.call));
  QString text = MomentText::tr("Call %1, line %2: %3 returned %4 in %5 ms")
                     .arg(index + 1)
                     .arg(e.call.line)
                     .arg(call, e.result ? QStringLiteral("True") : QStringLiteral("False"))
                     .arg(e.ms, 0, 'f', 0);
  if (!e.note.empty()) text += QStringLiteral(" (%1)").arg(QString::fromStdString(e.note));
  if (m.partGrounding >= 0) {
    const PartGrounding& g = r.partGroundings[static_cast<std::size_t>(m.partGrounding)];
    text += QStringLiteral("\n") +
            MomentText::tr("Showing the part \"%1\" grounded at line %2%3")
                .arg(QString::fromStdString(g.text))
                .arg(g.line)
                .arg(g.error.empty() ? QString() : MomentText::tr(": %1").arg(QString::fromStdString(g.error)));
  } else {
    text += QStringLiteral("\n") + MomentText::tr("Showing the episode's capture, mask and cloud");
  }
  return text;
}

} // namespace adarpg::widgets
