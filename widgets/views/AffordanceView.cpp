#include "widgets/views/AffordanceView.h"

#include "widgets/views/StatusLine.h"
#include "widgets/views/VtkView.h"

#include <QAction>
#include <QEvent>
#include <QHBoxLayout>
#include <QPointer>
#include <QToolButton>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkAppendPolyData.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkFloatArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPointPicker.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <cmath>
#include <sstream>

namespace adarpg::widgets {
namespace {

// The colour bar's left edge, as a fraction of the view's width; its threshold annotation
// and leader line stand left of it, to about kCloudAreaRight.
constexpr double kBarLeft = 0.86;
constexpr double kCloudAreaRight = 0.6;
constexpr int kSceneStride = 2; // every other pixel: the scene is context, not data

/// One poly-vertex cell over all points, so the cloud draws as points.
void setVertices(vtkPolyData* poly, vtkIdType n) {
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(1, n);
  cells->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i) cells->InsertCellPoint(i);
  poly->SetVerts(cells);
}

/// A parallel gripper in its own frame: fingertip centre at the origin, approach along +z,
/// fingers opening along y (the Arm interface's convention).
vtkSmartPointer<vtkPolyData> gripperGlyph() {
  vtkNew<vtkAppendPolyData> parts;
  const auto box = [&](double cx, double cy, double cz, double sx, double sy, double sz) {
    vtkNew<vtkCubeSource> c;
    c->SetCenter(cx, cy, cz);
    c->SetXLength(sx);
    c->SetYLength(sy);
    c->SetZLength(sz);
    c->Update();
    parts->AddInputData(c->GetOutput());
  };
  box(0, 0.04, -0.022, 0.012, 0.008, 0.045);  // finger
  box(0, -0.04, -0.022, 0.012, 0.008, 0.045); // finger
  box(0, 0, -0.048, 0.014, 0.088, 0.008);     // palm
  box(0, 0, -0.085, 0.010, 0.010, 0.066);     // wrist, along the approach axis
  parts->Update();
  return parts->GetOutput();
}

std::string frameKey(const Frame& f) {
  std::ostringstream k;
  k << f.width << 'x' << f.height << ':' << f.depth.size() << ':' << f.T_world_cam.translation().transpose();
  if (!f.depth.empty()) k << ':' << f.depth[f.depth.size() / 2] << ':' << f.depth[f.depth.size() / 3];
  return k.str();
}

} // namespace

