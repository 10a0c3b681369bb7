#pragma once
/// The robot bridge protocol (docs/robot.md): the constants and the JSON forms of poses,
/// motion results and frames shared by the client (RobotBridgeEnvironment) and the server
/// (RobotBridgeServer). Transport-free: ZeroMQ stays in the .cpp files.
#include "core/geometry/Camera.h"
#include "core/robot/Arm.h"

#include <nlohmann/json_fwd.hpp>
#include <cstddef>
#include <string>
#include <vector>

namespace adarpg::bridge {

/// Bumped on any change a peer of the previous version would misread.
constexpr int kProtocolVersion = 1;
/// A request is one JSON frame of at most this many bytes (motions and queries are small).
constexpr std::size_t kMaxRequestBytes = 64 * 1024;
/// A capture reply: one JSON header and binary planes, each at most this many bytes.
constexpr std::size_t kMaxPlaneBytes = 64u * 1024 * 1024;
/// Frames larger than this on a side are refused on both ends.
constexpr int kMaxImageSide = 8192;

/// Limits sent with every motion and enforced by the server (Franka-style Cartesian limits).
struct MotionLimits {
  double maxSpeed = 0.25; ///< m/s of the end effector along its path
  double maxForce = 60;   ///< N the arm may push with before the motion stops
};

/// What a server drives, as its hello and task replies say ("hardware"): a real arm and camera,
/// the simulator, or a stand-in with no hardware at all. An older server says nothing.
constexpr const char* kHardwareReal = "real";
constexpr const char* kHardwareSimulator = "simulator";
constexpr const char* kHardwareStandIn = "stand-in";
/// True unless `hardware` says the simulator or a stand-in: a server that does not say what it
/// drives is taken for a real arm, so that the guards of a real arm apply to it.
bool isRealHardware(const std::string& hardware);

nlohmann::json poseJson(const Pose& p);
/// Throws adarpg::Error("robot", ...) when `j` is not {"p": [x,y,z], "q": [w,x,y,z]} of finite
/// numbers with a non-zero quaternion.
Pose poseFromJson(const nlohmann::json& j);

/// One binary plane of a capture reply, described in the JSON header.
struct Plane {
  std::string name; ///< rgb, depth, self_mask, link_ids
  std::string type; ///< u8, f32, i32 (little-endian)
  int channels = 1;
};

/// The header of a capture reply and the planes to send after it, in order.
nlohmann::json frameHeader(const Frame& f, std::vector<Plane>& planes);
/// The bytes of `plane` of `f` (a view into the frame's own buffers).
std::pair<const void*, std::size_t> planeBytes(const Frame& f, const Plane& plane);
/// Rebuilds a frame from a capture header and its planes' bytes. Throws adarpg::Error("robot",
/// ...) naming what is wrong: sizes, types, intrinsics, missing planes.
Frame frameFromParts(const nlohmann::json& header, const std::vector<std::string>& planes);

/// A state reply's joints: `joints` (numbers or null) and `gripper_width` (metres or null); the
/// names, where the reply has none, from `names` (hello's joint_names). Throws
/// adarpg::Error("robot", ...) for joints that are not finite numbers.
JointState jointStateFromJson(const nlohmann::json& state, const std::vector<std::string>& names);

nlohmann::json motionJson(const MotionResult& r);
MotionResult motionFromJson(const nlohmann::json& j);

} // namespace adarpg::bridge
