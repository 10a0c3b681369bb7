#include "widgets/views/StatusLine.h"

#include <QPainter>
#include <QStyle>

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

QSize StatusLine::minimumSizeHint() const { return {minimumWidth(), QLabel::minimumSizeHint().height()}; }

void StatusLine::paintEvent(QPaintEvent*) {
  QPainter p(this);
  const QRect r = contentsRect();
  const QString shown = fontMetrics().elidedText(text(), Qt::ElideRight, r.width());
  style()->drawItemText(&p, r, int(alignment()), palette(), isEnabled(), shown, foregroundRole());
}

} // namespace adarpg::widgets
