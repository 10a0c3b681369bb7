"""FrankaRealSenseDriver: a Franka Emika Panda through panda-py (libfranka's Python binding)
and an Intel RealSense camera through pyrealsense2. Both are imported when the driver is made,
so the server and its stand-in run without them. Install and run: robot-server/README.md.

Not tested here (no arm, no camera on the build machine): the motions use panda-py's
Cartesian impedance controller with the server's speed limit applied to the path's timing, and
stop on a measured external force above the force limit."""
import math
import time

from .driver import Capture, Driver, Info, Motion, Pose, State


class FrankaRealSenseDriver(Driver):
    TICK_S = 0.01
    # Franka Panda joint limits (radians), from the robot's datasheet.
    Q_LOWER = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
    Q_UPPER = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
    # Fingertip centre below the flange: panda-py reports the flange with the default EE frame.
    FINGERTIP_OFFSET_M = 0.1034

    def __init__(self, robot_ip, T_world_cam, width=640, height=480, fps=30):
        try:
            import panda_py
            import panda_py.controllers
            import panda_py.libfranka
        except ImportError as e:
            raise RuntimeError("the Franka driver needs panda-py (pip install panda-python): %s" % e)
        try:
            import pyrealsense2 as rs
        except ImportError as e:
            raise RuntimeError("the RealSense driver needs pyrealsense2 (pip install pyrealsense2): %s" % e)
        import numpy as np
        self.np, self.rs, self.panda_py = np, rs, panda_py
        self.panda = panda_py.Panda(robot_ip)
        self.hand = panda_py.libfranka.Gripper(robot_ip)
        self.T_world_cam = list(T_world_cam)
        self.pipeline = rs.pipeline()
        cfg = rs.config()
        cfg.enable_stream(rs.stream.color, width, height, rs.format.rgb8, fps)
        cfg.enable_stream(rs.stream.depth, width, height, rs.format.z16, fps)
        profile = self.pipeline.start(cfg)
        self.depth_scale = profile.get_device().first_depth_sensor().get_depth_scale()
        self.align = rs.align(rs.stream.color)
        self.holding = False

    def info(self):
        return Info(server="adarpg-robot-server franka-realsense", camera="realsense", arm="franka-panda",
                    joint_limits={"lower": self.Q_LOWER, "upper": self.Q_UPPER},
                    joint_names=["panda_joint%d" % i for i in range(1, 8)], hardware="real")

    def capture(self):
        frames = self.align.process(self.pipeline.wait_for_frames())
        color, depth = frames.get_color_frame(), frames.get_depth_frame()
        intr = color.profile.as_video_stream_profile().intrinsics
        np = self.np
        rgb = np.asanyarray(color.get_data()).astype(np.uint8)
        d = np.asanyarray(depth.get_data()).astype(np.float32) * self.depth_scale
        d[d <= 0] = np.nan
        return Capture(intr.width, intr.height, intr.fx, intr.fy, intr.ppx, intr.ppy, self.T_world_cam,
                       rgb.tobytes(), d.astype("<f4").tobytes(), "realsense")

    def _fingertip(self):
        np = self.np
        T = np.array(self.panda.get_pose())
        p = T[:3, 3] + T[:3, 2] * self.FINGERTIP_OFFSET_M
        q = self.panda.get_orientation(scalar_first=True)
        return Pose([float(v) for v in p], [float(v) for v in q])

    def state(self):
        s = self.panda.get_state()
        return State(pose=self._fingertip(), holding=self.holding, joints=list(s.q),
                     gripper_width=float(self.hand.read_once().width), wrench=list(s.O_F_ext_hat_K))

    def move_to(self, target, limits, max_seconds, should_stop):
        np = self.np
        start = self._fingertip()
        dist = math.dist(start.p, target.p)
        duration = max(dist / limits.max_speed, 0.5)
        ctrl = self.panda_py.controllers.CartesianImpedance()
        self.panda.start_controller(ctrl)
        t0 = time.monotonic()
        try:
            with self.panda.create_context(frequency=1.0 / self.TICK_S, max_runtime=max_seconds) as ctx:
                while ctx.ok():
                    elapsed = time.monotonic() - t0
                    s = min(1.0, elapsed / duration)
                    p = np.array(start.p) + s * (np.array(target.p) - np.array(start.p))
                    # The controller tracks the flange: step back from the fingertip along the approach axis.
                    T = self.panda_py.fk(self.panda.q)
                    flange = p - T[:3, 2] * self.FINGERTIP_OFFSET_M
                    q = target.q
                    ctrl.set_control(flange, np.array([q[1], q[2], q[3], q[0]]))
                    why = should_stop()
                    if why:
                        return Motion(False, False, elapsed, "stopped: " + why)
                    force = float(np.linalg.norm(self.panda.get_state().O_F_ext_hat_K[:3]))
                    if force > limits.max_force:
                        return Motion(False, True, elapsed, "force %.0f N above the limit of %.0f N" %
                                      (force, limits.max_force))
                    if s >= 1.0 and math.dist(self._fingertip().p, target.p) < 0.005:
                        return Motion(True, False, elapsed, "")
            return Motion(False, False, time.monotonic() - t0, "timed out after %.3g s" % max_seconds)
        finally:
            self.panda.stop_controller()

    def gripper(self, close, force, width=None):
        if close:
            self.holding = bool(self.hand.grasp(0.0, 0.05, force, 0.08, 0.08))
        else:
            self.hand.move(min(0.08, width) if width else 0.08, 0.1)
            self.holding = False
        return self.holding

    def hold(self):
        self.panda.stop_controller()

    def stop(self, reason):
        self.panda.stop_controller()
        try:
            self.hand.stop()
        except Exception:
            pass

    def close(self):
        self.pipeline.stop()
