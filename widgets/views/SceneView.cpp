#include "widgets/views/SceneView.h"

#include "widgets/views/StatusLine.h"
#include "widgets/views/VtkView.h"
#include "core/geometry/MeshPolyData.h"

#include <QEvent>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkLight.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <string>
#include <vector>

namespace adarpg::widgets {
namespace {

vtkSmartPointer<vtkActor> makeActor(const ScenePrimitive& p) {
  vtkNew<vtkPolyDataMapper> mapper;
  switch (p.kind) {
  case ScenePrimitive::Kind::Box: {
    vtkNew<vtkCubeSource> s;
    s->SetXLength(p.size.x());
    s->SetYLength(p.size.y());
    s->SetZLength(p.size.z());
    mapper->SetInputConnection(s->GetOutputPort());
    break;
  }
  case ScenePrimitive::Kind::Cylinder: {
    vtkNew<vtkCylinderSource> s;
    s->SetRadius(p.size.x());
    s->SetHeight(p.size.y());
    s->SetResolution(32);
    mapper->SetInputConnection(s->GetOutputPort());
    break;
  }
  case ScenePrimitive::Kind::Sphere: {
    vtkNew<vtkSphereSource> s;
    s->SetRadius(p.size.x());
    s->SetThetaResolution(24);
    s->SetPhiResolution(16);
    mapper->SetInputConnection(s->GetOutputPort());
    break;
  }
  case ScenePrimitive::Kind::Mesh:
    if (p.mesh) mapper->SetInputData(meshPolyData(*p.mesh, p.size));
    break;
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(p.rgb.x(), p.rgb.y(), p.rgb.z());
  actor->GetProperty()->SetSpecular(0.2);
  return actor;
}

void setPose(vtkActor* actor, const ScenePrimitive& p) {
  Eigen::Isometry3d T = p.pose;
  // vtkCylinderSource's axis is y; the snapshot's (URDF) cylinder axis is z.
  if (p.kind == ScenePrimitive::Kind::Cylinder) T = T * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX());
  vtkNew<vtkMatrix4x4> m;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m->SetElement(i, j, T.matrix()(i, j));
  actor->SetUserMatrix(m);
}

/// Shapes are rebuilt when this changes; poses alone only move the actors.
std::string layoutKey(const SceneSnapshot& s) {
  std::string k;
  for (const auto& p : s.shapes) {
    k += p.name;
    k += char('0' + int(p.kind));
    k += std::to_string(p.size.x() + 3 * p.size.y() + 7 * p.size.z());
    if (p.mesh) k += std::to_string(reinterpret_cast<std::uintptr_t>(p.mesh.get()));
    k += ';';
  }
  return k;
}

} // namespace

/// The render thread's side of the view: touched only inside VtkView::change().
struct SceneView::Actors {
  std::vector<vtkSmartPointer<vtkActor>> actors;
  bool cameraPlaced = false;
};

SceneView::SceneView(QWidget* parent) : QWidget(parent), d(std::make_unique<Actors>()) {
  setObjectName(QStringLiteral("sceneView"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  view_ = new VtkView(this);
  // The world moves at the episode's pace; 15 frames a second show it and leave the cores
  // to the simulation.
  view_->setMaxFrameRate(15);
  layout->addWidget(view_, 1);
  info_ = new StatusLine(QStringLiteral("sceneInfo"), 200, this);
  layout->addWidget(info_);
  updateInfo();
}

SceneView::~SceneView() {
  view_->shutdown(); // its changes refer to d
}

void SceneView::clear() {
  view_->change([a = d.get()](vtkRenderer* r) {
    for (auto& actor : a->actors) r->RemoveActor(actor);
    a->actors.clear();
  });
  key_.clear();
  shapeCount_ = 0;
  time_ = 0;
  updateInfo();
  view_->render();
}

void SceneView::showSnapshot(const SceneSnapshot& snap) {
  ++updates_;
  time_ = snap.time;
  const std::string key = layoutKey(snap);
  const bool rebuild = key != key_;
  if (rebuild) {
    key_ = key;
    shapeCount_ = static_cast<int>(snap.shapes.size());
  }
  // The actors are made, posed and drawn on the render thread.
  view_->change([a = d.get(), snap, rebuild](vtkRenderer* r) {
    if (rebuild) {
      for (auto& actor : a->actors) r->RemoveActor(actor);
      a->actors.clear();
      for (const auto& p : snap.shapes) {
        a->actors.push_back(makeActor(p));
        r->AddActor(a->actors.back());
      }
      a->cameraPlaced = false;
    }
    for (std::size_t i = 0; i < snap.shapes.size() && i < a->actors.size(); ++i) setPose(a->actors[i], snap.shapes[i]);
    if (!a->cameraPlaced && !snap.shapes.empty()) {
      // A three-quarter view from the front, z up, the whole workspace in sight.
      vtkCamera* cam = r->GetActiveCamera();
      cam->SetFocalPoint(0.45, 0.0, 0.25);
      cam->SetPosition(1.75, -1.05, 1.05);
      cam->SetViewUp(0, 0, 1);
      cam->SetViewAngle(35);
      a->cameraPlaced = true;
    }
    r->ResetCameraClippingRange();
  });
  updateInfo();
  view_->render();
}

void SceneView::updateInfo() {
  if (shapeCount_ == 0)
    info_->setLine(tr("No scene yet: start a new episode."));
  else
    info_->setLine(tr("Simulated time %1 s, %2 shapes. Drag to orbit, Shift+drag to pan, wheel to zoom.")
                       .arg(time_, 0, 'f', 2)
                       .arg(shapeCount_));
}

void SceneView::changeEvent(QEvent* event) {
  if (event->type() == QEvent::LanguageChange) updateInfo();
  QWidget::changeEvent(event);
}

} // namespace adarpg::widgets
