"""The robot description as hexa-check uses it: SI arrays, frozen.

Conventions (docs/domain.md): base frame at the centre of the base plane, +z from the base towards
the platform; leg i has base joint A_i, unit drive axis u_i, arm plane spanned by e1_i (arm
direction at q = 0) and e2_i = u_i x e1_i, arm length a_i, rod length l_i and platform joint
c_i (platform frame). Elbow B_i = A_i + a_i (cos q_i e1_i + sin q_i e2_i).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from hexa_check.robot.servo import Servo

FloatArray = NDArray[np.float64]


class Geometry(NamedTuple):
    """Plain arrays for the numerical kernels, all SI, leg-major."""

    base_joints: FloatArray  #: A_i, shape (6, 3) [m]
    drive_axes: FloatArray  #: u_i, shape (6, 3), unit
    arm_zero: FloatArray  #: e1_i, shape (6, 3), unit, perpendicular to u_i
    arm_normal: FloatArray  #: e2_i = u_i x e1_i, shape (6, 3)
    arm_lengths: FloatArray  #: a_i, shape (6,) [m]
    rod_lengths: FloatArray  #: l_i, shape (6,) [m]
    platform_joints: FloatArray  #: c_i in the platform frame, shape (6, 3) [m]
    elbow_branch: float  #: sign in q = atan2(Q, P) + sign * acos(K / sqrt(P^2 + Q^2))


class UpsGeometry(NamedTuple):
    """A 6-UPS (Gough-Stewart) robot's leg lines for the numerical kernels, SI, leg-major.

    Leg i runs from the universal joint A_i (base frame) to the spherical joint c_i (platform
    frame); the actuator is its length |C_i - A_i| [m] (docs/domain.md, "Other parallel robots").
    """

    base_joints: FloatArray  #: A_i, shape (6, 3) [m]
    platform_joints: FloatArray  #: c_i in the platform frame, shape (6, 3) [m]


class PusGeometry(NamedTuple):
    """A 6-PUS robot's legs for the numerical kernels, SI, leg-major.

    Leg i: a slider on the rail through A_i with unit direction u_i, at q_i [m] (B_i = A_i + q_i u_i,
    the universal joint), and a rod of length l_i to the spherical joint c_i (platform frame).
    """

    rail_points: FloatArray  #: A_i, shape (6, 3) [m]
    rail_directions: FloatArray  #: u_i, shape (6, 3), unit
    rod_lengths: FloatArray  #: l_i, shape (6,) [m]
    platform_joints: FloatArray  #: c_i in the platform frame, shape (6, 3) [m]
    slider_branch: float  #: sign in q = d.u + sign * sqrt((d.u)^2 - |d|^2 + l^2)


ARCHITECTURES = ("6-RUS", "6-UPS", "6-PUS")  #: robot file ``architecture`` values; 6-RUS (the Hexa) is the default


@dataclass(frozen=True)
class AxisLimits:
    """Per-actuator limits, each shape (6,): velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3]
    for revolute actuators (6-RUS); [m/s], [m/s^2], [m/s^3] for prismatic ones (6-UPS)."""

    velocity: FloatArray
    acceleration: FloatArray
    jerk: FloatArray
    prismatic: bool = False  #: lengths (6-UPS) rather than angles

    @property
    def scale(self) -> float:
        """SI to the unit messages use: degrees for angles, millimetres for lengths."""
        return 1e3 if self.prismatic else 180.0 / np.pi

    @property
    def unit(self) -> str:
        """The unit messages use ("deg" or "mm"), per s^k after it."""
        return "mm" if self.prismatic else "deg"


@dataclass(frozen=True)
class BodyInertia:
    """A rigid body's mass [kg], centre of mass [m] (body frame) and inertia [kg m^2] about it."""

    mass: float
    com: FloatArray
    inertia: FloatArray  #: shape (3, 3)


@dataclass(frozen=True)
class Dynamics:
    """Optional masses for torque (force) estimates and physics models.

    The two leg bodies by architecture (robot file keys): 6-RUS ``arm`` and ``rod``; 6-UPS
    ``cylinder`` (in :attr:`arm`: origin A_i, x along the leg) and ``piston`` (in :attr:`rod`: origin
    at the platform joint C_i, x along the leg); 6-PUS ``slider`` (in :attr:`arm`: origin B_i, x
    along the rail) and ``rod`` (origin B_i, x along the rod).
    """

    platform: BodyInertia
    arm: BodyInertia  #: arm frame: x along the arm (6-UPS: the cylinder; 6-PUS: the slider)
    rod: BodyInertia  #: rod frame: x along the rod (6-UPS: the piston)
    payload: BodyInertia | None = None
    #: actuator effort limits, shape (6,): torques [N m] (6-RUS, ``actuators.torque``) or forces [N]
    #: (6-UPS, 6-PUS, ``actuators.force``)
    torque_limits: FloatArray | None = None


