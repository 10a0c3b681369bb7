#include "widgets/annotate/AnnotationView.h"
#include "widgets/views/VtkView.h"

#include "core/affordance/AnnotationSession.h"
#include "core/affordance/BoxFit.h"

#include <QVBoxLayout>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>

namespace adarpg::widgets {

/// The render thread's side; touched only inside VtkView::change().
struct AnnotationView::Scene {
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPolyDataMapper> cloudMapper;
  vtkNew<vtkActor> cloudActor;
  vtkNew<vtkPolyData> lines; ///< box edges, the radius circle
  vtkNew<vtkPolyDataMapper> linesMapper;
  vtkNew<vtkActor> linesActor;
  vtkNew<vtkPolyData> face; ///< the surface face, translucent
  vtkNew<vtkPolyDataMapper> faceMapper;
  vtkNew<vtkActor> faceActor;
  bool added = false;
};

namespace {

struct Drawn {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint8_t> labels;
  std::vector<Eigen::Vector3f> lineVerts; ///< pairs
  std::vector<Eigen::Vector3f> faceQuad;  ///< 4 or none
};

Drawn drawnOf(const AnnotationSession& s) {
  Drawn d;
  const auto& part = s.part();
  d.points = part.cloud.points;
  d.labels = part.labels;
  const PartBox& b = part.box;
  Eigen::Vector3f c[8];
  for (int k = 0; k < 8; ++k)
    c[k] = b.pose * Eigen::Vector3f(k & 1 ? b.local.max().x() : b.local.min().x(),
                                    k & 2 ? b.local.max().y() : b.local.min().y(),
                                    k & 4 ? b.local.max().z() : b.local.min().z());
  for (int k = 0; k < 8; ++k)
    for (int bit : {1, 2, 4})
      if (!(k & bit)) d.lineVerts.push_back(c[k]), d.lineVerts.push_back(c[k | bit]);
  const int face = s.face();
  if (face >= 0) {
    const int axis = face / 2, bit = 1 << axis, want = face % 2 ? bit : 0;
    const int u = 1 << ((axis + 1) % 3), v = 1 << ((axis + 2) % 3);
    for (int corner : {0, u, u | v, v}) d.faceQuad.push_back(c[corner | want]);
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

} // namespace

AnnotationView::AnnotationView(QWidget* parent) : QWidget(parent), scene_(std::make_shared<Scene>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  view_ = new VtkView(this);
  view_->setMinimumSize(320, 240);
  layout->addWidget(view_);
}

AnnotationView::~AnnotationView() { view_->shutdown(); }

void AnnotationView::clear() {
  view_->change([s = scene_](vtkRenderer*) {
    s->cloud->Initialize();
    s->lines->Initialize();
    s->face->Initialize();
  });
  view_->render();
}

void AnnotationView::showSession(const AnnotationSession& session) {
  view_->change([s = scene_, d = drawnOf(session)](vtkRenderer* r) {
    if (!s->added) {
      s->cloudMapper->SetInputData(s->cloud);
      s->cloudActor->SetMapper(s->cloudMapper);
      s->cloudActor->GetProperty()->SetPointSize(3);
      s->linesMapper->SetInputData(s->lines);
      s->linesActor->SetMapper(s->linesMapper);
      s->linesActor->GetProperty()->SetColor(0.95, 0.85, 0.2);
      s->linesActor->GetProperty()->SetLineWidth(2);
      s->faceMapper->SetInputData(s->face);
      s->faceActor->SetMapper(s->faceMapper);
      s->faceActor->GetProperty()->SetColor(1.0, 0.45, 0.1);
      s->faceActor->GetProperty()->SetOpacity(0.3);
      r->AddActor(s->cloudActor);
      r->AddActor(s->linesActor);
      r->AddActor(s->faceActor);
      r->SetBackground(0.12, 0.12, 0.14);
      s->added = true;
    }
    vtkNew<vtkPoints> pts;
    vtkNew<vtkUnsignedCharArray> rgb;
    vtkNew<vtkCellArray> verts;
    rgb->SetNumberOfComponents(3);
    const auto n = vtkIdType(d.points.size());
    pts->SetNumberOfPoints(n);
    rgb->SetNumberOfTuples(n);
    verts->AllocateEstimate(n, 1);
    for (vtkIdType i = 0; i < n; ++i) {
      pts->SetPoint(i, d.points[std::size_t(i)].x(), d.points[std::size_t(i)].y(), d.points[std::size_t(i)].z());
      const bool on = std::size_t(i) < d.labels.size() && d.labels[std::size_t(i)];
      const unsigned char c[3] = {on ? (unsigned char)230 : (unsigned char)40,
                                  on ? (unsigned char)60 : (unsigned char)90,
                                  on ? (unsigned char)40 : (unsigned char)200};
      rgb->SetTypedTuple(i, c);
      verts->InsertNextCell(1, &i);
    }
    s->cloud->SetPoints(pts);
    s->cloud->SetVerts(verts);
    s->cloud->GetPointData()->SetScalars(rgb);
    vtkNew<vtkPoints> lp;
    vtkNew<vtkCellArray> lc;
    for (std::size_t k = 0; k + 1 < d.lineVerts.size(); k += 2) {
      const vtkIdType a = lp->InsertNextPoint(d.lineVerts[k].x(), d.lineVerts[k].y(), d.lineVerts[k].z());
      const vtkIdType b = lp->InsertNextPoint(d.lineVerts[k + 1].x(), d.lineVerts[k + 1].y(), d.lineVerts[k + 1].z());
      const vtkIdType ids[2] = {a, b};
      lc->InsertNextCell(2, ids);
    }
    s->lines->SetPoints(lp);
    s->lines->SetLines(lc);
    vtkNew<vtkPoints> fp;
    vtkNew<vtkCellArray> fc;
    if (d.faceQuad.size() == 4) {
      vtkIdType ids[4];
      for (int k = 0; k < 4; ++k) ids[k] = fp->InsertNextPoint(d.faceQuad[k].x(), d.faceQuad[k].y(), d.faceQuad[k].z());
      fc->InsertNextCell(4, ids);
    }
    s->face->SetPoints(fp);
    s->face->SetPolys(fc);
  });
  applyCamera();
}

void AnnotationView::applyCamera() {
  view_->change([c = camera_](vtkRenderer* r) {
    vtkCamera* cam = r->GetActiveCamera();
    const Eigen::Vector3d f = c.focal.cast<double>(), eye = f + 2.0 * c.back().cast<double>(),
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
