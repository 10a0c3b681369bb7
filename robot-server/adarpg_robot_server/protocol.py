"""The bridge protocol's server side (docs/robot.md), apart from the hardware: two ZeroMQ REP
sockets (command and control), one JSON object per request, the version check and the size
bounds, the heartbeat watch, the stop latch and the speed and force caps. Single-threaded: the
control channel is serviced between requests and at every control tick of a motion."""
import json
import math
import time

import zmq

from . import PROTOCOL_VERSION
from .driver import Limits, Pose

MAX_REQUEST_BYTES = 64 * 1024
MAX_MESSAGE_BYTES = 16 * 1024 * 1024  # larger messages are dropped by ZeroMQ before they are held


class RequestError(Exception):
    pass


def parse_request(frames):
    """One frame, one JSON object of at most 64 KiB with a string op and v == 1 if given."""
    if len(frames) != 1:
        raise RequestError("a request is one frame, this one has %d" % len(frames))
    if len(frames[0]) > MAX_REQUEST_BYTES:
        raise RequestError("the request is %d bytes, above the limit of %d" % (len(frames[0]), MAX_REQUEST_BYTES))
    try:
        req = json.loads(frames[0].decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as e:
        raise RequestError("the request is not JSON: %s" % e)
    if not isinstance(req, dict):
        raise RequestError("the request is not a JSON object")
    if not isinstance(req.get("op"), str):
        raise RequestError("the request has no string 'op'")
    if "v" in req and req["v"] != PROTOCOL_VERSION:
        raise RequestError("protocol version %s is not supported: this server speaks version %d"
                           % (json.dumps(req["v"]), PROTOCOL_VERSION))
    return req


def parse_pose(j):
    if not isinstance(j, dict) or not isinstance(j.get("p"), list) or not isinstance(j.get("q"), list) \
            or len(j["p"]) != 3 or len(j["q"]) != 4:
        raise RequestError('a pose is {"p": [x, y, z], "q": [w, x, y, z]}')
    vals = j["p"] + j["q"]
    if not all(isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) for v in vals):
        raise RequestError("a pose holds finite numbers only")
    n = math.sqrt(sum(v * v for v in j["q"]))
    if n < 1e-9:
        raise RequestError("pose q is a zero quaternion")
    return Pose([float(v) for v in j["p"]], [float(v) / n for v in j["q"]])


def pose_json(p):
    return {"p": list(p.p), "q": list(p.q)}


