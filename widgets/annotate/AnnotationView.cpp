#include "widgets/annotate/AnnotationView.h"
#include "widgets/views/VtkView.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxFit.h"
#include "core/affordance/BoxGeometry.h"

#include <QVBoxLayout>
#include <vtkActor.h>
#include <vtkBoxRepresentation.h>
#include <vtkBoxWidget2.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTransform.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <random>

namespace adarpg::widgets {
namespace {

/// Calls a function for the box widget's events (on the render thread).
class WidgetObserver : public vtkCommand {
public:
  static WidgetObserver* New() { return new WidgetObserver; }
  std::function<void(unsigned long)> onEvent;
  void Execute(vtkObject*, unsigned long event, void*) override {
    if (onEvent) onEvent(event);
  }
};

/// Corner k of boxCorners() is point kVtkCorner[k] of the box representation's hexahedron.
constexpr int kVtkCorner[8] = {0, 1, 3, 2, 4, 5, 7, 6};

// RGBA: VTK draws four-component colours as they are, without a converted copy per change.
constexpr unsigned char kPositive[4] = {230, 60, 40, 255}, kNegative[4] = {40, 90, 200, 255};

} // namespace

/// The render thread's side; touched only inside VtkView::change().
struct AnnotationView::Scene {
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkUnsignedCharArray> colours; ///< per point, rewritten in place on a label change
  vtkNew<vtkPolyDataMapper> cloudMapper;
  vtkNew<vtkActor> cloudActor;
  vtkNew<vtkPolyData> subset; ///< the same points and colours, fewer vertices: drawn while interacting
  vtkNew<vtkPolyDataMapper> subsetMapper;
  vtkNew<vtkActor> subsetActor;
  bool hasSubset = false, interacting = false;
  vtkNew<vtkPolyData> lines; ///< the radius circle and the centre's cross
  vtkNew<vtkPolyDataMapper> linesMapper;
  vtkNew<vtkActor> linesActor;
  vtkNew<vtkPolyData> face; ///< the surface face, translucent
  vtkNew<vtkPolyDataMapper> faceMapper;
  vtkNew<vtkActor> faceActor;
  vtkNew<vtkBoxRepresentation> boxRep;
  vtkNew<vtkBoxWidget2> boxWidget;
  vtkNew<WidgetObserver> observer;
  bool added = false;
  bool dragged = false; ///< the widget moved since the interaction started

