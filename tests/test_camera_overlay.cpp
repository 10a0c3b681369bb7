// Tier 2: the camera overlay's proposal boxes, offscreen: the chosen box solid and labelled,
// the other proposals faint and suppressed where they mostly cover a box drawn before them,
// every one of them drawn (and labelled) with Show all proposal boxes, from the view's menu.
#include "core/geometry/BoxSuppression.h"
#include "widgets/views/CameraView.h"

#include <QAction>
#include <QMenu>
#include <QTest>
#include <QTimer>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kW = 320, kH = 240;

Box box(double x0, double y0, double x1, double y1, double score, const char* phrase) {
  Box b;
  b.x0 = x0, b.y0 = y0, b.x1 = x1, b.y1 = y1, b.score = score, b.phrase = phrase;
  return b;
}

/// A grey frame and five proposals: the chosen cap (first), a higher-scoring box over it
/// (IoU 0.68), a lid elsewhere, a box mostly over the lid (IoU 0.64) and one that touches the
/// cap's box only a little (IoU 0.14).
EpisodeRecord proposals() {
  EpisodeRecord r;
  r.frame.width = kW;
  r.frame.height = kH;
  r.frame.rgb.assign(std::size_t(kW) * kH * 3, 128);
  r.boxes = {box(40, 40, 120, 120, 0.62, "cap"), box(50, 50, 130, 130, 0.91, "cap"),
             box(200, 60, 280, 140, 0.55, "lid"), box(205, 70, 285, 145, 0.40, "lid"),
             box(100, 100, 160, 170, 0.30, "bottle")};
  return r;
}

/// The view's pixel at image point (u, v).
QColor pixelAt(const QImage& shot, const CameraView& view, double u, double v) {
  const QRectF r = view.imageRect();
  const QPoint p(int(r.left() + u * r.width() / kW), int(r.top() + v * r.height() / kH));
  return shot.pixelColor(p);
}

} // namespace

class TestCameraOverlay : public QObject {
  Q_OBJECT
private Q_SLOTS:
  void suppressionKeepsTheChosenBoxFirst() {
    const EpisodeRecord r = proposals();
    QVERIFY(boxIou(r.boxes[0], r.boxes[1]) > 0.5);
    QVERIFY(boxIou(r.boxes[2], r.boxes[3]) > 0.5);
    QVERIFY(boxIou(r.boxes[0], r.boxes[4]) < 0.5);
    QCOMPARE(boxIou(r.boxes[0], r.boxes[0]), 1.0);
    QCOMPARE(boxIou(r.boxes[0], box(0, 0, 0, 0, 1, "")), 0.0);
    // The chosen box first although box 1 scores higher; box 1 and box 3 suppressed.
    QCOMPARE(suppressOverlappingBoxes(r.boxes, 0.5), (std::vector<std::size_t>{0, 2, 4}));
    // A threshold above every overlap keeps them all, the rest by score.
    QCOMPARE(suppressOverlappingBoxes(r.boxes, 0.9), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    QVERIFY(suppressOverlappingBoxes({}, 0.5).empty());
  }

  void theChosenBoxStandsOutAndOverlapsAreSuppressed() {
    CameraView view;
    view.resize(kW * 2, kH * 2);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showRecord(proposals());
    QCOMPARE(view.boxCount(), 5);

    const auto drawn = view.drawnBoxes();
    QCOMPARE(int(drawn.size()), 3);
    QCOMPARE(drawn[0].index, 0);
    QVERIFY(drawn[0].chosen && drawn[0].labelled);
    QCOMPARE(drawn[0].pen.style(), Qt::SolidLine);
    for (std::size_t i = 1; i < drawn.size(); ++i) {
      QVERIFY(!drawn[i].chosen && !drawn[i].labelled);
      QCOMPARE(drawn[i].pen.style(), Qt::DashLine);
      QVERIFY(drawn[i].pen.color().alpha() < drawn[0].pen.color().alpha());
      QVERIFY(drawn[i].pen.widthF() < drawn[0].pen.widthF());
    }
    QCOMPARE(drawn[1].index, 2);
    QCOMPARE(drawn[2].index, 4);

    // On screen: the chosen outline in the full box colour; a faint one blended into the image
    // (never the full colour anywhere along its edge); a suppressed one not drawn at all.
    const QImage shot = view.grab().toImage();
    const QColor chosen = pixelAt(shot, view, 40, 80);
    QCOMPARE(chosen, drawn[0].pen.color());
    int fullColour = 0, tinted = 0;
    for (int v = 62; v < 138; ++v) {
      const QColor c = pixelAt(shot, view, 200, v);
      fullColour += c == drawn[0].pen.color();
      tinted += c.red() > 140 && c.blue() < 110;
    }
    QCOMPARE(fullColour, 0);
    QVERIFY2(tinted > 10, qPrintable(QString::number(tinted)));
    for (int v = 75; v < 140; ++v) QCOMPARE(pixelAt(shot, view, 285 - 0.25, v), QColor(128, 128, 128));
  }

  void showAllDrawsAndLabelsEveryProposal() {
    CameraView view;
    view.resize(kW * 2, kH * 2);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.showRecord(proposals());
    QAction* all = view.showAllBoxesAction();
    QVERIFY(all->isCheckable() && !all->isChecked());
    // The toggle is in the view's menu, which a right click without a drag opens.
    bool offered = false;
    QTimer::singleShot(200, &view, [&] {
      if (auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget())) {
        offered = menu->actions().contains(all);
        menu->close();
      }
    });
    const QPoint at = view.rect().center();
    QTest::mousePress(&view, Qt::RightButton, {}, at);
    QTest::mouseRelease(&view, Qt::RightButton, {}, at);
    QVERIFY(offered);
    QCOMPARE(int(view.drawnBoxes().size()), 3); // a click on the menu's background changed nothing

    all->trigger();
    const auto drawn = view.drawnBoxes();
    QCOMPARE(int(drawn.size()), 5);
    for (const auto& d : drawn) QVERIFY(d.labelled);
    QVERIFY(drawn[0].chosen);
    QCOMPARE(view.drawnBoxes()[0].pen.style(), Qt::SolidLine);
    const QImage shot = view.grab().toImage();
    bool suppressedShows = false;
    for (int v = 75; v < 140; ++v) suppressedShows |= pixelAt(shot, view, 285 - 0.25, v) != QColor(128, 128, 128);
    QVERIFY(suppressedShows);
  }
};

QTEST_MAIN(TestCameraOverlay)
#include "test_camera_overlay.moc"
