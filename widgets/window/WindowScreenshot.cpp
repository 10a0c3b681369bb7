#include "widgets/window/WindowScreenshot.h"

#include "widgets/views/VtkView.h"

#include <QCoreApplication>
#include <QEvent>
#include <QPixmap>
#include <QSaveFile>
#include <QWidget>

#include <utility>
#include <vector>

namespace adarpg::widgets {

QImage grabWindow(QWidget& window) {
  const auto settle = [] {
    // Let pending layout requests run first, so the picture shows the final layout.
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    QCoreApplication::processEvents();
  };
  // The 3D views draw on their own threads: have each draw what it holds now, at its size, so
  // the picture shows the current scene rather than the frame before the last change. Events
  // that arrived while they drew may move the layout again; then they draw once more.
  for (int round = 0; round < 3; ++round) {
    settle();
    std::vector<std::pair<VtkView*, QSize>> drawn;
    for (VtkView* view : window.findChildren<VtkView*>())
      if (view->hasGl() && view->isVisible() && view->renderNow()) drawn.emplace_back(view, view->size());
    settle();
    bool moved = false;
    for (const auto& [view, size] : drawn) moved = moved || view->size() != size;
    if (!moved) break;
  }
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
