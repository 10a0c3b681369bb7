#include "core/robot/BridgeProtocol.h"
#include "core/common/Error.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstring>

namespace adarpg::bridge {
using nlohmann::json;

namespace {

double finite(const json& v, const char* what) {
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw Error("robot", std::string(what) + " is not a finite number");
  return v.get<double>();
}

std::size_t elementSize(const std::string& type) {
  if (type == "u8") return 1;
  if (type == "f32" || type == "i32") return 4;
  throw Error("robot", "unknown plane type '" + type + "' (u8, f32, i32)");
}

} // namespace

bool isRealHardware(const std::string& hardware) {
  return hardware != kHardwareSimulator && hardware != kHardwareStandIn;
}

json poseJson(const Pose& p) {
  const Eigen::Quaterniond& q = p.orientation;
  return {{"p", {p.position.x(), p.position.y(), p.position.z()}}, {"q", {q.w(), q.x(), q.y(), q.z()}}};
}

Pose poseFromJson(const json& j) {
  if (!j.is_object() || !j.contains("p") || !j.contains("q") || !j["p"].is_array() || !j["q"].is_array() ||
      j["p"].size() != 3 || j["q"].size() != 4)
    throw Error("robot", "a pose is {\"p\": [x, y, z], \"q\": [w, x, y, z]}");
  Pose p;
  p.position = {finite(j["p"][0], "pose p"), finite(j["p"][1], "pose p"), finite(j["p"][2], "pose p")};
  Eigen::Quaterniond q(finite(j["q"][0], "pose q"), finite(j["q"][1], "pose q"), finite(j["q"][2], "pose q"),
                       finite(j["q"][3], "pose q"));
  if (!(q.norm() > 1e-9)) throw Error("robot", "pose q is a zero quaternion");
  // Sent exactly as measured: normalizing here would change a pose that is already unit by
  // rounding, and the same episode in process and through the bridge must see the same numbers.
  if (std::abs(q.norm() - 1.0) > 1e-6) q.normalize();
  p.orientation = q;
  return p;
}

json frameHeader(const Frame& f, std::vector<Plane>& planes) {
  planes = {{"rgb", "u8", 3}, {"depth", "f32", 1}};
  if (!f.selfMask.empty()) planes.push_back({"self_mask", "u8", 1});
  json labels = json::array();
  if (f.hasGroundTruth()) {
    planes.push_back({"link_ids", "i32", 1});
    for (const auto& l : f.labels) labels.push_back({{"id", l.id}, {"name", l.name}});
  }
  json T = json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) T.push_back(f.T_world_cam.matrix()(r, c));
  json ps = json::array();
  for (const auto& p : planes)
    ps.push_back({{"name", p.name}, {"type", p.type}, {"channels", p.channels}, {"bytes", planeBytes(f, p).second}});
  return {
      {"width", f.width}, {"height", f.height}, {"K", {{"fx", f.K.fx}, {"fy", f.K.fy}, {"cx", f.K.cx}, {"cy", f.K.cy}}},
      {"T_world_cam", T}, {"planes", ps},       {"labels", labels}};
}

std::pair<const void*, std::size_t> planeBytes(const Frame& f, const Plane& p) {
  if (p.name == "rgb") return {f.rgb.data(), f.rgb.size()};
  if (p.name == "depth") return {f.depth.data(), f.depth.size() * sizeof(float)};
  if (p.name == "self_mask") return {f.selfMask.data(), f.selfMask.size()};
  if (p.name == "link_ids") return {f.linkIds.data(), f.linkIds.size() * sizeof(std::int32_t)};
  return {nullptr, 0};
}

