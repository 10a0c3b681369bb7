#include "SimScene.h"
#include "common/Error.h"
#include "objects/Bottle.h"
#include "physics/World.h"
#include "render/OffscreenRenderer.h"

namespace adarpg::sim {

const std::vector<std::string>& simulatedTasks() {
  static const std::vector<std::string> tasks = {"bottle"};
  return tasks;
}

namespace {

/// The scene camera: rendered on demand through EGL, created at the first capture so that
/// physics-only use needs no GL at all.
class SimCamera : public RgbdCamera {
public:
  SimCamera(World& w, const ArticulatedObject& o, const SceneOptions& opt) : world_(w), object_(o), opt_(opt) {}
  std::string name() const override { return "sim-egl-vtk"; }
  Frame capture() override {
    if (!renderer_) {
      renderer_ = std::make_unique<OffscreenRenderer>(opt_.width, opt_.height);
      // Above and in front of the object, looking down at about 55 degrees, clear of the arm.
      const Eigen::Vector3d target = object_.lookAt();
      const Eigen::Vector3d eye = target + Eigen::Vector3d(0.30, 0.14, 0.42);
      renderer_->setView(eye, target, Eigen::Vector3d::UnitZ(), opt_.verticalFovDeg);
    }
    renderer_->setLinks(world_.visuals());
    return renderer_->render([this](std::int32_t id) { return world_.visualPose(id); });
  }

private:
  World& world_;
  const ArticulatedObject& object_;
  SceneOptions opt_;
  std::unique_ptr<OffscreenRenderer> renderer_;
};

} // namespace

struct SimScene::Impl {
  std::unique_ptr<World> world = std::make_unique<World>();
  std::unique_ptr<SimArm> arm;
  std::unique_ptr<ArticulatedObject> object;
  std::unique_ptr<SimCamera> camera;
  ~Impl() {
    // Hooks in the world refer to the arm and the object: drop those first, then the world.
    camera.reset();
    arm.reset();
    object.reset();
    world.reset();
  }
};

SimScene::SimScene(const std::string& task, std::uint64_t seed, const SceneOptions& options)
    : d(std::make_unique<Impl>()), seed_(seed) {
  if (task == "bottle") {
    d->object = std::make_unique<Bottle>(*d->world, BottleParams::fromSeed(seed));
  } else {
    throw Error("sim", "task '" + task + "' is not simulated yet (available: bottle)");
  }
  d->arm = std::make_unique<SimArm>(*d->world, options.gains);
  d->camera = std::make_unique<SimCamera>(*d->world, *d->object, options);
  d->world->step(24); // let contacts settle before anything looks or moves
}

SimScene::~SimScene() = default;

std::string SimScene::task() const { return d->object->task(); }
std::string SimScene::instruction() const { return d->object->instruction(); }
RgbdCamera& SimScene::camera() { return *d->camera; }
Arm& SimScene::arm() { return *d->arm; }
Verdict SimScene::judge() { return d->object->judge(); }
World& SimScene::world() { return *d->world; }
SimArm& SimScene::simArm() { return *d->arm; }
ArticulatedObject& SimScene::object() { return *d->object; }

} // namespace adarpg::sim