  void setUp(vtkRenderer* r, AnnotationView* view);
  void showSubset(bool on) {
    subsetActor->SetVisibility(on && hasSubset);
    cloudActor->SetVisibility(!(on && hasSubset));
  }
  std::array<Eigen::Vector3d, 8> widgetCorners();
};

void AnnotationView::Scene::setUp(vtkRenderer* r, AnnotationView* view) {
  cloudMapper->SetInputData(cloud);
  cloudActor->SetMapper(cloudMapper);
  cloudActor->GetProperty()->SetPointSize(3);
  subsetMapper->SetInputData(subset);
  subsetActor->SetMapper(subsetMapper);
  subsetActor->GetProperty()->SetPointSize(4); // a tenth of the points, a little larger
  subsetActor->VisibilityOff();
  linesMapper->SetInputData(lines);
  linesActor->SetMapper(linesMapper);
  linesActor->GetProperty()->SetColor(0.95, 0.85, 0.2);
  linesActor->GetProperty()->SetLineWidth(2);
  faceMapper->SetInputData(face);
  faceActor->SetMapper(faceMapper);
  faceActor->GetProperty()->SetColor(1.0, 0.45, 0.1);
  faceActor->GetProperty()->SetOpacity(0.3);
  faceActor->PickableOff();
  r->AddActor(cloudActor);
  r->AddActor(subsetActor);
  r->AddActor(linesActor);
  r->AddActor(faceActor);
  r->SetBackground(0.12, 0.12, 0.14);

  // The camera is the workbench's (AnnotationCamera): no interactor style turns it; the
  // interactor feeds the box widget only.
  vtkRenderWindowInteractor* interactor = r->GetRenderWindow()->GetInteractor();
  interactor->SetInteractorStyle(nullptr);
  boxRep->SetPlaceFactor(1.0);
  boxRep->OutlineCursorWiresOff();
  boxRep->GetOutlineProperty()->SetColor(0.95, 0.85, 0.2);
  boxRep->GetOutlineProperty()->SetLineWidth(2);
  boxRep->GetSelectedOutlineProperty()->SetColor(1.0, 1.0, 0.6);
  boxRep->GetSelectedOutlineProperty()->SetLineWidth(2);
  boxRep->GetHandleProperty()->SetColor(0.95, 0.85, 0.2);
  boxRep->GetSelectedHandleProperty()->SetColor(1.0, 0.3, 0.3);
  boxRep->SetHandleSize(2 * boxRep->GetHandleSize()); // easier to take hold of
  boxWidget->SetInteractor(interactor);
  boxWidget->SetCurrentRenderer(r);
  boxWidget->SetRepresentation(boxRep);
  // Events come here on the render thread; the view hears of them on the GUI thread, where a
  // call queued for a view that has gone is dropped (and the view joins this thread before).
  observer->onEvent = [this, view](unsigned long event) {
    if (event == vtkCommand::StartInteractionEvent) {
      dragged = false;
      return;
    }
    if (event == vtkCommand::InteractionEvent) dragged = true;
    if (!dragged) return; // a press and release without motion moves nothing
    const bool finished = event == vtkCommand::EndInteractionEvent;
    QMetaObject::invokeMethod(
        view, [view, corners = widgetCorners(), finished] { view->fromWidget(corners, finished); },
        Qt::QueuedConnection);
  };
  for (unsigned long e :
       {vtkCommand::StartInteractionEvent, vtkCommand::InteractionEvent, vtkCommand::EndInteractionEvent})
    boxWidget->AddObserver(e, observer);
  added = true;
}

std::array<Eigen::Vector3d, 8> AnnotationView::Scene::widgetCorners() {
  vtkNew<vtkPolyData> pd;
  boxRep->GetPolyData(pd);
  std::array<Eigen::Vector3d, 8> corners;
  for (std::size_t k = 0; k < 8; ++k) pd->GetPoint(kVtkCorner[k], corners[k].data());
  return corners;
}

namespace {

struct Drawn {
  std::vector<std::uint8_t> labels;
  std::vector<Eigen::Vector3f> lineVerts; ///< pairs
  std::vector<Eigen::Vector3f> faceQuad;  ///< 4 or none
};

Drawn drawnOf(const AnnotationSession& s) {
  Drawn d;
  const auto& part = s.part();
  d.labels = part.labels;
  const auto c = boxCorners(part.box);
  const int face = s.face();
  if (face >= 0) {
    const int axis = face / 2, bit = 1 << axis, want = face % 2 ? bit : 0;
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
    // Lifted off the face a little, so that it shows over the points lying on it.
    const Eigen::Vector3f lift = 0.005f * part.box.local.sizes().norm() * part.surface.normal;
    for (int corner : {0, u, u | v, v}) d.faceQuad.push_back(c[std::size_t(corner | want)] + lift);
  }
  // The part centre and the labelling radius, in the surface plane.
  const Annotation& a = s.annotation();
  if (a.radius > 0) {
    const Eigen::Vector3f n = part.surface.normal;
    Eigen::Vector3f e1 = n.unitOrthogonal(), e2 = n.cross(e1);
    for (int k = 0; k < 48; ++k) {
      const float t0 = float(k) / 48 * 2 * float(M_PI), t1 = float(k + 1) / 48 * 2 * float(M_PI);
      d.lineVerts.push_back(a.centre + a.radius * (std::cos(t0) * e1 + std::sin(t0) * e2));
      d.lineVerts.push_back(a.centre + a.radius * (std::cos(t1) * e1 + std::sin(t1) * e2));
    }
    const float tick = a.radius * 0.15f;
    for (const Eigen::Vector3f& e : {e1, e2, n})
      d.lineVerts.push_back(a.centre - tick * e), d.lineVerts.push_back(a.centre + tick * e);
  }
  return d;
}

void setLines(vtkPolyData* lines, const std::vector<Eigen::Vector3f>& verts) {
  vtkNew<vtkPoints> lp;
  vtkNew<vtkCellArray> lc;
  for (std::size_t k = 0; k + 1 < verts.size(); k += 2) {
    const vtkIdType ids[2] = {lp->InsertNextPoint(verts[k].x(), verts[k].y(), verts[k].z()),
                              lp->InsertNextPoint(verts[k + 1].x(), verts[k + 1].y(), verts[k + 1].z())};
    lc->InsertNextCell(2, ids);
  }
  lines->SetPoints(lp);
  lines->SetLines(lc);
}

void setQuad(vtkPolyData* face, const std::vector<Eigen::Vector3f>& quad) {
  vtkNew<vtkPoints> fp;
  vtkNew<vtkCellArray> fc;
  if (quad.size() == 4) {
    vtkIdType ids[4];
    for (std::size_t k = 0; k < 4; ++k) ids[k] = fp->InsertNextPoint(quad[k].x(), quad[k].y(), quad[k].z());
    fc->InsertNextCell(4, ids);
  }
  face->SetPoints(fp);
  face->SetPolys(fc);
}

} // namespace

AnnotationView::AnnotationView(QWidget* parent) : QWidget(parent), scene_(std::make_shared<Scene>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new VtkView(this);
  view_->setMinimumSize(320, 240);
  layout->addWidget(view_);
  view_->change([s = scene_, self = this](vtkRenderer* r) { s->setUp(r, self); });
}

AnnotationView::~AnnotationView() {
  view_->shutdown();
  // The widget's observer refers to this view; nothing calls it once the thread has stopped.
  scene_->observer->onEvent = nullptr;
}

void AnnotationView::clear() {
  hasBox_ = false;
  points_ = 0;
  view_->change([s = scene_](vtkRenderer*) {
    s->cloud->Initialize();
    s->subset->Initialize();
    s->hasSubset = false;
    s->lines->Initialize();
    s->face->Initialize();
    s->boxWidget->Off();
  });
  view_->render();
}

void AnnotationView::setCloud(const PartCloud& cloud) {
  points_ = cloud.size();
  view_->change([s = scene_, points = cloud.points](vtkRenderer*) {
    const auto n = vtkIdType(points.size());
    vtkNew<vtkPoints> pts;
    pts->SetDataTypeToFloat();
    pts->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) pts->SetPoint(i, points[std::size_t(i)].data());
    // One vertex cell per point, as offsets and connectivity (no per-cell insertion).
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfValues(n + 1);
    connectivity->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) offsets->SetValue(i, i), connectivity->SetValue(i, i);
    offsets->SetValue(n, n);
    vtkNew<vtkCellArray> verts;
    verts->SetData(offsets, connectivity);
    s->colours->SetNumberOfComponents(4);
    s->colours->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i) s->colours->SetTypedTuple(i, kNegative);
    s->cloud->Initialize();
    s->cloud->SetPoints(pts);
    s->cloud->SetVerts(verts);
    s->cloud->GetPointData()->SetScalars(s->colours);
    // An even subset: every point has the same chance, whatever order the file had.
    s->subset->Initialize();
    s->hasSubset = std::size_t(n) > kInteractivePoints;
    if (s->hasSubset) {
      std::vector<vtkIdType> ids(static_cast<std::size_t>(n));
      std::iota(ids.begin(), ids.end(), vtkIdType(0));
      std::mt19937 g(1);
      std::shuffle(ids.begin(), ids.end(), g);
      ids.resize(kInteractivePoints);
      std::sort(ids.begin(), ids.end());
      const auto m = vtkIdType(ids.size());
      vtkNew<vtkIdTypeArray> subOffsets, subIds;
      subOffsets->SetNumberOfValues(m + 1);
      subIds->SetNumberOfValues(m);
      for (vtkIdType i = 0; i < m; ++i) subOffsets->SetValue(i, i), subIds->SetValue(i, ids[std::size_t(i)]);
      subOffsets->SetValue(m, m);
      vtkNew<vtkCellArray> subVerts;
      subVerts->SetData(subOffsets, subIds);
      s->subset->SetPoints(pts);
      s->subset->SetVerts(subVerts);
      s->subset->GetPointData()->SetScalars(s->colours);
    }
    s->showSubset(s->interacting);
  });
}

