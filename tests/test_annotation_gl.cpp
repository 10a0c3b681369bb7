// Tier 3 (label "gl"): the annotation workbench's box widget with a live OpenGL view under an
// X server (Xvfb + llvmpipe), driven by the mouse as an operator drives it: a handle dragged,
// a face dragged, a face clicked; each is one undo step and undo puts the box (and the widget)
// back. Skipped without $DISPLAY.
#include "tests/AnnotationClouds.h"
#include "tests/GlTestMain.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxGeometry.h"
#include "widgets/annotate/AnnotationDocument.h"
#include "widgets/annotate/AnnotationView.h"
#include "widgets/annotate/AnnotationWorkbench.h"
#include "widgets/annotate/BoxFields.h"
#include "widgets/measure/AnnotationDrag.h"
#include "widgets/views/VtkView.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QTest>
#include <QUndoStack>

using namespace adarpg;
using namespace adarpg::widgets;

namespace {

constexpr int kSkipped = 77;   // ctest's SKIP_RETURN_CODE for this test
constexpr int kWaitMs = 60000; // llvmpipe shares 2 cores with whatever else runs

/// Presses at `from`, moves to `to` in steps as a hand does, and releases there.
void drag(QWidget* view, QPointF from, QPointF to) {
  QTest::mousePress(view, Qt::LeftButton, {}, from.toPoint());
  for (int k = 1; k <= 10; ++k) QTest::mouseMove(view, (from + (to - from) * (k / 10.0)).toPoint());
  QTest::mouseRelease(view, Qt::LeftButton, {}, to.toPoint());
}

} // namespace

class TestAnnotationGl : public QObject {
  Q_OBJECT

  std::unique_ptr<AnnotationWorkbench> w_;
  VtkView* view() const { return w_->view()->vtkView(); }
  AnnotationDocument* doc() const { return w_->document(); }
  const PartBox& box() const { return doc()->session().part().box; }

private Q_SLOTS:
  void init() {
    w_ = std::make_unique<AnnotationWorkbench>();
    w_->resize(1200, 800);
    w_->show();
    QVERIFY(QTest::qWaitForWindowExposed(w_.get()));
    w_->activateWindow(); // the undo key goes to the active window's shortcuts
    QVERIFY(QTest::qWaitForWindowActive(w_.get()));
    QVERIFY(view()->hasGl());
    QVERIFY(doc()->openCloud(test::boxSurfaceCloud(3000), "cloud"));
    // The widget answers picks once a frame has set the render window's size.
    QVERIFY(QTest::qWaitFor([&] { return view()->renderNow(); }, kWaitMs));
  }
  void cleanup() { w_.reset(); }

  void draggingAHandleResizesOneSideAndUndoPutsTheWidgetBack() {
    const PartBox before = box();
    const std::size_t positives = doc()->session().positives();
    const Eigen::Vector3f centre = doc()->session().annotation().centre;
    const HandleDrag h = outwardDrag(*w_->view());
    QVERIFY(h.face >= 0);
    const int axis = h.face / 2;
    drag(view(), h.at, h.at + 40 * h.outward);
    QTRY_COMPARE_WITH_TIMEOUT(doc()->undoStack()->count(), 1, kWaitMs);
    const PartBox after = box();
    // 40 pixels at the view's scale, along the face's normal as far as the screen shows it.
    const float metresPerPixel = 2 * w_->view()->camera().halfHeight / float(view()->height());
    const float grown = after.local.sizes()[axis] - before.local.sizes()[axis];
    QVERIFY2(grown > 10 * metresPerPixel, qPrintable(QString::number(grown)));
    for (int a = 0; a < 3; ++a)
      if (a != axis) QVERIFY(std::abs(after.local.sizes()[a] - before.local.sizes()[a]) < 1e-5f);
    QVERIFY(after.pose.linear().isApprox(before.pose.linear(), 1e-5f));
    QVERIFY(sameBox(w_->view()->shownBox(), after));
    // The labels followed the box: the part centre, pulled toward the box's, moved with it.
    QVERIFY((doc()->session().annotation().centre - centre).norm() > 1e-4f);

    QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(sameBox(box(), before, 1e-6f));
    QCOMPARE(doc()->session().positives(), positives);
    // The widget went back too: the handle is where it was, and the same drag does the same.
    drag(view(), h.at, h.at + 40 * h.outward);
    QTRY_COMPARE_WITH_TIMEOUT(doc()->undoStack()->index(), 1, kWaitMs);
    QVERIFY2(sameBox(box(), after, 1e-4f), "the second drag did not start from the restored widget");
  }

