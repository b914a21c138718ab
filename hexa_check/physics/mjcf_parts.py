"""The pieces of the MJCF export every architecture shares (hexa_check.physics.mjcf for the
Hexa, hexa_check.physics.mjcf_prismatic for 6-UPS and 6-PUS robots): the model options, the
constraint constants, the platform with its closures and servos, and the XML helpers."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.robot.model import BodyInertia, Robot

FloatArray = NDArray[np.float64]

#: Physics time step [s]: 4 steps per 1 kHz controller cycle.
TIMESTEP_S = 0.00025
GRAVITY_M_S2 = 9.81
#: Connect equalities: solref (time constant [s] as a multiple of the step, damping ratio) and solimp.
SOLREF_STEPS = 2.0
SOLREF_DAMPING = 1.0
SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)


@dataclass(frozen=True)
class ModelOptions:
    """Choices of the generated model."""

    payload: bool = True  #: weld the robot file's payload (if any) to the platform
    timestep_s: float = TIMESTEP_S  #: physics step [s]
    stiffness: float | None = None  #: servo kp [N m/rad; N/m prismatic]; None: the robot file's (actuators.servo)
    damping: float | None = None  #: servo kd [N m s/rad; N s/m prismatic]; None: the robot file's
    #: override of actuators.torque [N m] (prismatic: of actuators.force [N]); inf: no clamp
    torque_limit_nm: float | None = None


def platform_and_closures(robot: Robot, options: ModelOptions, kp: float, kd: float) -> list[str]:
    """The MJCF lines every architecture shares, from the platform body to ``</mujoco>``: the free
    platform (sites ``platform_joint{i}`` at c_i, the payload welded), the six ``connect`` closures
    and the servo actuators (kp, kd, feed-forward) on ``leg{i}_active``."""
    from hexa_check.kinematics.rotation import rpy_to_matrix

    dyn = robot.dynamics
    assert dyn is not None  # checked by the callers
    g = robot.geometry
    solref = f"{_n(SOLREF_STEPS * options.timestep_s)} {_n(SOLREF_DAMPING)}"
    payload = dyn.payload if options.payload else None
    home = robot.home_pose
    lines = [
        f'    <body name="platform" pos="{_v(home[:3])}" quat="{_v(_quat(rpy_to_matrix(home[3:])))}">',
        '      <freejoint name="platform"/>',
        f"      {_inertial(dyn.platform)}",
    ]
    lines += [f'      <site name="platform_joint{k + 1}" pos="{_v(g.platform_joints[k])}"/>' for k in range(6)]
    if payload is not None:
        lines += ['      <body name="payload">', f"        {_inertial(payload)}", "      </body>"]
    lines += ["    </body>", "  </worldbody>", "  <equality>"]
    lines += [
        f'    <connect name="closure{i}" site1="leg{i}_rod_end" site2="platform_joint{i}" solref="{solref}" '
        f'solimp="{_v(SOLIMP)}"/>'
        for i in range(1, 7)
    ]
    lines += ["  </equality>", "  <actuator>"]
    lines += [f'    <position name="servo{i}_kp" joint="leg{i}_active" kp="{_n(kp)}"/>' for i in range(1, 7)]
    lines += [f'    <velocity name="servo{i}_kd" joint="leg{i}_active" kv="{_n(kd)}"/>' for i in range(1, 7)]
    lines += [f'    <motor name="servo{i}_ff" joint="leg{i}_active"/>' for i in range(1, 7)]
    lines += ["  </actuator>", "</mujoco>"]
    return lines


def _torque_limits(robot: Robot, options: ModelOptions) -> FloatArray | None:
    if options.torque_limit_nm is not None:
        return None if math.isinf(options.torque_limit_nm) else np.full(6, options.torque_limit_nm)
    dyn = robot.dynamics
    return None if dyn is None or dyn.torque_limits is None else np.asarray(dyn.torque_limits)


def _inertial(body: BodyInertia) -> str:
    """An <inertial> with the full inertia about the centre of mass (body frame) [kg, m, kg m^2]."""
    I = np.asarray(body.inertia, dtype=float)
    full = (I[0, 0], I[1, 1], I[2, 2], I[0, 1], I[0, 2], I[1, 2])
    mass = max(body.mass, 1e-9)
    if min(full[:3]) <= 0.0:  # MuJoCo needs a positive-definite inertia: a point mass gets a tiny one
        full = tuple(max(v, 1e-9) if n < 3 else v for n, v in enumerate(full))
    return f'<inertial pos="{_v(body.com)}" mass="{_n(mass)}" fullinertia="{_v(full)}"/>'


def _rz(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _ry(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def _quat(R: ArrayLike) -> FloatArray:
    """Unit quaternion (w, x, y, z) of a rotation matrix (Shepperd's method)."""
    R = np.asarray(R, dtype=float)
    w2 = np.array([1 + R[0, 0] + R[1, 1] + R[2, 2], 1 + R[0, 0] - R[1, 1] - R[2, 2],
                   1 - R[0, 0] + R[1, 1] - R[2, 2], 1 - R[0, 0] - R[1, 1] + R[2, 2]])  # fmt: skip
    k = int(np.argmax(w2))
    r = 0.5 * math.sqrt(max(w2[k], 0.0))
    if k == 0:
        q = [r, (R[2, 1] - R[1, 2]) / (4 * r), (R[0, 2] - R[2, 0]) / (4 * r), (R[1, 0] - R[0, 1]) / (4 * r)]
    elif k == 1:
        q = [(R[2, 1] - R[1, 2]) / (4 * r), r, (R[0, 1] + R[1, 0]) / (4 * r), (R[0, 2] + R[2, 0]) / (4 * r)]
    elif k == 2:
        q = [(R[0, 2] - R[2, 0]) / (4 * r), (R[0, 1] + R[1, 0]) / (4 * r), r, (R[1, 2] + R[2, 1]) / (4 * r)]
    else:
        q = [(R[1, 0] - R[0, 1]) / (4 * r), (R[0, 2] + R[2, 0]) / (4 * r), (R[1, 2] + R[2, 1]) / (4 * r), r]
    out = np.array(q)
    return out / np.linalg.norm(out)


def _n(x: float) -> str:
    return repr(float(x))


def _v(values: ArrayLike) -> str:
    return " ".join(_n(v) for v in np.asarray(values, dtype=float).reshape(-1))


def _q(text: str) -> str:
    from xml.sax.saxutils import quoteattr

    return quoteattr(text)


def _comment(text: str) -> str:
    return " ".join(text.split()).replace("--", "- -")
