#pragma once
/// The policy code editor: a QPlainTextEdit with a line-number gutter, Python highlighting,
/// the cursor line shaded and, while the policy executes, the line of the current skill call
/// marked (so the skill-call list and the code can be read side by side).
#include <QPlainTextEdit>

namespace adarpg::widgets {

class PythonHighlighter;

class PolicyEditor : public QPlainTextEdit {
  Q_OBJECT
public:
  explicit PolicyEditor(QWidget* parent = nullptr);

  /// Marks 1-based `line` as the one executing; 0 removes the mark.
  void markExecutingLine(int line);
  int executingLine() const { return executingLine_; }

  int gutterWidth() const;
  /// Paints the gutter; called by the gutter widget.
  void paintGutter(QPaintEvent* event);

protected:
  void resizeEvent(QResizeEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  void updateGutterWidth();
  void updateGutter(const QRect& rect, int dy);
  void updateSelections();

  QWidget* gutter_ = nullptr;
  PythonHighlighter* highlighter_ = nullptr;
  int executingLine_ = 0;
};

} // namespace adarpg::widgets
