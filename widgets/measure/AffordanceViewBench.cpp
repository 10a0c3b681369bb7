#include "widgets/measure/AffordanceViewBench.h"

#include "widgets/views/AffordanceView.h"
#include "widgets/views/VtkView.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTest>

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace adarpg::widgets {

QJsonObject benchAffordanceView(int points, int frames) {
  const QString reason = VtkView::glUnavailableReason();
  if (!reason.isEmpty()) return {{"error", reason}};
  AffordanceView view;
  view.resize(800, 600);
  view.show();
  if (!QTest::qWaitForWindowExposed(&view)) return {{"error", "the window was never exposed"}};

  // A cap-like part: a disc of points with a score that falls off from one rim.
  PartCloud cloud;
  std::vector<float> scores;
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  for (int i = 0; i < points; ++i) {
    const float r = 0.03f * std::sqrt(u(rng)), a = 6.2831853f * u(rng);
    cloud.points.emplace_back(0.5f + r * std::cos(a), r * std::sin(a), 0.2f + 0.002f * u(rng));
    cloud.normals.emplace_back(0.f, 0.f, 1.f);
    scores.push_back(std::clamp(0.5f + 0.5f * std::cos(a), 0.f, 1.f));
  }
  Pose grasp;
  grasp.position = {0.53, 0.0, 0.2};
  view.showPart(cloud, scores, grasp);
  // The GL window inside is exposed (and its context made) after the top-level window; the
  // first frame uploads the buffers and is not counted.
  if (!QTest::qWaitFor([&] { return view.view()->renderNow(); }, 10000))
    return {{"error", "the 3D view was never exposed"}};

  const QString rendererName = view.view()->glRendererName();
  std::vector<double> ms;
  for (int f = 0; f < frames; ++f) {
    view.view()->change([](vtkRenderer* r) { r->GetActiveCamera()->Azimuth(2.0); });
    QElapsedTimer t;
    t.start();
    view.view()->renderNow(); // renders, waits for the GL to finish (glFinish) and shows it
    ms.push_back(t.nsecsElapsed() / 1e6);
    QCoreApplication::processEvents();
  }
  std::vector<double> sorted = ms;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (double v : ms) sum += v;
  return {{"points", points},
          {"frames", frames},
          {"mean_ms", sum / std::max<std::size_t>(1, ms.size())},
          {"median_ms", sorted.empty() ? 0.0 : sorted[sorted.size() / 2]},
          {"max_ms", sorted.empty() ? 0.0 : sorted.back()},
          {"gl_renderer", rendererName}};
}

} // namespace adarpg::widgets
