#pragma once
/// The policy code editor: a QPlainTextEdit with a line-number gutter, Python highlighting,
/// the cursor line shaded and, while the policy executes, the line of the current skill call
/// marked (so the skill-call list and the code can be read side by side), and the lines a
/// failed run blamed (a traceback, a sandbox refusal) marked with their message as tooltip.
#include "core/policy/PolicyRunner.h"

#include <QMap>
#include <QPlainTextEdit>

#include <vector>

namespace adarpg::widgets {

class PythonHighlighter;

class PolicyEditor : public QPlainTextEdit {
  Q_OBJECT
public:
  explicit PolicyEditor(QWidget* parent = nullptr);

  /// Marks 1-based `line` as the one executing; 0 removes the mark.
  void markExecutingLine(int line);
  int executingLine() const { return executingLine_; }

  /// Marks the lines of `issues` (those with a line) as errors, replacing earlier marks; the
  /// marks go when the text changes, as the lines they name may have moved.
  void setErrorMarks(const std::vector<PolicyIssue>& issues);
  /// The marked error lines (1-based, ascending) and the message of one (empty if unmarked).
  QList<int> errorLines() const { return errors_.keys(); }
  QString errorMessage(int line) const { return errors_.value(line); }
  /// The message of the error line under viewport position `y`, for the tooltip.
  QString errorMessageAt(int y) const;

  int gutterWidth() const;
  /// Paints the gutter; called by the gutter widget.
  void paintGutter(QPaintEvent* event);

protected:
  bool viewportEvent(QEvent* event) override;
  void changeEvent(QEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  void retranslate();
  void updateGutterWidth();
  void updateGutter(const QRect& rect, int dy);
  void updateSelections();

  QWidget* gutter_ = nullptr;
  PythonHighlighter* highlighter_ = nullptr;
  int executingLine_ = 0;
  QMap<int, QString> errors_; ///< line -> message(s)
  QString errorsFor_;         ///< the text the marks were made for
};

} // namespace adarpg::widgets
