#pragma once
/// The one-line status under a view (the scene's time, the part cloud's counts, where the code
/// came from). Its text changes as an episode runs, so its length must not size the dock it
/// sits in: a longer line once widened its dock, squeezed the next one to its minimum and made
/// the window lay out and repaint every panel. It asks for a fixed minimum width instead; where
/// the line does not fit it is cut, and its tool tip is the whole line.
#include <QLabel>

namespace adarpg::widgets {

class StatusLine : public QLabel {
public:
  StatusLine(const QString& objectName, int minimumWidth, QWidget* parent);
  /// Shows `text` (and the same as the tool tip).
  void setLine(const QString& text);
};

} // namespace adarpg::widgets