Frame frameFromParts(const json& h, const std::vector<std::string>& planes) {
  if (!h.is_object() || !h.contains("width") || !h.contains("height") || !h["width"].is_number_integer() ||
      !h["height"].is_number_integer())
    throw Error("robot", "the capture header has no integer width and height");
  Frame f;
  f.width = h["width"].get<int>();
  f.height = h["height"].get<int>();
  if (f.width <= 0 || f.height <= 0 || f.width > kMaxImageSide || f.height > kMaxImageSide)
    throw Error("robot", "the captured frame is " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                             " (each side 1.." + std::to_string(kMaxImageSide) + ")");
  if (!h.contains("K") || !h["K"].is_object()) throw Error("robot", "the capture header has no intrinsics K");
  const json& K = h["K"];
  for (const char* k : {"fx", "fy", "cx", "cy"})
    if (!K.contains(k)) throw Error("robot", std::string("the capture intrinsics lack ") + k);
  f.K = {finite(K["fx"], "K fx"),
         finite(K["fy"], "K fy"),
         finite(K["cx"], "K cx"),
         finite(K["cy"], "K cy"),
         f.width,
         f.height};
  if (!(f.K.fx > 0) || !(f.K.fy > 0)) throw Error("robot", "the capture's focal lengths must be positive");
  if (h.contains("T_world_cam")) {
    const json& T = h["T_world_cam"];
    if (!T.is_array() || T.size() != 16) throw Error("robot", "T_world_cam is 16 numbers, row-major");
    for (int i = 0; i < 16; ++i) f.T_world_cam.matrix()(i / 4, i % 4) = finite(T[std::size_t(i)], "T_world_cam");
  }
  if (!h.contains("planes") || !h["planes"].is_array() || h["planes"].size() != planes.size())
    throw Error("robot", "the capture header lists " +
                             std::to_string(h.contains("planes") && h["planes"].is_array() ? h["planes"].size() : 0) +
                             " planes, the reply carries " + std::to_string(planes.size()));
  const std::size_t pixels = std::size_t(f.width) * std::size_t(f.height);
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const json& d = h["planes"][i];
    if (!d.is_object() || !d.contains("name") || !d["name"].is_string() || !d.contains("type") || !d["type"].is_string())
      throw Error("robot", "capture plane " + std::to_string(i) + " has no name or type");
    const std::string name = d["name"].get<std::string>(), type = d["type"].get<std::string>();
    const int channels = d.value("channels", 1);
    const std::size_t want = pixels * std::size_t(std::max(channels, 0)) * elementSize(type);
    if (planes[i].size() != want)
      throw Error("robot", "capture plane " + name + " has " + std::to_string(planes[i].size()) + " bytes, a " +
                               std::to_string(f.width) + "x" + std::to_string(f.height) + " " + type + " x" +
                               std::to_string(channels) + " plane has " + std::to_string(want));
    const std::string& b = planes[i];
    if (name == "rgb" && type == "u8" && channels == 3)
      f.rgb.assign(b.begin(), b.end());
    else if (name == "depth" && type == "f32" && channels == 1) {
      f.depth.resize(pixels);
      std::memcpy(f.depth.data(), b.data(), b.size());
    } else if (name == "self_mask" && type == "u8" && channels == 1)
      f.selfMask.assign(b.begin(), b.end());
    else if (name == "link_ids" && type == "i32" && channels == 1) {
      f.linkIds.resize(pixels);
      std::memcpy(f.linkIds.data(), b.data(), b.size());
    } else
      throw Error("robot", "unexpected capture plane " + name + " (" + type + " x" + std::to_string(channels) + ")");
  }
  if (f.rgb.empty() || f.depth.empty()) throw Error("robot", "a capture needs an rgb and a depth plane");
  if (h.contains("labels") && h["labels"].is_array())
    for (const auto& l : h["labels"])
      if (l.is_object() && l.contains("id") && l["id"].is_number_integer() && l.contains("name") &&
          l["name"].is_string())
        f.labels.push_back({l["id"].get<std::int32_t>(), l["name"].get<std::string>()});
  return f;
}

JointState jointStateFromJson(const json& state, const std::vector<std::string>& names) {
  JointState js;
  if (state.contains("joints") && state["joints"].is_array()) {
    for (const auto& q : state["joints"]) js.positions.push_back(finite(q, "a joint angle"));
    js.names = names;
    if (state.contains("joint_names") && state["joint_names"].is_array()) {
      js.names.clear();
      for (const auto& n : state["joint_names"])
        if (n.is_string()) js.names.push_back(n.get<std::string>());
    }
    if (!js.names.empty() && js.names.size() != js.positions.size())
      throw Error("robot", "the state names " + std::to_string(js.names.size()) + " joints and reports " +
                               std::to_string(js.positions.size()) + " angles");
  }
  if (state.contains("gripper_width") && state["gripper_width"].is_number())
    js.gripperWidth = finite(state["gripper_width"], "gripper_width");
  return js;
}

json motionJson(const MotionResult& r) {
  return {{"reached", r.reached}, {"collided", r.collided}, {"seconds", r.seconds}, {"note", r.note}};
}

MotionResult motionFromJson(const json& j) {
  MotionResult r;
  if (!j.contains("reached") || !j["reached"].is_boolean() || !j.contains("seconds") || !j["seconds"].is_number())
    throw Error("robot", "a motion reply carries reached and seconds");
  r.reached = j["reached"].get<bool>();
  r.collided = j.value("collided", false);
  r.seconds = j["seconds"].get<double>();
  r.note = j.contains("note") && j["note"].is_string() ? j["note"].get<std::string>() : std::string();
  return r;
}

} // namespace adarpg::bridge