@dataclass(frozen=True)
class Robot:
    """A six-legged parallel robot: a 6-RUS Hexa or a 6-UPS hexapod. Every array is SI and read-only.

    Actuator ("joint") values are angles [rad] on a 6-RUS robot and leg lengths [m] on a 6-UPS one
    (``joint_limits``, the motion and braking limits, every q); :attr:`architecture` says which.
    """

    name: str
    source: str  #: where the numbers come from
    file: str  #: the robot file, or ``builtin:NAME``
    geometry: Geometry | UpsGeometry | PusGeometry  #: by architecture: 6-RUS, 6-UPS, 6-PUS
    home_pose: FloatArray  #: [x y z roll pitch yaw], shape (6,) [m, rad]
    joint_limits: FloatArray  #: active joint range [rad] (6-RUS) or leg stroke [m] (6-UPS), shape (6, 2)
    #: cone axis of the base-side universal joint, shape (6, 3): in the arm frame (x_arm, u x x_arm, u)
    #: on a 6-RUS robot, in the base frame on a 6-UPS one
    universal_cone_axes: FloatArray
    universal_cone_half_angle: float  #: [rad]
    spherical_cone_axes: FloatArray  #: cone axis in the platform frame, shape (6, 3)
    spherical_cone_half_angle: float  #: [rad]
    motion_limits: AxisLimits
    braking_limits: AxisLimits  #: velocity entry unused by a stop; acceleration and jerk used
    rate_hz: float  #: controller rate [Hz]
    stop_threshold_m: float  #: supervisor stops the robot when I falls to this [m]
    release_threshold_m: float  #: escape ends when I reaches this [m]
    escape_linear_speed: float  #: escape speed cap for x, y, z [m/s]
    escape_angular_speed: float  #: escape speed cap for roll, pitch, yaw [rad/s]
    escape_locks: tuple[str, ...] = ()  #: pose components locked during escape, e.g. ("z",)
    description: str = ""
    dynamics: Dynamics | None = None
    servo: Servo = field(default_factory=Servo)  #: arm position servos (physics backends)
    line_of: dict[str, int] = field(default_factory=dict, compare=False, repr=False)
    stop_models: tuple[str, ...] = ("independent",)  #: ``controller.stops``: stop models always checked
    reaction_time_s: float | None = None  #: ``supervision.reaction_time_s`` [s]; None: one controller period
    sha256: str = ""  #: SHA-256 of the robot file's bytes (built-ins: of their shipped text)
    #: ``tool``: the TCP's pose in the platform frame [m, m, m, rad, rad, rad], shape (6,); zeros: none
    tool: FloatArray = field(default_factory=lambda: np.zeros(6), compare=False)
    ros_joint_names: tuple[str, ...] = ()  #: ``ros.joint_names``: ROS names of the six actuators; (): default
    ros_platform_joint: str = ""  #: ``ros.platform_joint``: the platform in MultiDOF messages; "": default
    architecture: str = "6-RUS"  #: one of ARCHITECTURES

    @property
    def hexa(self) -> Geometry:
        """The 6-RUS geometry; an error on any other architecture (for Hexa-only code paths)."""
        if not isinstance(self.geometry, Geometry):
            from hexa_check.errors import HexaCheckError

            raise HexaCheckError(
                f"robot {self.name} is {self.architecture}: this is available for 6-RUS robots only so far"
            )
        return self.geometry

    @property
    def size_m(self) -> float:
        """The robot's length scale for unit-slip checks [m]: its shortest rod (6-RUS) or the
        shortest leg length its stroke allows (6-UPS)."""
        if isinstance(self.geometry, Geometry | PusGeometry):
            return float(np.min(self.geometry.rod_lengths))
        return float(np.min(self.joint_limits[:, 0]))

    @property
    def size_name(self) -> str:
        """What :attr:`size_m` measures, in words ("shortest rod", "shortest leg")."""
        return "shortest leg" if isinstance(self.geometry, UpsGeometry) else "shortest rod"

    @property
    def joint_name(self) -> str:
        """What an actuator value is, in words: "joint angle", "leg length" or "slider position"."""
        return {"6-UPS": "leg length", "6-PUS": "slider position"}.get(self.architecture, "joint angle")

    @property
    def prismatic(self) -> bool:
        """Whether the actuators are prismatic (leg lengths [m]) rather than revolute ([rad])."""
        return self.architecture in ("6-UPS", "6-PUS")

    @property
    def effort_unit(self) -> str:
        """The unit of actuator efforts: "N m" (torques, revolute) or "N" (forces, prismatic)."""
        return "N" if self.prismatic else "N m"

    @property
    def effort_name(self) -> str:
        """What an actuator effort is, in words: "torque" (revolute) or "force" (prismatic)."""
        return "force" if self.prismatic else "torque"

    @property
    def reaction_s(self) -> float:
        """Time from the trip sample to the start of the stop [s] (default: one controller period)."""
        return self.period_s if self.reaction_time_s is None else self.reaction_time_s

    @property
    def period_s(self) -> float:
        """Controller period [s]."""
        return 1.0 / self.rate_hz

    def as_json(self) -> dict[str, object]:
        """The robot's SI description for ``robot show --json``."""
        g = self.geometry
        if isinstance(g, PusGeometry):
            geometry: dict[str, object] = {
                "rail_points": g.rail_points.tolist(),
                "rail_directions": g.rail_directions.tolist(),
                "rod_lengths": g.rod_lengths.tolist(),
                "platform_joints": g.platform_joints.tolist(),
                "slider_branch": int(g.slider_branch),
                "slider_limits": self.joint_limits.tolist(),
            }
        elif isinstance(g, UpsGeometry):
            geometry = {
                "base_joints": g.base_joints.tolist(),
                "platform_joints": g.platform_joints.tolist(),
                "leg_length_limits": self.joint_limits.tolist(),
            }
        else:
            geometry = {
                "base_joints": g.base_joints.tolist(),
                "drive_axes": g.drive_axes.tolist(),
                "arm_zero_directions": g.arm_zero.tolist(),
                "arm_lengths": g.arm_lengths.tolist(),
                "rod_lengths": g.rod_lengths.tolist(),
                "platform_joints": g.platform_joints.tolist(),
                "elbow_branch": int(g.elbow_branch),
            }
        return {
            "name": self.name,
            "architecture": self.architecture,
            "source": self.source,
            "file": self.file,
            **geometry,
            "home_pose": self.home_pose.tolist(),
            "joint_limits": self.joint_limits.tolist(),  #: [rad] (6-RUS) or [m] (6-UPS)
            "universal_cone_half_angle": self.universal_cone_half_angle,
            "spherical_cone_half_angle": self.spherical_cone_half_angle,
            "motion_limits": _limits_json(self.motion_limits),
            "braking_limits": _limits_json(self.braking_limits),
            "stop_threshold": self.stop_threshold_m,
            "release_threshold": self.release_threshold_m,
            "rate_hz": self.rate_hz,
            "stop_models": list(self.stop_models),
            "reaction_time_s": self.reaction_s,
            "sha256": self.sha256,
            "tool": self.tool.tolist(),
            "ros_joint_names": list(self.ros_joint_names or (f"leg{i}_active" for i in range(1, 7))),
            "escape": {
                "linear_speed": self.escape_linear_speed,
                "angular_speed": self.escape_angular_speed,
                "lock": list(self.escape_locks),
            },
            "dynamics": None if self.dynamics is None else _dynamics_json(self.dynamics, self.architecture),
            "servo": {
                "stiffness": self.servo.stiffness,
                "damping": self.servo.damping,
                "tracking_tolerance": self.servo.tracking_tolerance_m,
                "feedforward": self.servo.feedforward,
            },
            "units": {"length": "m", "angle": "rad", "time": "s"},
        }


