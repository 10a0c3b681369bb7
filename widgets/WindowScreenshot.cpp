#include "WindowScreenshot.h"

#include "VtkView.h"

#include <QCoreApplication>
#include <QEvent>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

namespace adarpg::widgets {

QImage grabWindow(QWidget& window) {
  // Let pending layout requests run first, so the picture shows the final layout.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  QCoreApplication::processEvents();
  // The 3D views draw on their own threads: have each draw what it holds now, so the
  // picture shows the current scene rather than the frame before the last change.
  for (VtkView* view : window.findChildren<VtkView*>())
    if (view->hasGl() && view->isVisible()) view->renderNow();
  return window.grab().toImage();
}

bool saveWindowScreenshot(QWidget& window, const QString& path, QString* error) {
  const QImage shot = grabWindow(window);
  QSaveFile file(path); // atomic: a reader never sees a half-written PNG
  if (!file.open(QIODevice::WriteOnly) || !shot.save(&file, "PNG") || !file.commit()) {
    if (error) *error = QStringLiteral("cannot write %1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

} // namespace adarpg::widgets
