#include "core/robot/RobotBridgeEnvironment.h"
#include "core/common/Error.h"
#include "core/robot/BridgeSelfMask.h"

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

namespace adarpg {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

zmq::socket_t connected(zmq::context_t& ctx, const std::string& url) {
  zmq::socket_t s(ctx, zmq::socket_type::req);
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::sndtimeo, 1000);
  // A reply is a capture at most: a header and four planes of a bounded size.
  s.set(zmq::sockopt::maxmsgsize, int64_t(bridge::kMaxPlaneBytes));
  s.connect(url);
  return s;
}

/// Waits up to `timeoutS` for `s` to be readable, in short slices so that `giveUp` (the
/// heartbeat watch's verdict) ends the wait early. Returns false on timeout or give-up.
bool waitReadable(zmq::socket_t& s, double timeoutS, const std::function<bool()>& giveUp) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeoutS);
  while (Clock::now() < end) {
    if (giveUp && giveUp()) return false;
    zmq::pollitem_t item{static_cast<void*>(s), 0, ZMQ_POLLIN, 0};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now());
    try {
      if (zmq::poll(&item, 1, std::min(left, std::chrono::milliseconds(50))) > 0) return true;
    } catch (const zmq::error_t& e) {
      if (e.num() != EINTR) throw;
    }
  }
  return false;
}

} // namespace

struct RobotBridgeEnvironment::Impl {
  std::string url;
  RobotBridgeOptions opt;
  zmq::context_t ctx{1};
  zmq::socket_t cmd;
  json helloReply;
  std::string broken; ///< why the link is given up; later requests fail at once

  std::mutex m;     // guards lost, events and quit
  std::string lost; // set by the heartbeat watch
  std::vector<std::string> events;
  bool quit = false;
  std::condition_variable wake;
  std::thread heartbeat;
  std::unique_ptr<RgbdCamera> camera;
  std::unique_ptr<Arm> arm;
  bool selfMaskNoted = false; ///< why no self-mask was drawn is recorded once

  Impl(std::string u, RobotBridgeOptions o) : url(std::move(u)), opt(std::move(o)) {
    if (url.rfind("tcp://", 0) != 0 || url.find(':', 6) == std::string::npos)
      throw Error("robot", "the robot URL '" + url + "' is not tcp://HOST:PORT");
    try {
      cmd = connected(ctx, url);
    } catch (const zmq::error_t& e) {
      throw Error("robot", "cannot connect to the robot at " + url + ": " + e.what());
    }
  }

  ~Impl() {
    {
      std::lock_guard<std::mutex> l(m);
      quit = true;
    }
    wake.notify_all();
    if (heartbeat.joinable()) heartbeat.join();
  }

  void event(const std::string& e) {
    std::lock_guard<std::mutex> l(m);
    events.push_back(e);
  }

  std::string lostReason() {
    std::lock_guard<std::mutex> l(m);
    return lost;
  }

  /// One request and its reply (and, for a capture, the planes after the header).
  json request(json req, double timeoutS, std::vector<std::string>* planes = nullptr) {
    const std::string op = req.value("op", std::string("?"));
    if (broken.empty()) broken = lostReason();
    if (!broken.empty()) throw Error("robot", "cannot send '" + op + "' to the robot at " + url + ": " + broken);
    req["v"] = bridge::kProtocolVersion;
    const std::string text = req.dump();
    std::string why;
    try {
      if (!cmd.send(zmq::buffer(text), zmq::send_flags::none))
        why = "the request could not be sent";
      else if (!waitReadable(cmd, timeoutS, [this] { return !lostReason().empty(); }))
        why = lostReason().empty() ? "no reply to '" + op + "' within " + fmt(timeoutS) + " s" : lostReason();
    } catch (const zmq::error_t& e) {
      why = std::string("transport error: ") + e.what();
    }
    if (!why.empty()) {
      // A REQ socket that missed its reply cannot send again: start over with a fresh one.
      cmd = connected(ctx, url);
      broken = why;
      throw Error("robot", "the robot at " + url + " failed '" + op + "': " + why);
    }
    zmq::message_t first;
    (void)cmd.recv(first);
    std::vector<std::string> rest;
    for (bool more = first.more(); more;) {
      zmq::message_t part;
      (void)cmd.recv(part);
      more = part.more();
      if (rest.size() < 8) rest.push_back(part.to_string());
    }
    json reply = json::parse(first.to_string(), nullptr, false);
    if (reply.is_discarded() || !reply.is_object())
      throw Error("robot", "the robot at " + url + " answered '" + op + "' with something that is not a JSON object");
    if (!reply.value("ok", false))
      throw Error("robot",
                  "the robot at " + url + " refused '" + op + "': " +
                      (reply.contains("error") && reply["error"].is_string() ? reply["error"].get<std::string>()
                                                                             : std::string("no reason given")));
    if (planes) *planes = std::move(rest);
    if (reply.contains("safety") && reply["safety"].is_array())
      for (const auto& s : reply["safety"])
        if (s.is_string()) event(op + ": " + s.get<std::string>());
    return reply;
  }

