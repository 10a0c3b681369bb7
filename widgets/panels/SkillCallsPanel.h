#pragma once
/// The skill calls the policy made: source line, skill, arguments, the True/False feedback it
/// got, and what was measured. Filled live while the policy executes.
#include "core/episode/Episode.h"

#include <QTreeWidget>

namespace adarpg::widgets {

class SkillCallsPanel : public QTreeWidget {
  Q_OBJECT
public:
  enum Column { IndexColumn, LineColumn, SkillColumn, ArgsColumn, ResultColumn, NoteColumn };

  explicit SkillCallsPanel(QWidget* parent = nullptr);

  void append(const SkillEvent& event);
  /// Replaces the rows with the record's calls unless they are the ones already shown.
  void showRecord(const EpisodeRecord& record);

  /// The call's arguments as Python would write them, e.g. "clockwise=False".
  static QString argumentsOf(const SkillCall& call);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
};

} // namespace adarpg::widgets
