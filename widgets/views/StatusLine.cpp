#include "widgets/views/StatusLine.h"

namespace adarpg::widgets {

StatusLine::StatusLine(const QString& objectName, int minimumWidth, QWidget* parent) : QLabel(parent) {
  setObjectName(objectName);
  setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  setMinimumWidth(minimumWidth);
}

void StatusLine::setLine(const QString& text) {
  setText(text);
  setToolTip(text);
}

} // namespace adarpg::widgets