  void hello() {
    const json reply = request({{"op", "hello"},
                                {"protocol", bridge::kProtocolVersion},
                                {"client", "adarpg"},
                                {"heartbeat_s", opt.heartbeatTimeoutS}},
                               opt.helloTimeoutS);
    if (reply.value("protocol", -1) != bridge::kProtocolVersion)
      throw Error("robot", "the robot at " + url + " speaks protocol version " +
                               (reply.contains("protocol") ? reply["protocol"].dump() : std::string("(none)")) +
                               ", this client version " + std::to_string(bridge::kProtocolVersion));
    helloReply = reply;
    if (reply.contains("control") && reply["control"].is_string())
      heartbeat = std::thread([this, control = reply["control"].get<std::string>()] { watch(control); });
  }

  /// The heartbeat: keeps the server's watch satisfied and notices a server gone silent.
  void watch(const std::string& control) {
    zmq::socket_t s = connected(ctx, control);
    std::unique_lock<std::mutex> l(m);
    while (!quit) {
      l.unlock();
      bool answered = false;
      try {
        answered = s.send(zmq::buffer(json({{"op", "heartbeat"}, {"v", bridge::kProtocolVersion}}).dump()),
                          zmq::send_flags::none) &&
                   waitReadable(s, opt.serverSilentS, [this] {
                     std::lock_guard<std::mutex> g(m);
                     return quit;
                   });
        if (answered) {
          zmq::message_t r;
          (void)s.recv(r);
        }
      } catch (const zmq::error_t&) {
        answered = false;
      }
      l.lock();
      if (quit) break;
      if (!answered) {
        lost = "the robot has been silent for " + fmt(opt.serverSilentS) + " s (no heartbeat reply on " + control + ")";
        events.push_back("heartbeat: " + lost);
        break;
      }
      wake.wait_for(l, std::chrono::duration<double>(opt.heartbeatPeriodS), [this] { return quit; });
    }
  }

  double motionTimeout(double maxSeconds) const { return opt.requestTimeoutS + 4 * maxSeconds; }

  JointState jointState() {
    std::vector<std::string> names;
    if (helloReply.contains("joint_names") && helloReply["joint_names"].is_array())
      for (const auto& n : helloReply["joint_names"])
        if (n.is_string()) names.push_back(n.get<std::string>());
    return bridge::jointStateFromJson(request({{"op", "state"}}, opt.requestTimeoutS), names);
  }

  /// The frame's self-mask, drawn where the options say (the arm cannot move between the
  /// capture and the state request: a server runs one request at a time).
  void selfMask(Frame& f) {
    if (!opt.selfMask) return;
    const std::string why = drawSelfMask(f, *opt.selfMask, opt.selfMaskMode, [this] { return jointState(); });
    if (!why.empty() && !selfMaskNoted) {
      selfMaskNoted = true;
      event("capture: " + why);
    }
  }

