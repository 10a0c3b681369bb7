#include "widgets/window/ConsoleIcons.h"

#include <QImageReader>

namespace adarpg::widgets {
namespace {

bool svgDrawable() {
  static const bool drawable = QImageReader::supportedImageFormats().contains("svg");
  return drawable;
}

} // namespace

QIcon consoleIcon(const QString& name, QStyle::StandardPixmap fallback, const QStyle* style) {
  if (svgDrawable()) return QIcon(QStringLiteral(":/icons/%1.svg").arg(name));
  return style ? style->standardIcon(fallback) : QIcon();
}

QIcon applicationIcon() { return svgDrawable() ? QIcon(QStringLiteral(":/icons/adarpg-console.svg")) : QIcon(); }

} // namespace adarpg::widgets