/// The render thread's side of the view: touched only inside VtkView::change(), except for
/// the construction below (before the view's thread sees any of it).
struct AffordanceView::Pipeline {
  vtkNew<vtkPolyData> part;
  vtkNew<vtkFloatArray> scores;
  vtkNew<vtkLookupTable> lut;
  vtkNew<vtkPolyDataMapper> partMapper;
  vtkNew<vtkActor> partActor;
  vtkNew<vtkPolyData> scene;
  vtkNew<vtkPolyDataMapper> sceneMapper;
  vtkNew<vtkActor> sceneActor;
  vtkNew<vtkPolyDataMapper> gripperMapper;
  vtkNew<vtkActor> gripperActor;
  vtkNew<vtkScalarBarActor> bar;
  vtkNew<vtkPointPicker> picker;
  bool cameraPlaced = false;
  int scenePoints = 0;
  bool haveCentroid = false;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

struct AffordanceView::Heatmap {
  vtkNew<vtkLookupTable> lut;
};

namespace {

/// Heatmap: blue (0, not actionable) through green to red (1, most actionable).
void buildHeatmap(vtkLookupTable* lut) {
  lut->SetHueRange(0.667, 0.0);
  lut->SetTableRange(0, 1);
  lut->SetNumberOfTableValues(256);
  lut->Build();
}

/// The scene points of `f` (every kSceneStride-th pixel with depth): how many there are.
int countScenePoints(const Frame& f) {
  if (!(f.K.fx > 0) || f.depth.size() != static_cast<std::size_t>(f.width) * f.height) return 0;
  int n = 0;
  for (int v = 0; v < f.height; v += kSceneStride)
    for (int u = 0; u < f.width; u += kSceneStride) {
      const float z = f.depth[static_cast<std::size_t>(v) * f.width + u];
      n += std::isfinite(z) && z > 0;
    }
  return n;
}

} // namespace

AffordanceView::AffordanceView(QWidget* parent) : QWidget(parent), d(std::make_unique<Pipeline>()) {
  setObjectName(QStringLiteral("affordanceView"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  view_ = new VtkView(this);
  layout->addWidget(view_, 1);
  info_ = new StatusLine(QStringLiteral("affordanceInfo"), 200, this);
  info_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  footer_ = new QHBoxLayout;
  footer_->setContentsMargins(0, 0, 0, 0);
  footer_->addWidget(info_, 1);
  layout->addLayout(footer_);

  buildHeatmap(d->lut);
  heat_ = std::make_unique<Heatmap>();
  buildHeatmap(heat_->lut);
  d->scores->SetName("affordance");
  d->partMapper->SetInputData(d->part);
  d->partMapper->SetLookupTable(d->lut);
  d->partMapper->SetScalarRange(0, 1);
  d->partMapper->SetScalarModeToUsePointData();
  d->partActor->SetMapper(d->partMapper);
  d->partActor->GetProperty()->SetPointSize(5);

  d->sceneMapper->SetInputData(d->scene);
  d->sceneMapper->SetColorModeToDirectScalars();
  d->sceneActor->SetMapper(d->sceneMapper);
  d->sceneActor->GetProperty()->SetPointSize(2);
  d->sceneActor->PickableOff();

  d->gripperMapper->SetInputData(gripperGlyph());
  d->gripperActor->SetMapper(d->gripperMapper);
  d->gripperActor->GetProperty()->SetColor(0.95, 0.95, 0.98);
  d->gripperActor->GetProperty()->SetOpacity(0.85);
  d->gripperActor->PickableOff();
  d->gripperActor->VisibilityOff();

  d->bar->SetLookupTable(d->lut);
  d->bar->SetNumberOfLabels(3);
  d->bar->SetMaximumWidthInPixels(90);
  d->bar->SetPosition(kBarLeft, 0.08);
  d->bar->SetWidth(0.12);
  d->bar->SetHeight(0.8);
  d->bar->DrawAnnotationsOn();
  d->bar->GetLabelTextProperty()->SetFontSize(12);
  d->bar->GetAnnotationTextProperty()->SetFontSize(12);
  d->bar->GetAnnotationTextProperty()->SetColor(1.0, 0.85, 0.2);
  d->bar->VisibilityOff();

  d->picker->SetTolerance(0.01);
  d->picker->PickFromListOn();
  d->picker->AddPickList(d->partActor);

  view_->change([p = d.get()](vtkRenderer* r) {
    r->AddActor(p->sceneActor);
    r->AddActor(p->partActor);
    r->AddActor(p->gripperActor);
    r->AddViewProp(p->bar);
  });
  // A click picks on the render thread; the point is selected on the GUI thread.
  QPointer<AffordanceView> self(this);
  view_->setClickHandler([self, p = d.get()](vtkRenderer* r, int x, int y) {
    if (!p->picker->Pick(x, y, 0, r) || p->picker->GetPointId() < 0) return;
    const int id = static_cast<int>(p->picker->GetPointId());
    QMetaObject::invokeMethod(
        self.data(),
        [self, id] {
          if (self) self->selectPoint(id);
        },
        Qt::QueuedConnection);
  });
  setThreshold(threshold_);
  updateInfo();
}

void AffordanceView::addFooterAction(QAction* action) {
  auto* button = new QToolButton(this);
  button->setObjectName(action->objectName() + QStringLiteral("Button"));
  button->setDefaultAction(action);
  button->setToolButtonStyle(Qt::ToolButtonTextOnly);
  footer_->addWidget(button);
}

AffordanceView::~AffordanceView() {
  view_->shutdown(); // its changes refer to d
}

void AffordanceView::setThreshold(double threshold) {
  threshold_ = threshold;
  const std::string note = tr("threshold %1").arg(threshold, 0, 'f', 2).toStdString();
  const std::string title = tr("affordance").toStdString();
  view_->change([p = d.get(), threshold, note, title](vtkRenderer*) {
    p->lut->ResetAnnotations();
    p->lut->SetAnnotation(threshold, note);
    p->bar->SetTitle(title.c_str());
  });
  view_->render();
}

void AffordanceView::showRecord(const EpisodeRecord& r) { showRecord(std::make_shared<const EpisodeRecord>(r)); }

void AffordanceView::showRecord(std::shared_ptr<const EpisodeRecord> shared) {
  // The scene: every finite depth pixel, in its own colour, dimmed so the part stands out.
  // Built on the render thread from the shared (immutable) record: the GUI thread only counts it.
  const EpisodeRecord& r = *shared;
  const Frame& f = r.frame;
  const std::string key = frameKey(f);
  bool changed = false;
  if (key != sceneKey_) {
    sceneKey_ = key;
    scenePoints_ = countScenePoints(f);
    changed = true;
    view_->change([p = d.get(), shared](vtkRenderer*) {
      const Frame& f = shared->frame;
      vtkNew<vtkPoints> pts;
      vtkNew<vtkUnsignedCharArray> rgb;
      rgb->SetNumberOfComponents(3);
      const bool haveRgb = f.rgb.size() >= static_cast<std::size_t>(f.width) * f.height * 3;
      if (f.K.fx > 0 && f.depth.size() == static_cast<std::size_t>(f.width) * f.height)
        for (int v = 0; v < f.height; v += kSceneStride)
          for (int u = 0; u < f.width; u += kSceneStride) {
            const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
            const float z = f.depth[i];
            if (!std::isfinite(z) || z <= 0) continue;
            const Eigen::Vector3d q = backProjectPixel(f, u, v, z);
            pts->InsertNextPoint(q.x(), q.y(), q.z());
            const unsigned char c[3] = {static_cast<unsigned char>((haveRgb ? f.rgb[3 * i] : 160) * 0.45),
                                        static_cast<unsigned char>((haveRgb ? f.rgb[3 * i + 1] : 160) * 0.45),
                                        static_cast<unsigned char>((haveRgb ? f.rgb[3 * i + 2] : 160) * 0.45)};
            rgb->InsertNextTypedTuple(c);
          }
      p->scene->Initialize();
      p->scene->SetPoints(pts);
      p->scene->GetPointData()->SetScalars(rgb);
      setVertices(p->scene, pts->GetNumberOfPoints());
      p->scenePoints = static_cast<int>(pts->GetNumberOfPoints());
      p->cameraPlaced = false; // a new scene: look at it from the capture camera again
    });
  }
  std::optional<Pose> grasp;
  if (r.grasp) grasp = r.grasp->pose;
  changed = updatePart(r.cloud, r.scores, grasp) || changed;
  if (!changed) return; // a later stage with the same artifacts: nothing to draw again

  view_->change([p = d.get(), T = f.T_world_cam](vtkRenderer* ren) {
    if (p->cameraPlaced || p->scenePoints == 0) return;
    // Start from the capture camera's viewpoint, halfway to what it looks at.
    const Eigen::Vector3d eye = T.translation();
    const Eigen::Vector3d focus = p->haveCentroid ? p->centroid : Eigen::Vector3d(eye + T.linear().col(2) * 0.8);
    const Eigen::Vector3d from = focus + (eye - focus) * 0.6;
    const Eigen::Vector3d up = -T.linear().col(1);
    vtkCamera* cam = ren->GetActiveCamera();
    cam->SetPosition(from.data());
    cam->SetFocalPoint(focus.data());
    cam->SetViewUp(up.data());
    cam->SetViewAngle(45);
    ren->ResetCameraClippingRange();
    p->cameraPlaced = p->haveCentroid; // re-aim once the part is known
  });
  view_->render();
}

void AffordanceView::showPart(const PartCloud& cloud, const std::vector<float>& scores,
                              const std::optional<Pose>& grasp) {
  if (updatePart(cloud, scores, grasp)) view_->render();
}

bool AffordanceView::updatePart(const PartCloud& cloud, const std::vector<float>& scores,
                                const std::optional<Pose>& grasp) {
  std::ostringstream k;
  k << cloud.size() << ':' << scores.size() << ':'
    << (grasp ? Eigen::Vector3d(grasp->position) : Eigen::Vector3d::Zero()).transpose();
  if (!cloud.points.empty()) k << ':' << cloud.points.front().transpose() << ':' << cloud.points.back().transpose();
  if (!scores.empty()) k << ':' << scores.front() << ':' << scores.back();
  if (k.str() == shownKey_) return false;
  shownKey_ = k.str();

  const bool scored = scores.size() == cloud.size() && !cloud.points.empty();
  points_ = cloud.points;
  values_ = scored ? scores : std::vector<float>{};
  hasGrasp_ = grasp.has_value();
  if (selected_ >= static_cast<int>(points_.size())) selected_ = -1;
  updateInfo();

  view_->change(
      [p = d.get(), points = cloud.points, values = values_, grasp, alone = scenePoints_ == 0](vtkRenderer* r) {
        const auto n = static_cast<vtkIdType>(points.size());
        vtkNew<vtkPoints> pts;
        pts->SetDataTypeToFloat();
        pts->SetNumberOfPoints(n);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (vtkIdType i = 0; i < n; ++i) {
          pts->SetPoint(i, points[std::size_t(i)].data());
          sum += points[std::size_t(i)].cast<double>();
        }
        p->haveCentroid = n > 0;
        if (n > 0) p->centroid = sum / double(n);
        p->part->Initialize();
        p->part->SetPoints(pts);
        setVertices(p->part, n);
        const bool scored = !values.empty();
        p->scores->SetNumberOfValues(scored ? n : 0);
        for (vtkIdType i = 0; scored && i < n; ++i) p->scores->SetValue(i, values[std::size_t(i)]);
        p->scores->Modified();
        if (scored) {
          p->part->GetPointData()->SetScalars(p->scores);
          p->partMapper->ScalarVisibilityOn();
        } else {
          // Lifted but not yet scored: a neutral colour, not a misleading heatmap.
          p->partMapper->ScalarVisibilityOff();
          p->partActor->GetProperty()->SetColor(0.85, 0.85, 0.85);
        }
        p->bar->SetVisibility(scored);
        p->gripperActor->SetVisibility(grasp.has_value());
        if (grasp) {
          Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
          T.linear() = grasp->orientation.normalized().toRotationMatrix();
          T.translation() = grasp->position;
          vtkNew<vtkMatrix4x4> m;
          for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) m->SetElement(i, j, T.matrix()(i, j));
          p->gripperActor->SetUserMatrix(m);
        }
        if (!p->cameraPlaced && n > 0 && alone && p->scenePoints == 0) {
          r->ResetCamera(); // a part shown on its own (measurements): frame it
          p->cameraPlaced = true;
        }
      });
  return true;
}

QColor AffordanceView::heatColour(double score) const {
  double rgb[3];
  heat_->lut->GetColor(score, rgb);
  return QColor::fromRgbF(rgb[0], rgb[1], rgb[2]);
}

QRect AffordanceView::cloudArea() const {
  const QRect v = view_->geometry();
  return {v.left(), v.top(), static_cast<int>(v.width() * kCloudAreaRight), v.height()};
}

int AffordanceView::partPointCount() const { return static_cast<int>(points_.size()); }
int AffordanceView::scenePointCount() const { return scenePoints_; }
bool AffordanceView::hasGrasp() const { return hasGrasp_; }

QString AffordanceView::describePoint(int index) const {
  if (index < 0 || index >= partPointCount()) return {};
  const Eigen::Vector3f& p = points_[static_cast<std::size_t>(index)];
  const QString at = QStringLiteral("(%1, %2, %3)").arg(p.x(), 0, 'f', 3).arg(p.y(), 0, 'f', 3).arg(p.z(), 0, 'f', 3);
  if (values_.empty()) return tr("point %1 at %2 m (not scored yet)").arg(index).arg(at);
  const float s = values_[static_cast<std::size_t>(index)];
  return tr("point %1: score %2 at %3 m, %4 the threshold")
      .arg(index)
      .arg(s, 0, 'f', 3)
      .arg(at, s >= threshold_ ? tr("above") : tr("below"));
}

void AffordanceView::selectPoint(int index) {
  selected_ = index >= 0 && index < partPointCount() ? index : -1;
  updateInfo();
  if (selected_ >= 0)
    Q_EMIT pointPicked(selected_, values_.empty() ? -1.0 : values_[static_cast<std::size_t>(selected_)]);
}

void AffordanceView::updateInfo() {
  if (points_.empty()) {
    info_->setLine(tr("No part cloud yet: it appears after the lift stage."));
    return;
  }
  QString text = tr("%1 part points, %2 scene points. Drag to orbit, Shift+drag to pan, wheel to zoom, "
                    "click a point to read its score.")
                     .arg(partPointCount())
                     .arg(scenePointCount());
  if (selected_ >= 0) text = describePoint(selected_);
  info_->setLine(text);
}

void AffordanceView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) {
    setThreshold(threshold_);
    updateInfo();
  }
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