void AnnotationView::setInteracting(bool interacting) {
  if (interacting == interacting_) return;
  interacting_ = interacting;
  view_->change([s = scene_, interacting](vtkRenderer*) {
    s->interacting = interacting;
    s->showSubset(interacting);
  });
  view_->render();
}

void AnnotationView::showSession(const AnnotationSession& session) {
  if (points_ != session.part().cloud.size()) setCloud(session.part().cloud);
  view_->change([s = scene_, d = drawnOf(session)](vtkRenderer*) {
    const vtkIdType n = s->colours->GetNumberOfTuples();
    unsigned char* rgb = s->colours->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) {
      const unsigned char* c = std::size_t(i) < d.labels.size() && d.labels[std::size_t(i)] ? kPositive : kNegative;
      std::copy(c, c + 4, rgb + 4 * i);
    }
    s->colours->Modified();
    setLines(s->lines, d.lineVerts);
    setQuad(s->face, d.faceQuad);
  });
  if (!hasBox_ || !sameBox(session.part().box, box_, 0.0f)) {
    box_ = session.part().box;
    hasBox_ = true;
    placeWidget();
  }
  applyCamera();
}

void AnnotationView::placeWidget() {
  std::array<double, 6> bounds;
  for (std::size_t a = 0; a < 3; ++a)
    bounds[2 * a] = box_.local.min()[int(a)], bounds[2 * a + 1] = box_.local.max()[int(a)];
  const Eigen::Matrix4d pose = box_.pose.matrix().cast<double>();
  view_->change([s = scene_, pose, bounds](vtkRenderer*) mutable {
    // The widget's transform is relative to the bounds it was placed at: the box's own frame.
    s->boxRep->PlaceWidget(bounds.data());
    vtkNew<vtkTransform> t;
    const Eigen::Matrix4d rowMajor = pose.transpose();
    t->SetMatrix(rowMajor.data());
    s->boxRep->SetTransform(t);
    s->boxWidget->On();
  });
}

