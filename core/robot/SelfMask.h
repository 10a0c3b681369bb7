#pragma once
/// The robot's self-mask for a camera that sees the arm: the arm's model drawn at its measured
/// joint angles from the calibrated camera (the frame's K and T_world_cam), so that perception
/// leaves the robot's own pixels out (Frame::selfMask). The robot bridge client draws it for
/// frames that come without one (a real camera); sim/arm/ArmSelfMask draws the model with VTK.
#include "core/geometry/Camera.h"
#include "core/robot/Arm.h"

#include <cstdint>
#include <string>
#include <vector>

namespace adarpg {

class SelfMask {
public:
  virtual ~SelfMask() = default;
  /// What is drawn, for the record, e.g. "arm7.urdf at the measured joints".
  virtual std::string name() const = 0;
  /// 1 where the robot's body is seen in `frame` (its size, K and T_world_cam; its depth tells
  /// a part of the arm hidden behind something from one in view) with the arm at `joints`.
  /// Throws adarpg::Error("robot", ...) when the model cannot be posed at these joints.
  virtual std::vector<std::uint8_t> draw(const Frame& frame, const JointState& joints) = 0;
};

/// When the bridge client draws the self-mask: for frames that come without one (a real
/// camera; the simulator sends its own), for every frame (replacing the server's), or never.
enum class SelfMaskMode { Auto, Draw, Off };

} // namespace adarpg
