#include "core/robot/RobotProbe.h"

#include "core/robot/BridgeProtocol.h"

#include <nlohmann/json.hpp>
#include <zmq.hpp>

namespace adarpg {
namespace {

using nlohmann::json;

/// One request and its one-frame reply on a fresh REQ socket; false with `error` on a timeout
/// or a reply that is not a JSON object.
bool ask(const std::string& url, const json& request, double timeoutS, json& reply, std::string& error) {
  try {
    zmq::context_t ctx{1};
    zmq::socket_t s(ctx, zmq::socket_type::req);
    s.set(zmq::sockopt::linger, 0);
    s.set(zmq::sockopt::sndtimeo, 1000);
    s.set(zmq::sockopt::rcvtimeo, int(timeoutS * 1000));
    s.set(zmq::sockopt::maxmsgsize, int64_t(1 << 20));
    s.connect(url);
    json req = request;
    req["v"] = bridge::kProtocolVersion;
    if (!s.send(zmq::buffer(req.dump()), zmq::send_flags::none)) {
      error = "could not send '" + req.value("op", std::string()) + "' to " + url;
      return false;
    }
    zmq::message_t m;
    if (!s.recv(m)) {
      error = "no reply from " + url + " to '" + req.value("op", std::string()) + "' within " +
              std::to_string(int(timeoutS * 1000)) + " ms";
      return false;
    }
    reply = json::parse(m.to_string(), nullptr, false);
    if (!reply.is_object()) {
      error = "the reply from " + url + " is not a JSON object";
      return false;
    }
    if (!reply.value("ok", false)) {
      error = url + ": " +
              (reply.contains("error") && reply["error"].is_string() ? reply["error"].get<std::string>()
                                                                     : std::string("refused"));
      return false;
    }
    return true;
  } catch (const zmq::error_t& e) {
    error = url + ": " + e.what();
    return false;
  }
}

std::string text(const json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

RobotControlStatus controlStatus(bool ok, const std::string& error, const json& r) {
  RobotControlStatus c;
  c.ok = ok;
  c.error = error;
  if (!ok) return c;
  c.moving = r.value("moving", false);
  c.stopped = r.value("stopped", false);
  c.stopReason = text(r, "stop_reason");
  return c;
}

} // namespace

RobotProbe probeRobot(const std::string& url, double timeoutS) {
  RobotProbe p;
  if (url.rfind("tcp://", 0) != 0) {
    p.error = "the robot URL '" + url + "' is not tcp://HOST:PORT";
    return p;
  }
  json r;
  if (!ask(url, {{"op", "task"}}, timeoutS, r, p.error)) return p;
  p.server = text(r, "server");
  p.task = text(r, "task");
  p.instruction = text(r, "instruction");
  p.control = text(r, "control");
  p.hardware = text(r, "hardware");
  if (p.control.empty()) {
    p.error = url + " names no control endpoint in its task reply (a server of an older protocol revision)";
    return p;
  }
  p.ok = true;
  return p;
}

RobotControlStatus controlHeartbeat(const std::string& control, double timeoutS) {
  json r;
  std::string error;
  const bool ok = ask(control, {{"op", "heartbeat"}}, timeoutS, r, error);
  return controlStatus(ok, error, r);
}

RobotControlStatus controlStop(const std::string& control, const std::string& reason, double timeoutS) {
  json r;
  std::string error;
  const bool ok = ask(control, {{"op", "stop"}, {"reason", reason}}, timeoutS, r, error);
  return controlStatus(ok, error, r);
}

} // namespace adarpg
