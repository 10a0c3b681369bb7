// Frame time of the annotation workbench's 3D view on a large part cloud (docs/annotation.md):
// the camera turning, a brush stroke and a drag of a box handle, driven by mouse events at 60
// a second as an operator's hand gives them; the figure is the time between the frames shown
// meanwhile (the GUI thread's work on each edit, the render thread's upload and draw, the
// read-back). Needs an X display with OpenGL 3.2 (run it under xvfb-run).
//
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/bench/adarpg-annotation-view-bench --points 200000 --json
#include "tests/AnnotationClouds.h" // the annotation suites' part: a 6 x 3 x 2 cm box's surface
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationView.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/measure/AnnotationDrag.h"
#include "widgets/views/VtkView.h"

#include "core/affordance/AnnotationSession.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSpinBox>
#include <QTest>
#include <QUndoStack>
#include <QTimer>
#include <QEventLoop>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

QJsonObject summary(const std::vector<double>& intervals) {
  std::vector<double> ms = intervals;
  if (ms.empty()) return {{"frames", 0}};
  std::sort(ms.begin(), ms.end());
  const auto at = [&](double q) { return ms[std::min(ms.size() - 1, std::size_t(q * double(ms.size() - 1) + 0.5))]; };
  double sum = 0;
  for (double v : ms) sum += v;
  return {{"frames", int(ms.size())},
          {"median_ms", at(0.5)},
          {"p95_ms", at(0.95)},
          {"mean_ms", sum / double(ms.size())},
          {"max_ms", ms.back()}};
}

/// Drives `steps` input steps, one every `everyMs` (as a hand moving the mouse), and returns the
/// time between the frames shown meanwhile: the frame time the operator sees. `end` runs after
/// the last step (a release).
std::vector<double> frameIntervals(VtkView* view, int steps, int everyMs, const std::function<void(int)>& step,
                                   const std::function<void()>& end) {
  std::vector<double> shown;
  QElapsedTimer clock;
  clock.start();
  const auto c = QObject::connect(view, &VtkView::frameShown,
                                  [&] { shown.push_back(double(clock.nsecsElapsed()) / 1e6); });
  int i = 0;
  QEventLoop loop;
  QTimer timer;
  timer.setInterval(everyMs);
  QObject::connect(&timer, &QTimer::timeout, [&] {
    if (i < steps) {
      step(i++);
      return;
    }
    timer.stop();
    loop.quit();
  });
  timer.start();
  loop.exec();
  QObject::disconnect(c);
  // The release, then until the view settles (the whole cloud drawn again): not counted.
  if (end) end();
  for (int n = view->frameCount(), quiet = 0; quiet < 20; ++quiet) {
    QTest::qWait(25);
    if (view->frameCount() != n) quiet = 0, n = view->frameCount();
  }
  std::vector<double> intervals;
  for (std::size_t k = 1; k < shown.size(); ++k) intervals.push_back(shown[k] - shown[k - 1]);
  return intervals;
}

} // namespace

