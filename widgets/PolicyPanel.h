#pragma once
/// The policy panel: the code the reasoner wrote, editable, and a button that makes the edited
/// code the one the execute stage runs.
#include "episode/Episode.h"

#include <QWidget>

class QLabel;
class QPushButton;

namespace adarpg::widgets {

class PolicyEditor;

class PolicyPanel : public QWidget {
  Q_OBJECT
public:
  explicit PolicyPanel(QWidget* parent = nullptr);

  /// Shows the record's code unless it is the code already shown (keeps edits).
  void showRecord(const EpisodeRecord& record);
  void setApplyEnabled(bool enabled);
  PolicyEditor* editor() const { return editor_; }

Q_SIGNALS:
  void applyRequested(const QString& code);

private:
  PolicyEditor* editor_ = nullptr;
  QLabel* origin_ = nullptr;
  QPushButton* apply_ = nullptr;
  std::string shown_;
};

} // namespace adarpg::widgets
