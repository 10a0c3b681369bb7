#include "core/robot/RobotBridgeServer.h"
#include "core/common/Error.h"

#include <nlohmann/json.hpp>
#include <zmq.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace adarpg {
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

/// "tcp://host:0" as ZeroMQ's wildcard port; other endpoints unchanged.
std::string bindable(const std::string& e) {
  if (e.size() > 2 && e.compare(e.size() - 2, 2, ":0") == 0) return e.substr(0, e.size() - 1) + "*";
  return e;
}

/// The control endpoint beside `command`: the next port, or a free one for a free command port.
std::string controlBeside(const std::string& command) {
  const auto colon = command.rfind(':');
  if (colon == std::string::npos) return command + "-control";
  const std::string port = command.substr(colon + 1);
  if (port == "0" || port == "*") return command.substr(0, colon + 1) + "*";
  try {
    return command.substr(0, colon + 1) + std::to_string(std::stoi(port) + 1);
  } catch (const std::exception&) {
    return command.substr(0, colon + 1) + "*";
  }
}

json fail(const std::string& why) { return {{"ok", false}, {"error", why}}; }

std::string fmt(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

} // namespace

struct RobotBridgeServer::Impl {
  Environment& env;
  RobotBridgeServerOptions opt;
  zmq::context_t ctx{1};
  zmq::socket_t cmd{ctx, zmq::socket_type::rep};
  zmq::socket_t ctl{ctx, zmq::socket_type::rep};
  std::string cmdEndpoint, ctlEndpoint;

  bool session = false; ///< a hello was answered: heartbeats are watched
  double heartbeatS = 1.0;
  Clock::time_point lastHeard = Clock::now();
  std::string stopped; ///< why the arm was stopped; motions are refused until recover/hello
  bool moving = false;
  bool stopAsked = false; ///< during the motion under way
  bool shutdown = false;
  std::function<bool()> quit;

  Impl(Environment& e, RobotBridgeServerOptions o) : env(e), opt(std::move(o)) {
    for (zmq::socket_t* s : {&cmd, &ctl}) {
      s->set(zmq::sockopt::linger, 0);
      // A hard bound below the protocol's own: bigger messages drop the connection before
      // they are held in memory; smaller ones over kMaxRequestBytes get an error reply.
      s->set(zmq::sockopt::maxmsgsize, int64_t(16 * 1024 * 1024));
    }
    const std::string control = opt.control.empty() ? controlBeside(opt.bind) : opt.control;
    try {
      cmd.bind(bindable(opt.bind));
    } catch (const zmq::error_t& x) {
      throw Error("robot", "cannot bind the robot bridge to " + opt.bind + ": " + x.what());
    }
    try {
      ctl.bind(bindable(control));
    } catch (const zmq::error_t& x) {
      throw Error("robot", "cannot bind the robot bridge's control channel to " + control + ": " + x.what());
    }
    cmdEndpoint = cmd.get(zmq::sockopt::last_endpoint);
    ctlEndpoint = ctl.get(zmq::sockopt::last_endpoint);
    heartbeatS = opt.heartbeatTimeoutS;
    // Every physics step of a motion is a control tick: stops and heartbeats are read there.
    // The scene may outlive this server: its observer then finds no server and does nothing.
    alive = std::make_shared<Impl*>(this);
    env.addStepObserver([cell = std::weak_ptr<Impl*>(alive)] {
      if (const auto p = cell.lock(); p && *p) (*p)->tick();
    });
  }
  std::shared_ptr<Impl*> alive;

  void heard() { lastHeard = Clock::now(); }

  double silentS() const { return std::chrono::duration<double>(Clock::now() - lastHeard).count(); }

  /// Reads one whole request (all its frames); returns false with `error` set when it is not
  /// one JSON object of bounded size.
  bool receive(zmq::socket_t& s, json& req, std::string& error) {
    zmq::message_t m;
    if (!s.recv(m, zmq::recv_flags::dontwait)) return false;
    std::size_t parts = 1, bytes = m.size();
    std::string text = m.to_string();
    while (m.more()) { // drain the rest so the socket can answer
      zmq::message_t more;
      if (!s.recv(more)) break;
      ++parts;
      bytes += more.size();
      m = std::move(more);
    }
    heard();
    if (parts != 1)
      error = "a request is one frame; this one had " + std::to_string(parts);
    else if (bytes > bridge::kMaxRequestBytes)
      error = "the request has " + std::to_string(bytes) + " bytes, above the limit of " +
              std::to_string(bridge::kMaxRequestBytes);
    else {
      req = json::parse(text, nullptr, false);
      if (req.is_discarded())
        error = "the request is not JSON";
      else if (!req.is_object() || !req.contains("op") || !req["op"].is_string())
        error = "a request is a JSON object with a string \"op\"";
      else if (req.contains("v") && req["v"] != json(bridge::kProtocolVersion))
        error = "protocol version " + req["v"].dump() + " is not supported: this server speaks version " +
                std::to_string(bridge::kProtocolVersion);
    }
    return true;
  }

