#include "core/episode/FramePerception.h"

#include "core/common/Error.h"

namespace adarpg {

class FrameEnvironment::StoredCamera : public RgbdCamera {
public:
  StoredCamera(Frame f, std::string source) : frame_(std::move(f)), source_(std::move(source)) {}
  std::string name() const override { return source_; }
  Frame capture() override { return frame_; }

private:
  Frame frame_;
  std::string source_;
};

// A stored frame has no arm behind it; refusing (rather than pretending to move) keeps any
// accidental execute stage honest.
class FrameEnvironment::NoArm : public Arm {
public:
  std::string name() const override { return "none (a stored frame)"; }
  Pose endEffector() const override { return {}; }
  MotionResult moveTo(const Pose&, double) override {
    MotionResult r;
    r.note = "refused: there is no arm behind a stored frame";
    return r;
  }
  void setGripper(bool) override {}
  bool holding() const override { return false; }
  void holdHere() override {}
};

FrameEnvironment::FrameEnvironment(Frame frame, std::string instruction, std::string source)
    : instruction_(std::move(instruction)),
      camera_(std::make_unique<StoredCamera>(std::move(frame), std::move(source))), arm_(std::make_unique<NoArm>()) {}

FrameEnvironment::~FrameEnvironment() = default;

RgbdCamera& FrameEnvironment::camera() { return *camera_; }
Arm& FrameEnvironment::arm() { return *arm_; }
Verdict FrameEnvironment::judge() { throw Error("judge", "a stored frame has nothing to judge"); }

EpisodeRecord perceiveFrame(FrameEnvironment& env, const Backends& backends, const EpisodeConfig& config) {
  Episode episode(env, backends, config);
  // A failed stage sends the episode to judging, which a stored frame cannot do: stop at the
  // first stage past afford, whichever way it was reached.
  while (!episode.finished() && episode.next() != Stage::Plan && episode.next() != Stage::Judge) episode.step();
  EpisodeRecord rec = episode.record();
  rec.backends.erase("policy");
  rec.backends.erase("runtime");
  rec.backends.erase("arm");
  return rec;
}

} // namespace adarpg