#: the robot file's names of the two leg bodies and of the effort limit, by architecture
_DYNAMICS_KEYS = {"6-UPS": ("cylinder", "piston", "force_limits"), "6-PUS": ("slider", "rod", "force_limits")}


def _dynamics_json(dynamics: Dynamics, architecture: str = "6-RUS") -> dict[str, object]:
    """The dynamics as JSON, keyed as in the robot file (6-RUS: arm, rod, torque_limits [N m];
    6-UPS: cylinder, piston, force_limits [N]; 6-PUS: slider, rod, force_limits [N])."""
    base, top, limits = _DYNAMICS_KEYS.get(architecture, ("arm", "rod", "torque_limits"))
    bodies = {"platform": dynamics.platform, base: dynamics.arm, top: dynamics.rod, "payload": dynamics.payload}
    out: dict[str, object] = {
        name: None if body is None else {"mass": body.mass, "com": body.com.tolist(), "inertia": body.inertia.tolist()}
        for name, body in bodies.items()
    }
    out[limits] = None if dynamics.torque_limits is None else dynamics.torque_limits.tolist()
    return out


def _limits_json(limits: AxisLimits) -> dict[str, list[float]]:
    return {
        "velocity": limits.velocity.tolist(),
        "acceleration": limits.acceleration.tolist(),
        "jerk": limits.jerk.tolist(),
    }


POSE_AXES = ("x", "y", "z", "roll", "pitch", "yaw")
