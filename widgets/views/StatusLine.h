#pragma once
/// The one-line status under a view (the scene's time, the part cloud's counts, where the code
/// came from) and in the window's status bar (the verdict, the backends). Its text changes as an
/// episode runs, so its length must not size the dock or the window it sits in: a longer line
/// once widened its dock, squeezed the next one to its minimum and made the window lay out and
/// repaint every panel, and the status bar's backends line made the window wider than the
/// screen's 1440 pixels. It asks for a fixed minimum width instead; where the line does not fit
/// it is drawn cut with an ellipsis (text() stays the whole line), and its tool tip is the whole
/// line.
#include <QLabel>

namespace adarpg::widgets {

class StatusLine : public QLabel {
public:
  StatusLine(const QString& objectName, int minimumWidth, QWidget* parent);
  /// Shows `text` (and the same as the tool tip).
  void setLine(const QString& text);
  QSize minimumSizeHint() const override;

protected:
  void paintEvent(QPaintEvent* event) override;
};

} // namespace adarpg::widgets
