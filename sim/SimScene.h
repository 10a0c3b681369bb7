#pragma once
/// A simulated scene: the Bullet world with the arm, one task object, and the RGB-D camera.
/// This is the Environment that episodes run in.
#include "core/robot/Environment.h"
#include "sim/arm/SimArm.h"

#include <cstdint>
#include <memory>
#include <string>

namespace adarpg::sim {

class World;
class ArticulatedObject;
struct FunctionalPart;

struct SceneOptions {
  int width = 640, height = 480; ///< camera resolution
  double verticalFovDeg = 45;
  ArmGains gains;
  /// An object file on disk to build instead of the task's embedded one: a declarative object
  /// or a sidecar naming a URDF (docs/objects.md). Its own task names the scene.
  std::string objectFile;
};

/// The tasks this simulator builds (the project's task names, docs/skill-api.md).
const std::vector<std::string>& simulatedTasks();

/// How many of `frame`'s pixels show `part` of the object of task `task` (the camera labels it
/// `<task>/<link>`, or `<task>/<link>:<visuals>`).
int partPixels(const Frame& frame, const std::string& task, const FunctionalPart& part);

class SimScene : public Environment {
public:
  /// Builds the scene of `task` for `seed`; throws adarpg::Error for an unknown task. With
  /// options.objectFile, `task` may be empty and otherwise must be the file's task.
  SimScene(const std::string& task, std::uint64_t seed, const SceneOptions& options = {});
  ~SimScene() override;

  std::string task() const override;
  std::string instruction() const override;
  RgbdCamera& camera() override;
  Arm& arm() override;
  Verdict judge() override;
  /// Every drawable link's shapes at the world's current pose (sim/SceneSnapshot.cpp).
  SceneSnapshot sceneSnapshot() override;
  void addStepObserver(std::function<void()> observer) override;
  /// The object's declared parts (its file's `parts`, named by their kind where unnamed).
  std::vector<DeclaredPart> declaredParts() const override;

  World& world();
  ArticulatedObject& object();
  std::uint64_t seed() const { return seed_; }

private:
  struct Impl;
  std::unique_ptr<Impl> d;
  std::uint64_t seed_;
};

} // namespace adarpg::sim