void AnnotationView::fromWidget(const std::array<Eigen::Vector3d, 8>& corners, bool finished) {
  if (!hasBox_) return;
  box_ = boxFromCorners(corners, box_);
  if (finished)
    Q_EMIT boxDropped(box_);
  else
    Q_EMIT boxDragged(box_);
}

QPointF AnnotationView::handlePosition(int handle) const {
  Eigen::Vector3f local = box_.local.center();
  if (handle >= 0 && handle < kBoxFaces)
    local[handle / 2] = handle % 2 ? box_.local.max()[handle / 2] : box_.local.min()[handle / 2];
  return camera_.project(box_.pose * local, view_->size());
}

bool AnnotationView::hitsBox(const QPointF& pixel) const {
  if (!hasBox_) return false;
  // A few pixels around the box count: the handles stand out of its faces.
  const float margin = 8.0f * 2 * camera_.halfHeight / float(std::max(1, view_->height()));
  PartBox grown = box_;
  grown.local.min().array() -= margin;
  grown.local.max().array() += margin;
  const auto [origin, direction] = camera_.ray(pixel, view_->size());
  return pickBoxFace(grown, origin, direction) >= 0;
}

void AnnotationView::applyCamera() {
  view_->change([c = camera_](vtkRenderer* r) {
    vtkCamera* cam = r->GetActiveCamera();
    const Eigen::Vector3d f = c.focal.cast<double>(),
                          eye = f + double(AnnotationCamera::kEyeDistance) * c.back().cast<double>(),
                          up = c.up().cast<double>();
    cam->ParallelProjectionOn();
    cam->SetFocalPoint(f.data());
    cam->SetPosition(eye.data());
    cam->SetViewUp(up.data());
    cam->SetParallelScale(c.halfHeight);
    cam->SetClippingRange(0.01, 10);
  });
  view_->render();
}

} // namespace adarpg::widgets