class BridgeServer:
    def __init__(self, driver, bind, control=None, heartbeat_timeout_s=1.0, max_speed=0.25, max_force=60.0):
        self.driver, self.caps = driver, Limits(max_speed, max_force)
        self.heartbeat_timeout_s = heartbeat_timeout_s
        self.ctx = zmq.Context()
        self.cmd = self._bind(bind)
        self.endpoint = self.cmd.getsockopt_string(zmq.LAST_ENDPOINT)
        if control is None:
            host, port = self.endpoint.rsplit(":", 1)
            control = host + ":" + (str(int(port) + 1) if not bind.endswith(":0") else "0")
        self.ctl = self._bind(control)
        self.control_endpoint = self.ctl.getsockopt_string(zmq.LAST_ENDPOINT)
        self.session = False
        self.heartbeat_s = heartbeat_timeout_s
        self.heard = time.monotonic()
        self.stopped = ""
        self.moving = False
        self.quit = False

    def _bind(self, url):
        s = self.ctx.socket(zmq.REP)
        s.setsockopt(zmq.MAXMSGSIZE, MAX_MESSAGE_BYTES)
        s.setsockopt(zmq.LINGER, 0)
        s.bind(url)
        return s

    # --- the loop -------------------------------------------------------------------------
    def run(self, should_quit=lambda: False):
        poller = zmq.Poller()
        poller.register(self.cmd, zmq.POLLIN)
        poller.register(self.ctl, zmq.POLLIN)
        while not self.quit and not should_quit():
            ready = dict(poller.poll(20))
            if self.ctl in ready:
                self.service_control()
            if self.cmd in ready:
                frames = self.cmd.recv_multipart()
                self.heard = time.monotonic()
                reply = self.handle(frames)
                self.cmd.send_multipart(reply)
            self.watch_heartbeat()
        self.driver.close()
        self.cmd.close()
        self.ctl.close()
        self.ctx.term()

    def service_control(self):
        for _ in range(16):  # bounded: a flood of heartbeats cannot starve a motion
            try:
                frames = self.ctl.recv_multipart(zmq.NOBLOCK)
            except zmq.Again:
                break
            self.heard = time.monotonic()
            try:
                req = parse_request(frames)
            except RequestError as e:
                self.ctl.send_json({"ok": False, "error": str(e)})
                continue
            if req["op"] == "stop":
                self.stop_arm("emergency stop: " + str(req.get("reason", "stop message")))
            elif req["op"] != "heartbeat":
                self.ctl.send_json({"ok": False, "error": "the control channel takes heartbeat and stop, not '%s'"
                                    % req["op"]})
                continue
            self.ctl.send_json({"ok": True, "moving": self.moving, "stopped": bool(self.stopped),
                                "stop_reason": self.stopped})

    def watch_heartbeat(self):
        silent = time.monotonic() - self.heard
        if self.session and not self.stopped and silent > self.heartbeat_s:
            self.stop_arm("no heartbeat from the client for %.3g s (timeout %.3g s)" % (silent, self.heartbeat_s))

    def stop_arm(self, reason):
        if not self.stopped:
            self.stopped = reason
            self.driver.stop(reason)

    def tick(self):
        """Called by the driver at every control tick of a motion: the reason to stop, or None."""
        self.service_control()
        self.watch_heartbeat()
        return self.stopped or None

    # --- requests -------------------------------------------------------------------------
    def handle(self, frames):
        try:
            req = parse_request(frames)
            reply = self.dispatch(req)
        except RequestError as e:
            reply = {"ok": False, "error": str(e)}
        except Exception as e:  # a driver failure is an error reply; the server goes on
            reply = {"ok": False, "error": "%s: %s" % (type(e).__name__, e)}
        if isinstance(reply, list):
            return reply
        return [json.dumps(reply).encode()]

    def dispatch(self, req):
        op = req["op"]
        if op == "hello":
            return self.hello(req)
        if op == "heartbeat":
            return {"ok": True}
        info = self.driver.info()
        if op in ("task", "instruction"):
            return {"ok": True, "task": info.task, "instruction": info.instruction, "server": info.server,
                    "hardware": info.hardware, "control": self.control_endpoint}
        if op == "capture":
            return self.capture()
        if op == "state":
            s = self.driver.state()
            return {"ok": True, "pose": pose_json(s.pose), "holding": s.holding, "joints": s.joints,
                    "gripper_width": s.gripper_width, "wrench": s.wrench, "stopped": bool(self.stopped),
                    "stop_reason": self.stopped}
        if op in ("move_to", "move_free", "move_clear"):
            return self.motion(op, req, info)
        if op == "gripper":
            if self.stopped:
                return {"ok": True, "holding": self.driver.state().holding,
                        "refused": "the arm is stopped (%s)" % self.stopped}
            force = req.get("force", 20.0)
            if not isinstance(force, (int, float)) or not force > 0:
                raise RequestError("gripper force is a positive number of newtons")
            width = req.get("width")
            if width is not None and (req.get("close") or isinstance(width, bool) or not isinstance(width, (int, float))
                                      or not 0 < width < float("inf")):
                raise RequestError('gripper "width" is a positive number of metres, given only to open')
            return {"ok": True, "holding": self.driver.gripper(bool(req.get("close")), min(force, self.caps.max_force),
                                                               width)}
        if op == "hold":
            self.driver.hold()
            return {"ok": True, "pose": pose_json(self.driver.state().pose)}
        if op == "roomiest_roll":
            return {"ok": True, "pose": pose_json(parse_pose(req.get("pose")))}
        if op == "stop":
            self.stop_arm("emergency stop: " + str(req.get("reason", "stop message")))
            return {"ok": True, "stopped": True, "stop_reason": self.stopped}
        if op == "recover":
            self.stopped = ""
            return {"ok": True}
        if op == "shutdown":
            self.quit = True
            return {"ok": True}
        if op == "judge":
            raise RequestError("judge is answered in simulation only; a real scene has no success check")
        raise RequestError("unknown op '%s'" % op)

    def hello(self, req):
        if req.get("protocol") != PROTOCOL_VERSION:
            raise RequestError("protocol version %s is not supported: this server speaks version %d"
                               % (json.dumps(req.get("protocol")), PROTOCOL_VERSION))
        self.session, self.stopped = True, ""
        self.heartbeat_s = self.heartbeat_timeout_s
        hb = req.get("heartbeat_s")
        if isinstance(hb, (int, float)) and hb > 0:
            self.heartbeat_s = min(self.heartbeat_s, float(hb))
        self.heard = time.monotonic()
        info = self.driver.info()
        caps = ["capture", "state", "motion", "gripper", "stop", "heartbeat"]
        if self.driver.state().joints is not None:
            caps.append("joint_state")
        reply = {"ok": True, "protocol": PROTOCOL_VERSION, "server": info.server, "capabilities": caps,
                 "control": self.control_endpoint, "heartbeat_s": self.heartbeat_s,
                 "limits": {"max_speed": self.caps.max_speed, "max_force": self.caps.max_force},
                 "task": info.task, "instruction": info.instruction, "camera": info.camera, "arm": info.arm,
                 "hardware": info.hardware}
        if info.joint_limits:
            reply["joint_limits"] = info.joint_limits
        if info.joint_names:
            reply["joint_names"] = info.joint_names
        if info.fingertip_reach > 0:
            reply["fingertip_reach"] = info.fingertip_reach
        return reply

    def capture(self):
        c = self.driver.capture()
        n = c.width * c.height
        if len(c.rgb) != 3 * n or len(c.depth) != 4 * n:
            raise RuntimeError("the driver's frame planes do not match %dx%d" % (c.width, c.height))
        header = {"ok": True, "width": c.width, "height": c.height,
                  "K": {"fx": c.fx, "fy": c.fy, "cx": c.cx, "cy": c.cy}, "T_world_cam": list(c.T_world_cam),
                  "camera": c.camera,
                  "planes": [{"name": "rgb", "type": "u8", "channels": 3, "bytes": 3 * n},
                             {"name": "depth", "type": "f32", "channels": 1, "bytes": 4 * n}]}
        return [json.dumps(header).encode(), c.rgb, c.depth]

    def limits_for(self, req, info, safety):
        want = Limits(self.caps.max_speed, self.caps.max_force)
        lim = req.get("limits")
        if isinstance(lim, dict):
            if isinstance(lim.get("max_speed"), (int, float)):
                want.max_speed = float(lim["max_speed"])
            if isinstance(lim.get("max_force"), (int, float)):
                want.max_force = float(lim["max_force"])
        if not (want.max_speed > 0 and want.max_force > 0):
            return None, "refused: the speed and force limits must be positive"
        if want.max_speed > self.caps.max_speed:
            safety.append("limit: max_speed %.3g m/s clamped to the server's %.3g m/s"
                          % (want.max_speed, self.caps.max_speed))
            want.max_speed = self.caps.max_speed
        if want.max_force > self.caps.max_force:
            safety.append("limit: max_force %.3g N clamped to the server's %.3g N" % (want.max_force, self.caps.max_force))
            want.max_force = self.caps.max_force
        if want.max_speed < info.min_speed:
            return None, "refused: the arm moves at %.3g m/s, above the limit of %.3g m/s" % (info.min_speed,
                                                                                            want.max_speed)
        if want.max_force < info.min_force:
            return None, "refused: the arm pushes up to %.3g N, above the limit of %.3g N" % (info.min_force,
                                                                                            want.max_force)
        return want, ""

    def motion(self, op, req, info):
        max_s = req.get("max_seconds", 6)
        if not isinstance(max_s, (int, float)) or not 0 < max_s <= 600:
            raise RequestError("max_seconds is a number of seconds in (0, 600]")
        target = parse_pose(req.get("pose")) if op != "move_clear" else None
        safety, note, result = [], "", None
        limits = None
        if not self.session:
            note = "refused: no session (send hello first)"
        elif self.stopped:
            note = "refused: the arm is stopped (%s); send recover" % self.stopped
        else:
            limits, note = self.limits_for(req, info, safety)
        if limits is not None:
            self.moving = True
            try:
                if op == "move_to":
                    result = self.driver.move_to(target, limits, max_s, self.tick)
                elif op == "move_free":
                    result = self.driver.move_free(target, limits, max_s, self.tick)
                else:
                    result = self.driver.move_clear(limits, max_s, self.tick)
            finally:
                self.moving = False
            if self.stopped:
                result.reached = False
                if not result.note.startswith("stopped"):
                    result.note = "stopped: " + self.stopped + ("; " + result.note if result.note else "")
                safety.append(result.note)
        else:
            safety.append(note)
        r = {"ok": True, "reached": bool(result and result.reached), "collided": bool(result and result.collided),
             "seconds": result.seconds if result else 0.0, "note": result.note if result else note}
        s = self.driver.state()
        r.update({"pose": pose_json(s.pose), "holding": s.holding, "safety": safety})
        return r
