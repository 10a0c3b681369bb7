#include "core/robot/FirstMotionGate.h"
#include "core/common/Error.h"

#include <cstdio>

namespace adarpg {
namespace {

std::string where(const Pose& p) {
  char b[96];
  std::snprintf(b, sizeof b, "(%.3f, %.3f, %.3f)", p.position.x(), p.position.y(), p.position.z());
  return b;
}

class GatedArm : public Arm {
public:
  GatedArm(Arm& arm, std::function<bool(const std::string&)> confirm, std::string refusal)
      : arm_(arm), confirm_(std::move(confirm)), refusal_(std::move(refusal)) {}

  std::string name() const override { return arm_.name(); }
  Pose endEffector() const override { return arm_.endEffector(); }
  MotionResult moveTo(const Pose& target, double maxSeconds) override {
    pass("move_to " + where(target));
    return arm_.moveTo(target, maxSeconds);
  }
  MotionResult moveFree(const Pose& target, double maxSeconds) override {
    pass("move_free to " + where(target));
    return arm_.moveFree(target, maxSeconds);
  }
  MotionResult moveClear(double maxSeconds) override {
    pass("move_clear (back to the clear posture)");
    return arm_.moveClear(maxSeconds);
  }
  Pose roomiestRoll(const Pose& target, double symmetry) const override { return arm_.roomiestRoll(target, symmetry); }
  void setGripper(bool closed) override {
    pass(closed ? "close the gripper" : "open the gripper");
    arm_.setGripper(closed);
  }
  void openGripperTo(double width) override {
    pass("open the gripper to the part's width");
    arm_.openGripperTo(width);
  }
  double fingertipReach() const override { return arm_.fingertipReach(); }
  bool holding() const override { return arm_.holding(); }
  void holdHere() override {
    pass("hold at the measured pose");
    arm_.holdHere();
  }
  JointState jointState() const override { return arm_.jointState(); }
  void requestStop(const std::string& why) override { arm_.requestStop(why); }

private:
  /// Asks once; a refusal stands for the rest of the episode.
  void pass(const std::string& motion) {
    if (!asked_) {
      asked_ = true;
      allowed_ = confirm_ && confirm_(motion);
    }
    if (!allowed_) throw Error("robot", refusal_);
  }

  Arm& arm_;
  std::function<bool(const std::string&)> confirm_;
  std::string refusal_;
  bool asked_ = false, allowed_ = false;
};

} // namespace

FirstMotionGate::FirstMotionGate(Environment& scene, std::function<bool(const std::string&)> confirm,
                                 std::string refusal)
    : scene_(scene), arm_(std::make_unique<GatedArm>(scene.arm(), std::move(confirm), std::move(refusal))) {}

FirstMotionGate::~FirstMotionGate() = default;

Arm& FirstMotionGate::arm() { return *arm_; }

} // namespace adarpg
