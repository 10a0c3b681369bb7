"""The hardware behind the server: one small interface, so the protocol handling does not
depend on an arm or a camera. A driver runs on the server's single thread; motions call
``should_stop()`` at every control tick, which services the control channel and returns the
reason to stop (an emergency stop, a heartbeat timeout) or None."""
from dataclasses import dataclass, field
from typing import Callable, List, Optional


@dataclass
class Pose:
    p: List[float]  # fingertip centre, world (robot base) frame, metres
    q: List[float]  # orientation quaternion w, x, y, z


@dataclass
class Limits:
    max_speed: float  # m/s along the path
    max_force: float  # N before the motion stops


@dataclass
class Motion:
    reached: bool = False
    collided: bool = False
    seconds: float = 0.0
    note: str = ""


@dataclass
class Capture:
    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float
    T_world_cam: List[float]  # 16 numbers, row-major
    rgb: bytes                # width*height*3, row-major from the top row
    depth: bytes              # width*height float32 little-endian metres, NaN where unmeasured
    camera: str = "camera"


@dataclass
class State:
    pose: Pose
    holding: bool = False
    joints: Optional[List[float]] = None
    gripper_width: Optional[float] = None
    wrench: Optional[List[float]] = None


@dataclass
class Info:
    server: str
    camera: str
    arm: str
    task: str = ""
    instruction: str = ""
    joint_limits: Optional[dict] = None  # {"lower": [...], "upper": [...]} radians
    joint_names: Optional[List[str]] = None  # the URDF names of state().joints, in order
    # What the server drives (hello's "hardware"): "real", or "stand-in" for no hardware at all;
    # the client takes a real arm's precautions (step mode, motion confirmation) for "real".
    hardware: str = "real"
    # What the hardware can do at best: a request below either is refused, as the arm cannot
    # go slower or yield earlier than its controller allows.
    min_speed: float = 0.0
    min_force: float = 0.0
    # Metres the closed fingers' ends lie beyond the fingertip centre that poses name, along the
    # approach (hello's "fingertip_reach"): a touch aims the ends, not the centre, at the part.
    # 0 (not sent) where unknown; measure it on the hand.
    fingertip_reach: float = 0.0
    extra: dict = field(default_factory=dict)


StopCheck = Callable[[], Optional[str]]


class Driver:
    """What the server needs of a robot and its camera."""

    def info(self) -> Info:
        raise NotImplementedError

    def capture(self) -> Capture:
        raise NotImplementedError

    def state(self) -> State:
        raise NotImplementedError

    def move_to(self, target: Pose, limits: Limits, max_seconds: float, should_stop: StopCheck) -> Motion:
        """Straight Cartesian line to `target` under `limits`."""
        raise NotImplementedError

    def move_free(self, target: Pose, limits: Limits, max_seconds: float, should_stop: StopCheck) -> Motion:
        """Free-space motion (any path); a driver without a planner moves in a straight line."""
        return self.move_to(target, limits, max_seconds, should_stop)

    def move_clear(self, limits: Limits, max_seconds: float, should_stop: StopCheck) -> Motion:
        return Motion(note="this arm has no clear posture")

    def gripper(self, close: bool, force: float, width: Optional[float] = None) -> bool:
        """Opens (to `width` metres between the fingers when given, else fully) or closes;
        returns whether something is held."""
        raise NotImplementedError

    def hold(self) -> None:
        """Settle at the measured pose."""

    def stop(self, reason: str) -> None:
        """Stop at once and hold (called on a stop or a heartbeat timeout, also when idle)."""
        raise NotImplementedError

    def close(self) -> None:
        pass
