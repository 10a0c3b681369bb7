#!/usr/bin/env python3
"""Robot-side server of the AdaRPG robot bridge (docs/robot.md).

  python3 serve.py --driver franka-realsense --robot-ip 172.16.0.2 --calibration handeye.yaml
  python3 serve.py --driver stand-in --bind tcp://127.0.0.1:0 --json   # no hardware: a labelled stand-in
"""
import argparse
import json
import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from adarpg_robot_server.calibration import CalibrationError, read_calibration  # noqa: E402
from adarpg_robot_server.protocol import BridgeServer  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--driver", choices=["franka-realsense", "stand-in"], required=True)
    ap.add_argument("--bind", default="tcp://127.0.0.1:5555",
                    help="command endpoint: the robot PC's own address (hello names the control endpoint beside it, "
                         "so not 0.0.0.0); port 0: a free port")
    ap.add_argument("--control", help="control endpoint (default: the port after --bind)")
    ap.add_argument("--robot-ip", help="the Franka controller's address (franka-realsense)")
    ap.add_argument("--calibration", help="camera-to-robot calibration, .json or easy_handeye .yaml")
    ap.add_argument("--heartbeat-timeout", type=float, default=1.0)
    ap.add_argument("--max-speed", type=float, default=0.25)
    ap.add_argument("--max-force", type=float, default=60.0)
    ap.add_argument("--json", action="store_true", help="print the bound endpoints as one JSON line")
    ap.add_argument("--declare-real", action="store_true",
                    help="stand-in only: say in hello that this is a real arm (it is not), for trying the client's "
                         "real-arm guards (step mode, motion confirmation) without one")
    a = ap.parse_args()
    try:
        T = read_calibration(a.calibration) if a.calibration else None
    except CalibrationError as e:
        print("robot-server: calibration: %s" % e, file=sys.stderr)
        return 2
    if a.declare_real and a.driver != "stand-in":
        print("robot-server: --declare-real is for the stand-in driver", file=sys.stderr)
        return 2
    if a.driver == "stand-in":
        from adarpg_robot_server.standin import StandInDriver
        driver = StandInDriver(calibration=T, declare_real=a.declare_real)
    else:
        if not a.robot_ip or T is None:
            print("robot-server: franka-realsense needs --robot-ip and --calibration", file=sys.stderr)
            return 2
        from adarpg_robot_server.franka_realsense import FrankaRealSenseDriver
        try:
            driver = FrankaRealSenseDriver(a.robot_ip, T)
        except RuntimeError as e:
            print("robot-server: %s" % e, file=sys.stderr)
            return 2
    server = BridgeServer(driver, a.bind, a.control, a.heartbeat_timeout, a.max_speed, a.max_force)
    quit_flag = []
    signal.signal(signal.SIGTERM, lambda *_: quit_flag.append(1))
    signal.signal(signal.SIGINT, lambda *_: quit_flag.append(1))
    if a.json:
        print(json.dumps({"endpoint": server.endpoint, "control": server.control_endpoint,
                          "driver": a.driver}), flush=True)
    else:
        print("robot-server: %s on %s (control %s)" % (a.driver, server.endpoint, server.control_endpoint),
              file=sys.stderr)
    server.run(lambda: bool(quit_flag))
    return 0


if __name__ == "__main__":
    sys.exit(main())
