// Tier 2: the camera view's depth image, offscreen: colour-mapped depth with a scale, pixels
// without depth drawn as missing (never as a depth), the overlays on both images, the switch.
#include "widgets/panels/CameraPanel.h"
#include "widgets/views/CameraView.h"
#include "widgets/views/DepthColouring.h"

#include <QAction>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <limits>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kW = 64, kH = 48;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Depth rising left to right from 0.5 m to 1.5 m, with no reading (NaN) in the block
/// x 8..23, y 8..23, an infinite one at (40, 30) and a zero at (41, 30).
EpisodeRecord syntheticRecord() {
  EpisodeRecord r;
  Frame& f = r.frame;
  f.width = kW;
  f.height = kH;
  f.rgb.assign(std::size_t(kW) * kH * 3, 200);
  f.depth.resize(std::size_t(kW) * kH);
  for (int v = 0; v < kH; ++v)
    for (int u = 0; u < kW; ++u) f.depth[std::size_t(v) * kW + u] = 0.5f + float(u) / (kW - 1);
  for (int v = 8; v < 24; ++v)
    for (int u = 8; u < 24; ++u) f.depth[std::size_t(v) * kW + u] = kNaN;
  f.depth[std::size_t(30) * kW + 40] = std::numeric_limits<float>::infinity();
  f.depth[std::size_t(30) * kW + 41] = 0.f;
  f.K.fx = f.K.fy = 60;
  f.K.cx = kW / 2.0;
  f.K.cy = kH / 2.0;
  // A mask over the right half, where every pixel has depth.
  r.mask.width = kW;
  r.mask.height = kH;
  r.mask.data.assign(std::size_t(kW) * kH, 0);
  for (int v = 30; v < 44; ++v)
    for (int u = 44; u < 60; ++u) r.mask.data[std::size_t(v) * kW + u] = 1;
  Box b;
  b.x0 = 44;
  b.y0 = 30;
  b.x1 = 60;
  b.y1 = 44;
  b.phrase = "cap";
  b.score = 0.9;
  r.boxes.push_back(b);
  return r;
}

bool isMissingColour(QRgb c) {
  return c == DepthColouring::missingDark().rgb() || c == DepthColouring::missingLight().rgb();
}

} // namespace

class TestCameraDepth : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void colouringMarksMissingDepth() {
    const EpisodeRecord r = syntheticRecord();
    const DepthColouring c = colourDepth(r.frame.depth, kW, kH);
    QVERIFY(!c.image.isNull());
    QCOMPARE(c.missing, 16 * 16 + 2);
    QCOMPARE(c.valid, kW * kH - c.missing);
    QCOMPARE(c.nearM, 0.5f);
    QCOMPARE(c.farM, 1.5f);
    // Every pixel without a reading is a checkerboard grey, and every pixel with one is not.
    for (int v = 0; v < kH; ++v)
      for (int u = 0; u < kW; ++u) {
        const bool valid = DepthColouring::isValid(r.frame.depth[std::size_t(v) * kW + u]);
        QVERIFY2(isMissingColour(c.image.pixel(u, v)) != valid, qPrintable(QStringLiteral("pixel %1,%2").arg(u).arg(v)));
      }
    // Both greys appear: it is a pattern, not a flat colour that could pass for a depth.
    QVERIFY(c.image.pixel(8, 8) != c.image.pixel(12, 8));
    // Near and far take the colour map's two ends, and they differ.
    QCOMPARE(QColor(c.image.pixel(0, 0)), c.colourOf(0.5f));
    QCOMPARE(QColor(c.image.pixel(kW - 1, 0)), c.colourOf(1.5f));
    QVERIFY(c.colourOf(0.5f) != c.colourOf(1.5f));
    // A size that does not match is refused, not read out of bounds.
    QVERIFY(colourDepth(r.frame.depth, kW + 1, kH).image.isNull());
  }

  void allMissingDepthHasNoRange() {
    const std::vector<float> none(std::size_t(kW) * kH, kNaN);
    const DepthColouring c = colourDepth(none, kW, kH);
    QCOMPARE(c.valid, 0);
    QCOMPARE(c.missing, kW * kH);
    QVERIFY(isMissingColour(c.image.pixel(kW / 2, kH / 2)));
  }

  void depthViewShowsMissingAndOverlays() {
    CameraPanel panel;
    panel.resize(kW * 8 + 40, kH * 8 + 60);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    CameraView* view = panel.view();
    view->showRecord(syntheticRecord());
    QVERIFY(view->hasDepth());

    QSignalSpy switched(view, &CameraView::channelChanged);
    panel.depthAction()->trigger();
    QCOMPARE(view->channel(), CameraView::Channel::Depth);
    QCOMPARE(switched.count(), 1);
    QVERIFY(panel.depthAction()->isChecked() && !panel.rgbAction()->isChecked());

    const QImage shot = view->grab().toImage();
    const QRectF target = view->imageRect();
    const auto at = [&](double u, double v) {
      const QPointF p(target.left() + (u + 0.5) * target.width() / kW, target.top() + (v + 0.5) * target.height() / kH);
      return shot.pixel(p.toPoint());
    };
    // Inside the NaN block: the missing pattern; readings: the colour map.
    QVERIFY(isMissingColour(at(15, 15)));
    QVERIFY(!isMissingColour(at(30, 15)));
    QCOMPARE(QColor(at(30, 15)), view->depth().colourOf(view->depthAt(QPointF(30.5, 15.5))));
    QVERIFY(std::isnan(view->depthAt(QPointF(15.5, 15.5))));
    QVERIFY(std::isnan(view->depthAt(QPointF(40.5, 30.5)))); // infinite: no reading
    QVERIFY(std::isnan(view->depthAt(QPointF(41.5, 30.5)))); // zero: no reading
    QCOMPARE(view->depthAt(QPointF(0.5, 0.5)), 0.5f);
    // The mask is tinted over the depth image: a masked pixel is not the plain colour map.
    const QColor plain = view->depth().colourOf(view->depthAt(QPointF(46.5, 36.5)));
    QVERIFY(QColor(at(46, 36)) != plain);

    // Back to RGB: the camera image (flat 200 grey) with the same overlays, no checkerboard.
    panel.rgbAction()->trigger();
    QCOMPARE(view->channel(), CameraView::Channel::Rgb);
    const QImage rgb = view->grab().toImage();
    const QPointF p(target.left() + 15.5 * target.width() / kW, target.top() + 15.5 * target.height() / kH);
    QCOMPARE(QColor(rgb.pixel(p.toPoint())), QColor(200, 200, 200));
  }
};

QTEST_MAIN(TestCameraDepth)
#include "test_camera_depth.moc"
