#pragma once
/// Perception on a captured frame: the episode's own capture, describe, ground, segment, lift
/// and afford stages run on a frame from disk (a frame folder, docs/frames.md) instead of a
/// live camera, with no arm and no judge (`adarpg perceive`).
#include "core/episode/Episode.h"

#include <string>

namespace adarpg {

/// An Environment whose camera returns one stored frame and which has no arm: every motion is
/// refused and there is no judge. Perception stages only.
class FrameEnvironment : public Environment {
public:
  /// `instruction` is what the reasoner is asked to describe the part for (may be empty when
  /// the description is given); `source` names the frame in the record's camera backend.
  FrameEnvironment(Frame frame, std::string instruction, std::string source);
  ~FrameEnvironment() override;

  std::string task() const override { return "frame"; }
  std::string instruction() const override { return instruction_; }
  RgbdCamera& camera() override;
  Arm& arm() override;
  /// Throws adarpg::Error("judge", ...): a stored frame has nothing to judge.
  Verdict judge() override;

private:
  class StoredCamera;
  class NoArm;
  std::string instruction_;
  std::unique_ptr<StoredCamera> camera_;
  std::unique_ptr<NoArm> arm_;
};

/// Runs the episode's stages from capture to afford on `env` and returns the record (error and
/// errorStage set where a stage failed; later stages then did not run).
EpisodeRecord perceiveFrame(FrameEnvironment& env, const Backends& backends, const EpisodeConfig& config);

} // namespace adarpg
