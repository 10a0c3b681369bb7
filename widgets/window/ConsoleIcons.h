#pragma once
/// The console's own icons, SVG files embedded under ":/icons". Where Qt's SVG plugin is not
/// installed (libqt6svg6), an icon of the widget style stands in, so no action is left blank.
#include <QIcon>
#include <QStyle>

namespace adarpg::widgets {

/// ":/icons/<name>.svg", or `fallback` from `style` when it cannot be drawn.
QIcon consoleIcon(const QString& name, QStyle::StandardPixmap fallback, const QStyle* style);

/// The application's icon (window, task bar, desktop entry).
QIcon applicationIcon();

} // namespace adarpg::widgets
