#pragma once
/// The policy panel: the code the reasoner wrote, editable, a button that makes the edited
/// code the one the execute stage runs, and one that puts the generated code back in the editor
/// (an edit like any other: Ctrl+Z takes it back). The lines a failed run blamed are marked.
#include "core/episode/Episode.h"

#include <QWidget>

class QPushButton;

namespace adarpg::widgets {

class StatusLine;
class PolicyEditor;

class PolicyPanel : public QWidget {
  Q_OBJECT
public:
  explicit PolicyPanel(QWidget* parent = nullptr);

  /// Shows the record's code unless it is the code already shown (keeps edits).
  void showRecord(const EpisodeRecord& record);
  void setApplyEnabled(bool enabled);
  PolicyEditor* editor() const { return editor_; }
  /// The latest code the reasoner (or a policy file) gave, which Revert restores; empty before any.
  QString generatedCode() const { return QString::fromStdString(generated_); }
  /// Replaces the editor's text with generatedCode(), undoably.
  void revertToGenerated();

Q_SIGNALS:
  void applyRequested(const QString& code);

protected:
  void changeEvent(QEvent* event) override;

private:
  void retranslate();
  PolicyEditor* editor_ = nullptr;
  StatusLine* origin_ = nullptr;
  QPushButton* apply_ = nullptr;
  QPushButton* revert_ = nullptr;
  std::string shown_;
  std::string generated_;
  std::string codeSource_, policyBackend_; ///< of the record shown, for the origin label
  void updateRevert();
};

} // namespace adarpg::widgets
