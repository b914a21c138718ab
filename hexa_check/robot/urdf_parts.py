"""URDF building blocks shared by the Hexa's export (urdf.py) and the 6-UPS / 6-PUS one (urdf_prismatic.py)."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.robot.model import BodyInertia, Robot

FloatArray = NDArray[np.float64]

#: Placeholder body when the robot file has no ``dynamics``: not physical, only non-singular.
PLACEHOLDER_MASS_KG = 1e-3
PLACEHOLDER_INERTIA_KG_M2 = 1e-6
SPHERICAL_JOINTS = ("leg1_sph_z", "leg1_sph_y", "leg1_sph_x")
_AXIS = {"x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0)}


def loop_closures(robot: Robot) -> list[tuple[str, str]]:
    """The five loop closures as (rod-end frame, platform frame) pairs that must coincide in position.

    ``robot`` is unused (every Hexa has the same frame names); it keeps the call shaped like
    :func:`urdf_text`.
    """
    del robot
    return [(f"leg{i}_rod_end", f"platform_joint{i}") for i in range(2, 7)]


def num(x: float) -> str:
    """A float as the shortest text that reads back to the same double (repr precision)."""
    return repr(float(x))


def matrix_to_urdf_rpy(R: ArrayLike) -> FloatArray:
    """URDF ``rpy`` [rad], shape (3,), of one rotation matrix (R = Rz(y) Ry(p) Rx(r)), gimbal lock included.

    At pitch = +-90 deg roll and yaw are not separable; yaw is then set to 0.
    """
    R = np.asarray(R, dtype=float)
    pitch = math.atan2(-R[2, 0], math.hypot(R[0, 0], R[1, 0]))
    if math.hypot(R[0, 0], R[1, 0]) < 1e-12:
        return np.array([math.atan2(-R[1, 2], R[1, 1]), pitch, 0.0])
    return np.array([math.atan2(R[2, 1], R[2, 2]), pitch, math.atan2(R[1, 0], R[0, 0])])


def _comment(text: str) -> str:
    """Text safe inside an XML comment (no "--")."""
    return " ".join(text.split()).replace("--", "- -")


def _vec(values: ArrayLike) -> str:
    return " ".join(num(v) for v in np.asarray(values, dtype=float))


def _joint(
    name: str,
    parent: str,
    child: str,
    xyz: ArrayLike | None,
    rpy: ArrayLike | None,
    axis: str | None = None,
    limit: tuple[float, float, float, float] | None = None,
) -> str:
    """One joint: revolute about local ``axis`` ("x", "y", "z"), or fixed when ``axis`` is None."""
    kind = "fixed" if axis is None else "revolute"
    origin = f'xyz="{_vec(xyz if xyz is not None else (0, 0, 0))}" rpy="{_vec(rpy if rpy is not None else (0, 0, 0))}"'
    out = [
        f'  <joint name="{name}" type="{kind}">',
        f'    <parent link="{parent}"/>',
        f'    <child link="{child}"/>',
        f"    <origin {origin}/>",
    ]
    if axis is not None:
        lo, hi, effort, velocity = limit if limit is not None else (-math.pi, math.pi, 0.0, 0.0)
        out += [
            f'    <axis xyz="{_vec(_AXIS[axis])}"/>',
            f'    <limit lower="{num(lo)}" upper="{num(hi)}" effort="{num(effort)}" velocity="{num(velocity)}"/>',
        ]
    out.append("  </joint>")
    return "\n".join(out)


def _link(name: str, body: BodyInertia | None, placeholder_com: ArrayLike = (0.0, 0.0, 0.0)) -> str:
    """A link with an inertial tag: ``body`` (com [m], inertia about it [kg m^2]) or the placeholder."""
    if body is None:
        mass, com = PLACEHOLDER_MASS_KG, np.asarray(placeholder_com, dtype=float)
        inertia = np.eye(3) * PLACEHOLDER_INERTIA_KG_M2
    else:
        mass, com, inertia = body.mass, body.com, body.inertia
    I = np.asarray(inertia, dtype=float)
    return "\n".join(
        [
            f'  <link name="{name}">',
            "    <inertial>",
            f'      <origin xyz="{_vec(com)}" rpy="0 0 0"/>',
            f'      <mass value="{num(mass)}"/>',
            f'      <inertia ixx="{num(I[0, 0])}" ixy="{num(I[0, 1])}" ixz="{num(I[0, 2])}" '
            f'iyy="{num(I[1, 1])}" iyz="{num(I[1, 2])}" izz="{num(I[2, 2])}"/>',
            "    </inertial>",
            "  </link>",
        ]
    )
