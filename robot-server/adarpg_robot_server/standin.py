"""StandInDriver: a labelled stand-in for tests and dry runs, not a robot. A kinematic point
arm that moves in straight lines at its speed limit in real time (so a stop lands mid-motion),
and a synthetic camera frame: a grey table plane at 1 m with a red square on it."""
import math
import struct
import time

from .driver import Capture, Driver, Info, Motion, Pose, State


class StandInDriver(Driver):
    TICK_S = 0.01
    SPEED = 0.2  # m/s: requests for less are refused, as a real controller's minimum would be

    def __init__(self, width=64, height=48, calibration=None, declare_real=False):
        self.pose = Pose([0.4, 0.0, 0.5], [0.0, 1.0, 0.0, 0.0])
        self.closed = False
        self.width, self.height = width, height
        # The camera pose in the robot base frame; a calibration file replaces it.
        self.T_world_cam = calibration or [1, 0, 0, 0.4, 0, -1, 0, 0.0, 0, 0, -1, 1.0, 0, 0, 0, 1]
        # For trying the client's real-arm guards without an arm: hello then says "real".
        self.declare_real = declare_real

    def info(self):
        return Info(server="adarpg-robot-server stand-in (kinematic point arm, synthetic frames)",
                    camera="stand-in-synthetic", arm="stand-in-point-arm", task="stand-in",
                    instruction="open the box", min_speed=self.SPEED,
                    hardware="real" if self.declare_real else "stand-in")

    def capture(self):
        w, h = self.width, self.height
        rgb = bytearray(w * h * 3)
        for y in range(h):
            for x in range(w):
                i = 3 * (y * w + x)
                inside = w // 3 <= x < 2 * w // 3 and h // 3 <= y < 2 * h // 3
                rgb[i:i + 3] = bytes((200, 30, 30)) if inside else bytes((128, 128, 128))
        depth = struct.pack("<%df" % (w * h), *([1.0] * (w * h)))
        f = 0.8 * w
        return Capture(w, h, f, f, w / 2.0, h / 2.0, list(self.T_world_cam), bytes(rgb), depth, "stand-in-synthetic")

    def state(self):
        return State(pose=Pose(list(self.pose.p), list(self.pose.q)), holding=False,
                     gripper_width=0.0 if self.closed else 0.08)

    def move_to(self, target, limits, max_seconds, should_stop):
        start, t0 = list(self.pose.p), time.monotonic()
        dist = math.dist(start, target.p)
        duration = dist / self.SPEED
        while True:
            elapsed = time.monotonic() - t0
            s = 1.0 if duration <= 0 else min(1.0, elapsed / duration)
            self.pose.p = [a + s * (b - a) for a, b in zip(start, target.p)]
            why = should_stop()
            if why:
                return Motion(False, False, elapsed, "stopped: " + why)
            if s >= 1.0:
                self.pose.q = list(target.q)
                return Motion(True, False, elapsed, "")
            if elapsed > max_seconds:
                return Motion(False, False, elapsed, "timed out after %.3g s" % max_seconds)
            time.sleep(self.TICK_S)

    def gripper(self, close, force, width=None):
        self.closed = bool(close)
        return False

    def stop(self, reason):
        pass  # a point arm stops where its last tick left it