  void reply(zmq::socket_t& s, const json& j) { s.send(zmq::buffer(j.dump()), zmq::send_flags::none); }

  void stopArm(const std::string& why) {
    if (stopped.empty()) stopped = why;
    if (moving) { // seen within this control tick; the motion's reply says why it ended
      stopAsked = true;
      env.arm().requestStop(why);
    } else {
      env.arm().holdHere();
    }
  }

  /// The control channel, and the heartbeat watch: run between requests and at every tick.
  void serviceControl() {
    for (int i = 0; i < 16; ++i) { // bounded: a flood of heartbeats cannot starve the motion
      json req;
      std::string error;
      if (!receive(ctl, req, error)) break;
      if (!error.empty()) {
        reply(ctl, fail(error));
        continue;
      }
      const std::string op = req["op"].get<std::string>();
      if (op == "stop")
        stopArm("emergency stop: " + req.value("reason", std::string("stop message")));
      else if (op != "heartbeat") {
        reply(ctl, fail("the control channel takes heartbeat and stop, not '" + op + "'"));
        continue;
      }
      reply(ctl, {{"ok", true}, {"moving", moving}, {"stopped", !stopped.empty()}, {"stop_reason", stopped}});
    }
    if (session && stopped.empty() && silentS() > heartbeatS)
      stopArm("no heartbeat from the client for " + fmt(silentS()) + " s (timeout " + fmt(heartbeatS) + " s)");
    if (quit && quit() && moving && !stopAsked) {
      stopAsked = true;
      env.arm().requestStop("the server is shutting down");
    }
  }

  void tick() {
    if (moving) serviceControl();
  }

  /// Clamps or refuses the limits a motion asks for; fills `safety` with what was done.
  bool applyLimits(const json& req, json& safety, std::string& refusal) {
    bridge::MotionLimits want = opt.caps;
    if (req.contains("limits") && req["limits"].is_object()) {
      const json& l = req["limits"];
      if (l.contains("max_speed") && l["max_speed"].is_number()) want.maxSpeed = l["max_speed"].get<double>();
      if (l.contains("max_force") && l["max_force"].is_number()) want.maxForce = l["max_force"].get<double>();
    }
    if (!(want.maxSpeed > 0) || !(want.maxForce > 0)) {
      refusal = "refused: the speed and force limits must be positive";
      safety.push_back(refusal);
      return false;
    }
    if (want.maxSpeed > opt.caps.maxSpeed) {
      safety.push_back("limit: max_speed " + fmt(want.maxSpeed) + " m/s clamped to the server's " +
                       fmt(opt.caps.maxSpeed) + " m/s");
      want.maxSpeed = opt.caps.maxSpeed;
    }
    if (want.maxForce > opt.caps.maxForce) {
      safety.push_back("limit: max_force " + fmt(want.maxForce) + " N clamped to the server's " +
                       fmt(opt.caps.maxForce) + " N");
      want.maxForce = opt.caps.maxForce;
    }
    if (want.maxSpeed < opt.arm.maxSpeed)
      refusal = "refused: the arm moves at " + fmt(opt.arm.maxSpeed) + " m/s, above the limit of " +
                fmt(want.maxSpeed) + " m/s";
    else if (want.maxForce < opt.arm.maxForce)
      refusal = "refused: the arm pushes up to " + fmt(opt.arm.maxForce) + " N, above the limit of " +
                fmt(want.maxForce) + " N";
    if (!refusal.empty()) safety.push_back(refusal);
    return refusal.empty();
  }

