#pragma once
/// The robot bridge client's self-mask: a captured frame that comes without one (a real camera)
/// gets the arm's model drawn at the joints the robot reports (docs/robot.md#the-self-mask).
#include "core/robot/SelfMask.h"

#include <functional>
#include <string>

namespace adarpg {

/// Draws `mask` into `frame.selfMask` as `mode` says, with the arm at `readJoints()` (asked only
/// when a mask is drawn). Returns why none was drawn where `mode` is Auto and it could not be
/// (no joints reported, a model that cannot be posed), for the record; empty otherwise. Throws
/// adarpg::Error("robot", ...) for the same where `mode` is Draw.
std::string drawSelfMask(Frame& frame, SelfMask& mask, SelfMaskMode mode, const std::function<JointState()>& readJoints);

} // namespace adarpg
