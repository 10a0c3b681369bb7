#pragma once
/// The episode timeline: the stages with their status and time above, the policy's skill
/// calls with their feedback below. Clicking a stage or a call asks for its artifacts.
#include "core/episode/Episode.h"
#include "widgets/session/EpisodeMetaTypes.h"

#include <QWidget>

class QLabel;

namespace adarpg::widgets {

class SkillCallsPanel;
class StageListPanel;

class TimelinePanel : public QWidget {
  Q_OBJECT
public:
  explicit TimelinePanel(QWidget* parent = nullptr);
  StageListPanel* stages() const { return stages_; }
  SkillCallsPanel* skillCalls() const { return calls_; }
  /// Says which moment the views show (a clicked stage or call); empty: the live episode.
  void showMoment(const QString& text);
  QString momentText() const;

Q_SIGNALS:
  /// The operator clicked a stage: show what it produced.
  void stageActivated(adarpg::Stage stage);
  /// The operator clicked skill call `index` (0-based, in call order) made at `line`.
  void skillCallActivated(int index, int line);

private:
  StageListPanel* stages_ = nullptr;
  SkillCallsPanel* calls_ = nullptr;
  QLabel* moment_ = nullptr;
};

} // namespace adarpg::widgets