  /// The client's own checks before a motion is sent; an empty string lets it go.
  std::string preflight(const Pose* target) {
    if (target) {
      const Eigen::Vector3d& p = target->position;
      if (!p.allFinite() || (p.array() < opt.workspaceMin.array()).any() || (p.array() > opt.workspaceMax.array()).any())
        return "refused by the client: target (" + fmt(p.x()) + ", " + fmt(p.y()) + ", " + fmt(p.z()) +
               ") is outside the workspace box";
    }
    if (helloReply.contains("joint_limits") && helloReply["joint_limits"].is_object()) {
      const json& jl = helloReply["joint_limits"];
      const json state = request({{"op", "state"}}, opt.requestTimeoutS);
      if (state.contains("joints") && state["joints"].is_array() && jl.contains("lower") && jl.contains("upper")) {
        const json& q = state["joints"];
        for (std::size_t i = 0; i < q.size() && i < jl["lower"].size() && i < jl["upper"].size(); ++i) {
          if (!q[i].is_number() || !jl["lower"][i].is_number() || !jl["upper"][i].is_number()) continue;
          const double v = q[i].get<double>(), lo = jl["lower"][i].get<double>(), hi = jl["upper"][i].get<double>();
          if (v < lo || v > hi)
            return "refused by the client: joint " + std::to_string(i + 1) + " at " + fmt(v) + " is outside [" +
                   fmt(lo) + ", " + fmt(hi) + "]";
        }
      }
    }
    return {};
  }

  MotionResult move(const std::string& op, const Pose* target, double maxSeconds) {
    const std::string refusal = preflight(target);
    if (!refusal.empty()) {
      event(op + ": " + refusal);
      MotionResult r;
      r.note = refusal;
      return r;
    }
    json req = {{"op", op},
                {"max_seconds", maxSeconds},
                {"limits", {{"max_speed", opt.limits.maxSpeed}, {"max_force", opt.limits.maxForce}}}};
    if (target) req["pose"] = bridge::poseJson(*target);
    return bridge::motionFromJson(request(req, motionTimeout(maxSeconds)));
  }
};

namespace {

class BridgeCamera : public RgbdCamera {
public:
  explicit BridgeCamera(RobotBridgeEnvironment::Impl& d) : d_(d) {}
  std::string name() const override {
    std::string n = "robot-bridge:" + d_.helloReply.value("camera", std::string("camera"));
    if (d_.opt.selfMask && d_.opt.selfMaskMode != SelfMaskMode::Off)
      n += (d_.opt.selfMaskMode == SelfMaskMode::Draw ? ", self-mask: " : ", self-mask where the server sends none: ") +
           d_.opt.selfMask->name();
    return n;
  }
  Frame capture() override {
    std::vector<std::string> planes;
    const json h = d_.request({{"op", "capture"}}, d_.opt.requestTimeoutS, &planes);
    Frame f;
    try {
      f = bridge::frameFromParts(h, planes);
    } catch (const Error& e) {
      throw Error("robot", "the capture from " + d_.url + " is unusable: " + e.what());
    }
    d_.selfMask(f);
    return f;
  }

private:
  RobotBridgeEnvironment::Impl& d_;
};

class BridgeArm : public Arm {
public:
  explicit BridgeArm(RobotBridgeEnvironment::Impl& d) : d_(d) {}
  std::string name() const override { return "robot-bridge:" + d_.helloReply.value("arm", std::string("arm")); }
  Pose endEffector() const override { return bridge::poseFromJson(state()["pose"]); }
  MotionResult moveTo(const Pose& target, double maxSeconds) override {
    return d_.move("move_to", &target, maxSeconds);
  }
  MotionResult moveFree(const Pose& target, double maxSeconds) override {
    return d_.move("move_free", &target, maxSeconds);
  }
  MotionResult moveClear(double maxSeconds) override { return d_.move("move_clear", nullptr, maxSeconds); }
  Pose roomiestRoll(const Pose& target, double symmetry) const override {
    const json r = d_.request({{"op", "roomiest_roll"}, {"pose", bridge::poseJson(target)}, {"symmetry", symmetry}},
                              d_.opt.requestTimeoutS);
    return bridge::poseFromJson(r["pose"]);
  }
  void setGripper(bool closed) override { gripper({{"op", "gripper"}, {"close", closed}}); }
  void openGripperTo(double width) override { gripper({{"op", "gripper"}, {"close", false}, {"width", width}}); }
  double fingertipReach() const override { return d_.helloReply.value("fingertip_reach", 0.0); }
  bool holding() const override { return state().value("holding", false); }
  void holdHere() override { d_.request({{"op", "hold"}}, d_.opt.requestTimeoutS); }
  JointState jointState() const override { return d_.jointState(); }

private:
  void gripper(const json& req) {
    const json r = d_.request(req, d_.opt.requestTimeoutS);
    if (r.contains("refused") && r["refused"].is_string()) d_.event("gripper: " + r["refused"].get<std::string>());
  }
  json state() const {
    json s = d_.request({{"op", "state"}}, d_.opt.requestTimeoutS);
    if (!s.contains("pose")) throw Error("robot", "the state from " + d_.url + " has no pose");
    return s;
  }
  RobotBridgeEnvironment::Impl& d_;
};

} // namespace