int main(int argc, char** argv) {
  VtkView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QCommandLineParser p;
  p.setApplicationDescription("Frame time of the annotation view on a large cloud: camera, brush, box handle.");
  p.addHelpOption();
  p.addOptions({{"points", "Points in the cloud.", "N", "200000"},
                {"steps", "Mouse moves per interaction (60 a second).", "N", "90"},
                {"shot", "Save the view's last frame as a PNG.", "FILE"},
                {"view-width", "Width of the 3D view in pixels.", "N", "900"},
                {"view-height", "Height of the 3D view in pixels.", "N", "800"},
                {"max-frame-rate", "The view's frame-rate cap in Hz (0: none; the console's is 30).", "HZ", "30"},
                {"json", "Print one JSON object."}});
  p.process(app);
  const int points = p.value("points").toInt(), frames = std::max(2, p.value("steps").toInt());
  const QString reason = VtkView::glUnavailableReason();
  if (!reason.isEmpty() || points < 1024) {
    std::fprintf(stderr, "adarpg-annotation-view-bench: %s\n",
                 qPrintable(reason.isEmpty() ? QStringLiteral("--points must be at least 1024") : reason));
    return 2;
  }

  AnnotationWorkbench w;
  w.resize(1400, 1000);
  w.show();
  if (!QTest::qWaitForWindowExposed(&w)) return 2;
  VtkView* view = w.view()->vtkView();
  const double maxFrameRate = p.value("max-frame-rate").toDouble();
  view->setMaxFrameRate(maxFrameRate);
  // The 3D view at a set size, whatever the side panel takes: the frame time grows with its pixels.
  const QSize target(p.value("view-width").toInt(), p.value("view-height").toInt());
  w.resize(w.size() + (target - view->size()));
  QTest::qWait(200);
  QElapsedTimer openTimer;
  openTimer.start();
  if (!w.document()->openCloud(test::boxSurfaceCloud(std::size_t(points)), QStringLiteral("bench"))) return 2;
  if (!QTest::qWaitFor([&] { return view->renderNow(); }, 20000)) return 2;
  const double openMs = double(openTimer.nsecsElapsed()) / 1e6;

  QFile loadFile(QStringLiteral("/proc/loadavg"));
  const QString load = loadFile.open(QIODevice::ReadOnly) ? QString::fromLatin1(loadFile.readAll()).section(' ', 0, 0)
                                                          : QString();
  QJsonObject out{{"points", points},
                  {"load_average_1min", load},
                  {"steps", frames},
                  {"max_frame_rate_hz", maxFrameRate},
                  {"view", QStringLiteral("%1x%2").arg(view->width()).arg(view->height())},
                  {"gl_renderer", view->glRendererName()},
                  {"open_ms", openMs}};

  const int steps = frames; // input steps per interaction, 60 a second
  // The camera turning about the part: a drag beside the box.
  const QPoint corner(20, 20);
  QTest::mousePress(view, Qt::LeftButton, {}, corner);
  out["rotate"] = summary(frameIntervals(
      view, steps, 16, [&](int i) { QTest::mouseMove(view, corner + QPoint(3 * (i + 1), 0)); },
      [&] { QTest::mouseRelease(view, Qt::LeftButton, {}, corner + QPoint(3 * steps, 0)); }));

  // A brush stroke across the part: every mouse move forces points on and relabels.
  w.action("brushOn")->trigger();
  w.brushRadius()->setValue(12);
  const QPoint c = view->rect().center();
  const int span = view->height() / 4;
  const auto strokeAt = [&](int i) {
    const double s = double(i) / std::max(1, steps - 1);
    return QPoint(c.x() - span + int(2 * span * s), c.y() + int(0.3 * span * std::sin(6.0 * s)));
  };
  QTest::mousePress(view, Qt::LeftButton, {}, strokeAt(0));
  out["brush"] = summary(frameIntervals(
      view, steps, 16, [&](int i) { QTest::mouseMove(view, strokeAt(i)); },
      [&] { QTest::mouseRelease(view, Qt::LeftButton, {}, strokeAt(steps - 1)); }));
  w.action("brushOn")->trigger(); // off again
  out["brush_positives"] = int(w.document()->session().positives());

  // A face handle dragged outward: every step moves the face and relabels; the release is one
  // undo step.
  const HandleDrag drag = outwardDrag(*w.view());
  if (drag.face >= 0) {
    const int before = w.document()->undoStack()->count();
    const auto dragAt = [&](int i) { return (drag.at + drag.outward * double(i + 1)).toPoint(); };
    QTest::mousePress(view, Qt::LeftButton, {}, drag.at.toPoint());
    out["box_drag"] = summary(frameIntervals(
        view, steps, 16, [&](int i) { QTest::mouseMove(view, dragAt(i)); },
        [&] { QTest::mouseRelease(view, Qt::LeftButton, {}, dragAt(steps - 1)); }));
    out["box_drag_face"] = drag.face;
    out["box_drag_undo_steps"] = w.document()->undoStack()->count() - before;
  }

  if (p.isSet("shot")) view->grabImage().save(p.value("shot"));
  if (p.isSet("json")) {
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Compact).constData());
  } else {
    std::printf("%s\n", QJsonDocument(out).toJson(QJsonDocument::Indented).constData());
  }
  return 0;
}
