#pragma once
/// The reasoning panel: which backend answered each reasoning stage and how long it took, the
/// instruction and the text sent to the grounder, and the part description (editable: apply
/// grounds it again, see DescriptionPanel).
#include "core/episode/Episode.h"

#include <QWidget>

class QLabel;
class QPlainTextEdit;

namespace adarpg::widgets {

class DescriptionPanel;

class ReasoningPanel : public QWidget {
  Q_OBJECT
public:
  explicit ReasoningPanel(QWidget* parent = nullptr);
  void showRecord(const EpisodeRecord& record);
  DescriptionPanel* description() const { return description_; }
  /// The "backend, latency" summary as shown (for tests).
  QString summaryText() const;

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();

  QLabel* summary_ = nullptr;
  QLabel* sentTitle_ = nullptr;
  QPlainTextEdit* sent_ = nullptr;
  QLabel* descriptionTitle_ = nullptr;
  DescriptionPanel* description_ = nullptr;
  EpisodeRecord shown_; ///< kept to retranslate the summary
};

} // namespace adarpg::widgets
