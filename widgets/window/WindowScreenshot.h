#pragma once
/// A picture of a whole window, GL views included, as `adarpg-console --screenshot` saves it.
#include <QImage>
#include <QString>

class QWidget;

namespace adarpg::widgets {

/// Lets pending layout requests run, has every visible 3D view draw its current scene, then
/// grabs `window`.
QImage grabWindow(QWidget& window);

/// Saves grabWindow(window) as a PNG at `path`, atomically. On failure returns false and
/// says why in `error`, naming the file.
bool saveWindowScreenshot(QWidget& window, const QString& path, QString* error);

} // namespace adarpg::widgets