  json motion(const std::string& op, const json& req) {
    json safety = json::array();
    MotionResult r;
    double maxS = 6;
    if (req.contains("max_seconds")) {
      if (!req["max_seconds"].is_number() || !(req["max_seconds"].get<double>() > 0) ||
          req["max_seconds"].get<double>() > 600)
        return fail("max_seconds is a number of seconds in (0, 600]");
      maxS = req["max_seconds"].get<double>();
    }
    Pose target;
    if (op != "move_clear") target = bridge::poseFromJson(req.contains("pose") ? req["pose"] : json());
    std::string refusal;
    if (!session) {
      r.note = "refused: no session (send hello first)";
      safety.push_back(r.note);
    } else if (!stopped.empty()) {
      r.note = "refused: the arm is stopped (" + stopped + "); send recover";
      safety.push_back(r.note);
    } else if (!applyLimits(req, safety, refusal)) {
      r.note = refusal;
    } else {
      moving = true;
      stopAsked = false;
      try {
        if (op == "move_to")
          r = env.arm().moveTo(target, maxS);
        else if (op == "move_free")
          r = env.arm().moveFree(target, maxS);
        else
          r = env.arm().moveClear(maxS);
      } catch (...) {
        moving = false;
        throw;
      }
      moving = false;
      if (stopAsked) {
        if (r.note.rfind("stopped", 0) != 0) r.note = "stopped: " + stopped + (r.note.empty() ? "" : "; " + r.note);
        r.reached = false;
        safety.push_back(r.note);
      }
    }
    json j = bridge::motionJson(r);
    j["ok"] = true;
    j["pose"] = bridge::poseJson(env.arm().endEffector());
    j["holding"] = env.arm().holding();
    j["safety"] = safety;
    return j;
  }

  json hello(const json& req) {
    if (!req.contains("protocol") || req["protocol"] != json(bridge::kProtocolVersion))
      return fail("protocol version " + (req.contains("protocol") ? req["protocol"].dump() : std::string("(none)")) +
                  " is not supported: this server speaks version " + std::to_string(bridge::kProtocolVersion));
    session = true;
    stopped.clear();
    heartbeatS = opt.heartbeatTimeoutS;
    if (req.contains("heartbeat_s") && req["heartbeat_s"].is_number() && req["heartbeat_s"].get<double>() > 0)
      heartbeatS = std::clamp(req["heartbeat_s"].get<double>(), 0.05, opt.heartbeatTimeoutS);
    json caps = {"capture", "state", "motion", "gripper", "stop", "heartbeat"};
    if (opt.judge) caps.push_back("judge");
    const JointState joints = env.arm().jointState();
    if (!joints.empty()) caps.push_back("joint_state");
    json reply = {{"ok", true},
                  {"protocol", bridge::kProtocolVersion},
                  {"server", opt.name},
                  {"capabilities", caps},
                  {"control", ctlEndpoint},
                  {"heartbeat_s", heartbeatS},
                  {"limits", {{"max_speed", opt.caps.maxSpeed}, {"max_force", opt.caps.maxForce}}},
                  {"task", env.task()},
                  {"instruction", env.instruction()},
                  {"camera", env.camera().name()},
                  {"arm", env.arm().name()},
                  {"hardware", opt.hardware}};
    if (!joints.names.empty()) reply["joint_names"] = joints.names;
    if (env.arm().fingertipReach() > 0) reply["fingertip_reach"] = env.arm().fingertipReach();
    return reply;
  }