  void draggingAFaceTurnsTheBox() {
    const PartBox before = box();
    // A point of the +z face (facing the camera) between its handle and a corner.
    Eigen::Vector3f local = before.local.center();
    local.z() = before.local.max().z();
    local.x() = 0.5f * (local.x() + before.local.max().x());
    const QPointF at = w_->view()->camera().project(before.pose * local, view()->size());
    drag(view(), at, at + QPointF(0, 40));
    QTRY_COMPARE_WITH_TIMEOUT(doc()->undoStack()->count(), 1, kWaitMs);
    const PartBox after = box();
    QVERIFY((after.local.sizes() - before.local.sizes()).norm() < 1e-4f);
    const float turned = Eigen::AngleAxisf(after.pose.linear() * before.pose.linear().transpose()).angle();
    QVERIFY2(turned > 0.05f, qPrintable(QString::number(turned)));
    QCOMPARE(doc()->session().face(), 5); // the surface stays on its face
    QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(sameBox(box(), before, 1e-6f));
  }

  void clickingAFaceChoosesItAsTheSurface() {
    QCOMPARE(doc()->session().face(), 5);
    // The handle of a side face turned toward the camera (the centre of that face).
    const PartBox before = box();
    const AnnotationCamera& camera = w_->view()->camera();
    int face = -1;
    for (int f = 0; f < 4 && face < 0; ++f)
      if ((f % 2 ? 1.0f : -1.0f) * before.pose.linear().col(f / 2).dot(camera.back()) > 0.3f) face = f;
    QVERIFY(face >= 0);
    QTest::mouseClick(view(), Qt::LeftButton, {}, w_->view()->handlePosition(face).toPoint());
    QCOMPARE(doc()->session().face(), face);
    QCOMPARE(doc()->undoStack()->count(), 1);
    QTest::qWait(200); // whatever the widget makes of a click has arrived
    QCOMPARE(doc()->undoStack()->count(), 1);
    QVERIFY(sameBox(box(), before, 0.0f)); // a click does not move the box
    QTest::keyClick(w_.get(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc()->session().face(), 5);
  }

  void typedValuesMoveTheWidget() {
    QDoubleSpinBox* x = w_->boxFields()->field(0, 0);
    const PartBox before = box();
    x->setValue(x->value() + 10.0); // the centre 10 mm along the world's x
    QCOMPARE(doc()->undoStack()->count(), 1);
    const PartBox moved = box();
    QVERIFY(std::abs((moved.pose * moved.local.center() - before.pose * before.local.center()).x() - 0.010f) < 2e-4f);
    // The handle is now drawn (and picked) where the moved box has it.
    const HandleDrag h = outwardDrag(*w_->view());
    drag(view(), h.at, h.at + 30 * h.outward);
    QTRY_COMPARE_WITH_TIMEOUT(doc()->undoStack()->count(), 2, kWaitMs);
    QVERIFY(box().local.sizes()[h.face / 2] > moved.local.sizes()[h.face / 2] + 1e-4f);
  }
};

int main(int argc, char** argv) { return test::glTestMain<TestAnnotationGl>(argc, argv); }

#include "test_annotation_gl.moc"
