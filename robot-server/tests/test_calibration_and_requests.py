"""Calibration files (JSON and easy_handeye YAML) and the request checks of the protocol."""
import json
import math
import os
import tempfile
import unittest

from adarpg_robot_server.calibration import CalibrationError, read_calibration
from adarpg_robot_server.protocol import RequestError, parse_pose, parse_request

EASY_HANDEYE = """\
# written by easy_handeye
eye_on_hand: false
robot_base_frame: panda_link0
tracking_base_frame: camera_color_optical_frame
transformation:
  qw: 0.7071067811865476
  qx: 0.0
  qy: 0.0
  qz: 0.7071067811865476
  x: 0.5
  y: -0.25
  z: 0.75
"""


class CalibrationTest(unittest.TestCase):
    def write(self, name, text):
        d = tempfile.mkdtemp()
        path = os.path.join(d, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_easy_handeye_yaml(self):
        T = read_calibration(self.write("handeye.yaml", EASY_HANDEYE))
        # 90 degrees about z: x goes to y.
        for got, want in zip(T, [0, -1, 0, 0.5, 1, 0, 0, -0.25, 0, 0, 1, 0.75, 0, 0, 0, 1]):
            self.assertAlmostEqual(got, want, places=9)

    def test_translation_rotation_yaml_and_json_agree(self):
        yaml = "translation:\n  x: 0.1\n  y: 0.2\n  z: 0.3\nrotation:\n  x: 0\n  y: 0\n  z: 0\n  w: 1\n"
        js = json.dumps({"translation": {"x": 0.1, "y": 0.2, "z": 0.3}, "rotation": {"x": 0, "y": 0, "z": 0, "w": 1}})
        a = read_calibration(self.write("c.yml", yaml))
        b = read_calibration(self.write("c.json", js))
        self.assertEqual(a, b)
        self.assertEqual(a[3], 0.1)
        T = list(range(16))
        self.assertEqual(read_calibration(self.write("t.json", json.dumps({"T_world_cam": T}))), T)

    def test_errors_name_the_file_and_field(self):
        with self.assertRaisesRegex(CalibrationError, r"h\.yaml: 'qw' is missing"):
            read_calibration(self.write("h.yaml", "transformation:\n  x: 1\n  y: 2\n  z: 3\n"))
        with self.assertRaisesRegex(CalibrationError, r"h\.yaml: 'x' is not a number"):
            read_calibration(self.write("h.yaml", EASY_HANDEYE.replace("x: 0.5", "x: half")))
        with self.assertRaisesRegex(CalibrationError, r"norm"):
            read_calibration(self.write("h.yaml", EASY_HANDEYE.replace("qw: 0.7071067811865476", "qw: 3")))
        with self.assertRaisesRegex(CalibrationError, r"b\.yaml:2: expected 'key: value'"):
            read_calibration(self.write("b.yaml", "transformation:\n  - 1\n"))
        with self.assertRaisesRegex(CalibrationError, r"cannot be read"):
            read_calibration("/nonexistent/calibration.json")


class RequestTest(unittest.TestCase):
    def test_bounds_and_version(self):
        self.assertEqual(parse_request([b'{"op": "state", "v": 1}'])["op"], "state")
        for frames, why in [([b"{}", b"{}"], "one frame"), ([b"x" * 70000], "above the limit"),
                            ([b"not json"], "not JSON"), ([b"[1]"], "not a JSON object"), ([b'{"v": 1}'], "no string"),
                            ([b'{"op": "state", "v": 2}'], "version 2 is not supported")]:
            with self.assertRaisesRegex(RequestError, why):
                parse_request(frames)

    def test_pose(self):
        p = parse_pose({"p": [1, 2, 3], "q": [2, 0, 0, 0]})
        self.assertEqual(p.q, [1.0, 0.0, 0.0, 0.0])
        for bad in [None, {"p": [1, 2], "q": [1, 0, 0, 0]}, {"p": [1, 2, 3], "q": [0, 0, 0, 0]},
                    {"p": [1, 2, math.nan], "q": [1, 0, 0, 0]}]:
            with self.assertRaises(RequestError):
                parse_pose(bad)


class HelloTest(unittest.TestCase):
    def test_hello_says_what_the_server_drives(self):
        from adarpg_robot_server.protocol import BridgeServer
        from adarpg_robot_server.standin import StandInDriver
        for declare_real, hardware in [(False, "stand-in"), (True, "real")]:
            server = BridgeServer(StandInDriver(declare_real=declare_real), "tcp://127.0.0.1:0")
            try:
                hello = server.dispatch({"op": "hello", "protocol": 1})
                self.assertEqual(hello["hardware"], hardware)
                self.assertEqual(server.dispatch({"op": "task"})["hardware"], hardware)
                self.assertNotIn("joint_state", hello["capabilities"])  # the point arm has no joints
                self.assertNotIn("fingertip_reach", hello)  # not known: not sent
            finally:
                server.cmd.close()
                server.ctl.close()
                server.ctx.term()


    def test_hello_sends_the_fingertip_reach_a_driver_knows(self):
        from adarpg_robot_server.protocol import BridgeServer
        from adarpg_robot_server.standin import StandInDriver
        driver = StandInDriver()
        info = driver.info()
        info.fingertip_reach = 0.009
        driver.info = lambda: info
        server = BridgeServer(driver, "tcp://127.0.0.1:0")
        try:
            self.assertAlmostEqual(server.dispatch({"op": "hello", "protocol": 1})["fingertip_reach"], 0.009)
        finally:
            server.cmd.close()
            server.ctl.close()
            server.ctx.term()


class GripperTest(unittest.TestCase):
    def test_a_width_opens_the_fingers_that_far_and_bad_ones_are_refused(self):
        from adarpg_robot_server.protocol import BridgeServer
        from adarpg_robot_server.standin import StandInDriver
        driver = StandInDriver()
        seen = []
        opened = driver.gripper
        driver.gripper = lambda close, force, width=None: seen.append((close, width)) or opened(close, force, width)
        server = BridgeServer(driver, "tcp://127.0.0.1:0")
        try:
            server.dispatch({"op": "hello", "protocol": 1})
            self.assertTrue(server.dispatch({"op": "gripper", "close": False, "width": 0.03})["ok"])
            self.assertEqual(seen[-1], (False, 0.03))
            for bad in [{"close": True, "width": 0.03}, {"close": False, "width": -1}, {"close": False, "width": "x"},
                        {"close": False, "width": True}]:
                with self.assertRaisesRegex(RequestError, "width"):
                    server.dispatch(dict(bad, op="gripper"))
        finally:
            server.cmd.close()
            server.ctl.close()
            server.ctx.term()


if __name__ == "__main__":
    unittest.main()