  /// Answers one command; capture replies go out as several frames here and return null.
  json handle(const json& req) {
    const std::string op = req["op"].get<std::string>();
    if (op == "hello") return hello(req);
    if (op == "heartbeat") return {{"ok", true}};
    if (op == "task" || op == "instruction")
      return {{"ok", true},         {"task", env.task()},       {"instruction", env.instruction()},
              {"server", opt.name}, {"hardware", opt.hardware}, {"control", ctlEndpoint}};
    if (op == "capture") {
      const Frame f = env.camera().capture();
      std::vector<bridge::Plane> planes;
      json h = bridge::frameHeader(f, planes);
      h["ok"] = true;
      h["camera"] = env.camera().name();
      cmd.send(zmq::buffer(h.dump()), zmq::send_flags::sndmore);
      for (std::size_t i = 0; i < planes.size(); ++i) {
        const auto [data, size] = bridge::planeBytes(f, planes[i]);
        cmd.send(zmq::const_buffer(data, size),
                 i + 1 < planes.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
      }
      return nullptr;
    }
    if (op == "state") {
      const JointState joints = env.arm().jointState();
      return {{"ok", true},
              {"pose", bridge::poseJson(env.arm().endEffector())},
              {"holding", env.arm().holding()},
              {"joints", joints.empty() ? json(nullptr) : json(joints.positions)},
              {"gripper_width", joints.gripperWidth >= 0 ? json(joints.gripperWidth) : json(nullptr)},
              {"wrench", nullptr},
              {"stopped", !stopped.empty()},
              {"stop_reason", stopped}};
    }
    if (op == "move_to" || op == "move_free" || op == "move_clear") return motion(op, req);
    if (op == "gripper") {
      if (!req.contains("close") || !req["close"].is_boolean()) return fail("gripper takes \"close\": true or false");
      if (!stopped.empty())
        return {{"ok", true}, {"holding", env.arm().holding()}, {"refused", "the arm is stopped (" + stopped + ")"}};
      if (req.contains("width")) { // opening to a width (the fingers shaped to a part)
        if (req["close"].get<bool>() || !req["width"].is_number() || !std::isfinite(req["width"].get<double>()) ||
            req["width"].get<double>() <= 0)
          return fail("gripper \"width\" is a positive number of metres, given only to open");
        env.arm().openGripperTo(req["width"].get<double>());
      } else {
        env.arm().setGripper(req["close"].get<bool>());
      }
      return {{"ok", true}, {"holding", env.arm().holding()}};
    }
    if (op == "hold") {
      env.arm().holdHere();
      return {{"ok", true}, {"pose", bridge::poseJson(env.arm().endEffector())}};
    }
    if (op == "roomiest_roll") {
      const Pose p = bridge::poseFromJson(req.contains("pose") ? req["pose"] : json());
      const double sym = req.contains("symmetry") && req["symmetry"].is_number() ? req["symmetry"].get<double>() : 0.0;
      return {{"ok", true}, {"pose", bridge::poseJson(env.arm().roomiestRoll(p, sym))}};
    }
    if (op == "stop") {
      stopArm("emergency stop: " + req.value("reason", std::string("stop message")));
      return {{"ok", true}, {"stopped", true}, {"stop_reason", stopped}};
    }
    if (op == "recover") {
      stopped.clear();
      return {{"ok", true}};
    }
    if (op == "judge") {
      if (!opt.judge) return fail("this robot has no judge (judge is simulation only)");
      const Verdict v = env.judge();
      return {{"ok", true},
              {"success", v.success},
              {"progress", v.progress},
              {"threshold", v.threshold},
              {"quantity", v.quantity},
              {"mechanism", v.mechanism}};
    }
    if (op == "shutdown") {
      shutdown = true;
      return {{"ok", true}};
    }
    return fail("unknown request '" + op + "'");
  }

  void serviceCommand() {
    json req;
    std::string error;
    if (!receive(cmd, req, error)) return;
    if (!error.empty()) return reply(cmd, fail(error));
    json answer;
    try {
      answer = handle(req);
    } catch (const Error& e) {
      answer = fail(e.stage() + ": " + e.what());
    } catch (const json::exception& e) {
      answer = fail(std::string("malformed request: ") + e.what());
    } catch (const std::exception& e) {
      answer = fail(std::string("the server failed: ") + e.what());
    }
    if (!answer.is_null()) reply(cmd, answer);
  }

  void run() {
    while (!shutdown && !(quit && quit())) {
      zmq::pollitem_t items[] = {{static_cast<void*>(cmd), 0, ZMQ_POLLIN, 0},
                                 {static_cast<void*>(ctl), 0, ZMQ_POLLIN, 0}};
      try {
        zmq::poll(items, 2, std::chrono::milliseconds(50));
      } catch (const zmq::error_t& e) {
        if (e.num() == EINTR) continue; // a signal: the quit check decides
        throw;
      }
      serviceControl();
      if (items[0].revents & ZMQ_POLLIN) serviceCommand();
    }
  }
};

RobotBridgeServer::RobotBridgeServer(Environment& env, RobotBridgeServerOptions options)
    : d(std::make_unique<Impl>(env, std::move(options))) {}
RobotBridgeServer::~RobotBridgeServer() = default;
std::string RobotBridgeServer::endpoint() const { return d->cmdEndpoint; }
std::string RobotBridgeServer::controlEndpoint() const { return d->ctlEndpoint; }

void RobotBridgeServer::run(const std::function<bool()>& quit) {
  d->quit = quit;
  d->shutdown = false;
  d->run();
  d->quit = {};
}

} // namespace adarpg
