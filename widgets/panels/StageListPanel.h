#pragma once
/// The stage list: every stage of the episode with its status (done, next, running, failed,
/// skipped) and how long it took.
#include "core/episode/Episode.h"

#include <QTreeWidget>

#include <optional>

namespace adarpg::widgets {

class StageListPanel : public QTreeWidget {
  Q_OBJECT
public:
  enum Column { StageColumn, StatusColumn, TimeColumn };

  explicit StageListPanel(QWidget* parent = nullptr);

  void showRecord(const EpisodeRecord& record, Stage next, bool haveEpisode);
  /// Marks `stage` as running until the next showRecord().
  void markRunning(Stage stage);

  /// The stage the operator selected (re-run starts there), if any.
  std::optional<Stage> selectedStage() const;
  void selectStage(Stage stage);

  /// The status text shown for `stage` (for tests and tooltips).
  QString statusOf(Stage stage) const;

  /// The stage's name as the operator reads it, in the console's language.
  static QString title(Stage stage);

protected:
  void changeEvent(QEvent* event) override;

private:
  enum class Status { None, Next, Running, Failed, Done, Skipped };
  QTreeWidgetItem* itemOf(Stage stage) const;
  void setStatus(Stage stage, Status status, const QColor& colour);
  static QString statusText(Status status);
  void retranslate();

  std::vector<Status> statuses_;
};

} // namespace adarpg::widgets