RobotBridgeEnvironment::RobotBridgeEnvironment(const std::string& url, RobotBridgeOptions options)
    : d(std::make_unique<Impl>(url, std::move(options))) {
  d->hello();
  d->camera = std::make_unique<BridgeCamera>(*d);
  d->arm = std::make_unique<BridgeArm>(*d);
}

RobotBridgeEnvironment::~RobotBridgeEnvironment() = default;

std::string RobotBridgeEnvironment::task() const { return d->helloReply.value("task", std::string()); }
std::string RobotBridgeEnvironment::instruction() const { return d->helloReply.value("instruction", std::string()); }
RgbdCamera& RobotBridgeEnvironment::camera() { return *d->camera; }
Arm& RobotBridgeEnvironment::arm() { return *d->arm; }
const std::string& RobotBridgeEnvironment::url() const { return d->url; }
std::string RobotBridgeEnvironment::serverName() const { return d->helloReply.value("server", std::string()); }

std::vector<std::string> RobotBridgeEnvironment::capabilities() const {
  std::vector<std::string> c;
  if (d->helloReply.contains("capabilities") && d->helloReply["capabilities"].is_array())
    for (const auto& x : d->helloReply["capabilities"])
      if (x.is_string()) c.push_back(x.get<std::string>());
  return c;
}

std::string RobotBridgeEnvironment::hardware() const { return d->helloReply.value("hardware", std::string()); }
bool RobotBridgeEnvironment::drivesRealArm() const { return bridge::isRealHardware(hardware()); }

Verdict RobotBridgeEnvironment::judge() {
  const auto caps = capabilities();
  if (std::find(caps.begin(), caps.end(), "judge") == caps.end())
    throw Error("robot", "the robot at " + d->url + " has no judge (a real robot's success is the operator's call)");
  const json r = d->request({{"op", "judge"}}, d->opt.requestTimeoutS);
  Verdict v;
  v.success = r.value("success", false);
  v.progress = r.value("progress", 0.0);
  v.threshold = r.value("threshold", 0.0);
  v.quantity = r.value("quantity", std::string());
  v.mechanism = r.value("mechanism", std::string());
  return v;
}

std::vector<std::string> RobotBridgeEnvironment::safetyEvents() const {
  std::lock_guard<std::mutex> l(d->m);
  return d->events;
}

bool RobotBridgeEnvironment::emergencyStop(const std::string& reason) {
  if (!d->helloReply.contains("control") || !d->helloReply["control"].is_string()) return false;
  d->event("stop: emergency stop sent (" + reason + ")");
  // Its own socket: the command channel may be waiting for a motion's reply on another thread.
  zmq::socket_t s = connected(d->ctx, d->helloReply["control"].get<std::string>());
  s.send(zmq::buffer(json({{"op", "stop"}, {"v", bridge::kProtocolVersion}, {"reason", reason}}).dump()),
         zmq::send_flags::none);
  if (!waitReadable(s, d->opt.requestTimeoutS, {})) return false;
  zmq::message_t r;
  (void)s.recv(r);
  return true;
}

void RobotBridgeEnvironment::recover() { d->request({{"op", "recover"}}, d->opt.requestTimeoutS); }

void RobotBridgeEnvironment::shutdownServer() { d->request({{"op", "shutdown"}}, d->opt.requestTimeoutS); }

} // namespace adarpg
