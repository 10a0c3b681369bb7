#pragma once
/// The part description panel: the reasoner's description, editable, and a button that makes
/// the edited text the grounding prompt (the next step grounds it again).
#include "core/episode/Episode.h"

#include <QWidget>

#include <optional>
#include <string>
#include <utility>

class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace adarpg::widgets {

class DescriptionPanel : public QWidget {
  Q_OBJECT
public:
  explicit DescriptionPanel(QWidget* parent = nullptr);

  /// Shows the record's description unless it is the one already shown (keeps edits).
  void showRecord(const EpisodeRecord& record);
  /// Whether the apply button may be used (an episode is open and the worker is idle).
  void setApplyEnabled(bool enabled);
  QString text() const;

Q_SIGNALS:
  void applyRequested(const QString& text);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  void showPrompt();

  QPlainTextEdit* edit_ = nullptr;
  QLabel* prompt_ = nullptr;
  QPushButton* apply_ = nullptr;
  std::string shown_;
  // What the prompt line says: nothing, nothing grounded yet, or the first box's phrase and score.
  bool prompted_ = false;
  std::optional<std::pair<std::string, double>> grounded_;
};

} // namespace adarpg::widgets
