#pragma once
/// An Environment that asks before the first call that would move its robot: a motion, the
/// gripper or a hold. For a real arm run without an operator's window (`adarpg episode
/// --robot` on a terminal): everything else passes straight through to the scene it wraps.
#include "core/robot/Environment.h"

#include <functional>
#include <memory>
#include <string>

namespace adarpg {

class FirstMotionGate : public Environment {
public:
  /// `confirm` is called once, with what the first motion is (e.g. "move_free to (0.52, 0.10,
  /// 0.31)"), and returns whether it may go. When it does not, that call and every later one
  /// that would move the arm throw adarpg::Error("robot", `refusal`).
  FirstMotionGate(Environment& scene, std::function<bool(const std::string& motion)> confirm, std::string refusal);
  ~FirstMotionGate() override;

  std::string task() const override { return scene_.task(); }
  std::string instruction() const override { return scene_.instruction(); }
  RgbdCamera& camera() override { return scene_.camera(); }
  Arm& arm() override;
  Verdict judge() override { return scene_.judge(); }
  SceneSnapshot sceneSnapshot() override { return scene_.sceneSnapshot(); }
  void addStepObserver(std::function<void()> observer) override { scene_.addStepObserver(std::move(observer)); }
  std::vector<std::string> safetyEvents() const override { return scene_.safetyEvents(); }
  std::vector<DeclaredPart> declaredParts() const override { return scene_.declaredParts(); }

private:
  Environment& scene_;
  std::unique_ptr<Arm> arm_;
};

} // namespace adarpg
