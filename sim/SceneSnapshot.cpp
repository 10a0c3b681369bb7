// SimScene's live picture for viewers: the drawable links of the Bullet world (the same
// shapes the camera renders, see render/Visuals.h) posed where the physics has them now.
#include "sim/SimScene.h"

#include "sim/physics/World.h"
#include "sim/render/Visuals.h"

namespace adarpg::sim {
namespace {

ScenePrimitive::Kind kindOf(VisualShape::Kind k) {
  switch (k) {
  case VisualShape::Kind::Box: return ScenePrimitive::Kind::Box;
  case VisualShape::Kind::Cylinder: return ScenePrimitive::Kind::Cylinder;
  case VisualShape::Kind::Sphere: return ScenePrimitive::Kind::Sphere;
  case VisualShape::Kind::Mesh: return ScenePrimitive::Kind::Mesh;
  }
  return ScenePrimitive::Kind::Box;
}

} // namespace

SceneSnapshot SimScene::sceneSnapshot() {
  const World& w = world();
  SceneSnapshot snap;
  snap.time = w.time();
  for (const VisualLink& link : w.visuals()) {
    const Eigen::Isometry3d T = w.visualPose(link.id);
    for (const VisualShape& shape : link.shapes) {
      ScenePrimitive p;
      p.kind = kindOf(shape.kind);
      p.size = shape.size;
      p.mesh = shape.mesh;
      p.pose = T * shape.origin;
      p.rgb = shape.rgb;
      p.name = link.name;
      snap.shapes.push_back(std::move(p));
    }
  }
  return snap;
}

void SimScene::addStepObserver(std::function<void()> observer) {
  if (observer) world().addPostStepHook(std::move(observer));
}

} // namespace adarpg::sim
