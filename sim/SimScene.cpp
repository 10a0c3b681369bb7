#include "sim/SimScene.h"
#include "core/common/Error.h"
#include "sim/objects/DeclaredObject.h"
#include "sim/physics/World.h"
#include "sim/render/OffscreenRenderer.h"
#include "core/robot/Environment.h"

#include <algorithm>

namespace adarpg::sim {

const std::vector<std::string>& simulatedTasks() {
  // The nine task names of the benchmark, in its order; those with an object file are built.
  static const std::vector<std::string> tasks = [] {
    std::vector<std::string> t;
    for (const char* name :
         {"bottle", "pen", "pressure_cooker", "coffee_machine", "window", "door", "lamp", "microwave", "safe"})
      if (!embeddedObjectFile(name).empty()) t.push_back(name);
    return t;
  }();
  return tasks;
}

namespace {

/// The camera's label of a part: "<task>/<link>", or "<task>/<link>:<region>".
std::string imageLabel(const std::string& task, const FunctionalPart& part) {
  return task + "/" + partLabel(part.link, part.visuals);
}

/// By link id, whether it is one of the arm's links ("arm/..."), from a frame's labels.
std::vector<char> armLinks(const std::vector<LinkLabel>& labels) {
  std::vector<char> arm;
  for (const auto& l : labels)
    if (l.id >= 0 && l.name.rfind("arm/", 0) == 0) {
      if (std::size_t(l.id) >= arm.size()) arm.resize(std::size_t(l.id) + 1, 0);
      arm[std::size_t(l.id)] = 1;
    }
  return arm;
}

bool isArm(const std::vector<char>& arm, std::int32_t id) {
  return id >= 0 && std::size_t(id) < arm.size() && arm[std::size_t(id)];
}

} // namespace

int partPixels(const Frame& frame, const std::string& task, const FunctionalPart& part) {
  const std::string label = imageLabel(task, part);
  int n = 0;
  for (const auto& l : frame.labels)
    if (l.name == label) n += int(std::count(frame.linkIds.begin(), frame.linkIds.end(), l.id));
  return n;
}

namespace {

constexpr double kOutOfRange = 1e3; // m: drawn this far down, a link is beyond the camera's far plane

/// The scene camera: rendered on demand through EGL, created at the first capture so that
/// physics-only use needs no GL at all.
class SimCamera : public RgbdCamera {
public:
  SimCamera(World& w, const ArticulatedObject& o, const SceneOptions& opt) : world_(w), object_(o), opt_(opt) {}
  std::string name() const override { return "sim-egl-vtk"; }
  Frame capture() override {
    const bool first = !renderer_;
    if (first) renderer_ = std::make_unique<OffscreenRenderer>(opt_.width, opt_.height);
    renderer_->setLinks(world_.visuals());
    if (first) chooseView();
    Frame f = renderer_->render([this](std::int32_t id) { return world_.visualPose(id); });
    // The arm's links as drawn at its joint angles: the self-filter a real arm gets by drawing
    // its URDF from the calibrated camera.
    const std::vector<char> arm = armLinks(f.labels);
    f.selfMask.assign(f.linkIds.size(), 0);
    for (std::size_t i = 0; i < f.linkIds.size(); ++i) f.selfMask[i] = isArm(arm, f.linkIds[i]);
    return f;
  }

private:
  /// The first part's pixels seen from `offset`, and those the arm hides there (counted with
  /// the arm drawn out of the camera's range).
  struct PartView {
    int seen = 0, hidden = 0;
    bool hiddenMuch() const { return hidden > seen / 2; } // the arm hides more than a third of it
  };
  PartView firstPartView(const Eigen::Vector3d& offset) {
    renderer_->setView(object_.lookAt() + offset, object_.lookAt(), Eigen::Vector3d::UnitZ(), opt_.verticalFovDeg);
    const FunctionalPart part = object_.parts().front();
    PartView v;
    const Frame f = renderer_->render([this](std::int32_t id) { return world_.visualPose(id); });
    v.seen = partPixels(f, object_.task(), part);
    const std::vector<char> arm = armLinks(f.labels);
    if (v.seen > 0 && !armNear(f, arm, part)) return v; // nothing of the arm where it could hide the part
    const Frame bare = renderer_->render([&](std::int32_t id) {
      Eigen::Isometry3d T = world_.visualPose(id);
      if (isArm(arm, id)) T.translation().z() -= kOutOfRange;
      return T;
    });
    v.hidden = std::max(0, partPixels(bare, object_.task(), part) - v.seen);
    return v;
  }
  /// Whether the arm is drawn within the part's box in the image, grown by half its size each
  /// way (an arm hiding half of a door lies beside the half that shows).
  bool armNear(const Frame& f, const std::vector<char>& arm, const FunctionalPart& part) const {
    const std::string label = imageLabel(object_.task(), part);
    std::int32_t id = -1;
    for (const auto& l : f.labels)
      if (l.name == label) id = l.id;
    int u0 = f.width, u1 = -1, v0 = f.height, v1 = -1;
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (f.linkIds[std::size_t(v) * f.width + u] == id)
          u0 = std::min(u0, u), u1 = std::max(u1, u), v0 = std::min(v0, v), v1 = std::max(v1, v);
    const int gu = (u1 - u0) / 2 + 1, gv = (v1 - v0) / 2 + 1;
    for (int v = std::max(0, v0 - gv); v <= std::min(f.height - 1, v1 + gv); ++v)
      for (int u = std::max(0, u0 - gu); u <= std::min(f.width - 1, u1 + gu); ++u)
        if (isArm(arm, f.linkIds[std::size_t(v) * f.width + u])) return true;
    return false;
  }
  /// The object's camera place; where the arm hides most of the first part from it (it shows
  /// fewer than kWellSeen pixels), the alternative that shows at least twice as many; where it
  /// hides more than a third of it, the alternative where it hides the least share, if at most
  /// half the share, and that still shows it well.
  void chooseView() {
    constexpr int kWellSeen = 100;
    Eigen::Vector3d best = object_.cameraOffset();
    const std::vector<Eigen::Vector3d> others = object_.cameraAlternatives();
    if (!others.empty() && !object_.parts().empty()) {
      const PartView first = firstPartView(best);
      PartView most = first;
      auto share = [](const PartView& v) { return double(v.hidden) / double(std::max(1, v.seen + v.hidden)); };
      if (first.seen < kWellSeen || first.hiddenMuch())
        for (const Eigen::Vector3d& o : others) {
          const PartView v = firstPartView(o);
          const bool better = first.seen < kWellSeen
                                  ? v.seen > most.seen && v.seen >= 2 * first.seen
                                  : v.seen >= kWellSeen && share(v) <= share(first) / 2 && share(v) < share(most);
          if (better) most = v, best = o;
        }
    }
    renderer_->setView(object_.lookAt() + best, object_.lookAt(), Eigen::Vector3d::UnitZ(), opt_.verticalFovDeg);
  }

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
  if (!options.objectFile.empty()) {
    d->object = std::make_unique<DeclaredObject>(*d->world, readObjectFile(options.objectFile), options.objectFile,
                                                 seed);
    if (!task.empty() && d->object->task() != task)
      throw Error("sim", options.objectFile + " describes task '" + d->object->task() + "', not '" + task + "'");
  } else {
    const std::string description = embeddedObjectFile(task);
    if (description.empty()) {
      std::string known;
      for (const auto& t : simulatedTasks()) known += (known.empty() ? "" : ", ") + t;
      throw Error("sim", "task '" + task + "' is not simulated (available: " + known + ")");
    }
    d->object = std::make_unique<DeclaredObject>(*d->world, description, ":/objects/" + task + ".json", seed);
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
ArticulatedObject& SimScene::object() { return *d->object; }

std::vector<DeclaredPart> SimScene::declaredParts() const {
  std::vector<DeclaredPart> out;
  for (const auto& p : d->object->parts())
    out.push_back({p.link, p.kind, p.name.empty() ? p.kind : p.name, p.aliases, p.visuals});
  return out;
}

} // namespace adarpg::sim
