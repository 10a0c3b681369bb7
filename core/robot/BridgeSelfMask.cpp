#include "core/robot/BridgeSelfMask.h"
#include "core/common/Error.h"

namespace adarpg {

std::string drawSelfMask(Frame& frame, SelfMask& mask, SelfMaskMode mode,
                         const std::function<JointState()>& readJoints) {
  if (mode == SelfMaskMode::Off || (mode == SelfMaskMode::Auto && !frame.selfMask.empty())) return {};
  std::string why;
  try {
    const JointState joints = readJoints();
    if (joints.empty())
      why = "the robot reports no joint angles";
    else {
      std::vector<std::uint8_t> drawn = mask.draw(frame, joints);
      if (drawn.size() != std::size_t(frame.width) * std::size_t(frame.height))
        throw Error("robot", "the self-mask drawn has " + std::to_string(drawn.size()) + " pixels, the frame " +
                                 std::to_string(std::size_t(frame.width) * std::size_t(frame.height)));
      frame.selfMask = std::move(drawn);
      return {};
    }
  } catch (const Error& e) {
    why = e.what();
  }
  if (mode == SelfMaskMode::Draw)
    throw Error("robot", "cannot draw the robot's self-mask (" + mask.name() + "): " + why);
  return "no self-mask drawn (" + mask.name() + "): " + why;
}

} // namespace adarpg
