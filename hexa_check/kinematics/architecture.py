"""One table of compiled kinematic kernels per robot architecture, chosen once per robot.

Every caller runs ``kinematics_of(robot).index`` (and so on) with ``robot.geometry`` as the
geometry arguments: the 6-RUS Hexa's kernels (:mod:`hexa_check.kinematics.kernels`) take its
eight Geometry arrays, the 6-UPS hexapod's (:mod:`hexa_check.kinematics.ups_kernels`) its two
UpsGeometry arrays, the 6-PUS robot's (:mod:`hexa_check.kinematics.pus_kernels`) its
PusGeometry. The kernels of one family share signatures apart from the geometry, so the
Hexa's path stays exactly as it was, with no branch inside its kernels.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

from hexa_check.robot.model import Robot


class Kinematics(NamedTuple):
    """The compiled row kernels of one architecture (see kernels.py for each contract)."""

    index: Callable[..., Any]  #: I and status per pose
    index_detail: Callable[..., Any]  #: I, lambda, least-constrained twist, gradient
    legs: Callable[..., Any]  #: q, lower leg ends, platform joints, leg directions
    limits: Callable[..., Any]  #: q, margins to the actuator limits, passive-cone cosines
    joint_derivatives: Callable[..., Any]  #: dq/du, d2q/du2 by central differences
    direct: Callable[..., Any]  #: Newton direct kinematics, warm-started


def _rus() -> Kinematics:
    from hexa_check.kinematics import direct_kernel, kernels

    return Kinematics(
        kernels.index_kernel,
        kernels.index_detail_kernel,
        kernels.leg_kernel,
        kernels.limits_kernel,
        kernels.joint_derivatives_kernel,
        direct_kernel.direct_kernel,
    )


def _ups() -> Kinematics:
    from hexa_check.kinematics import ups_direct_kernel, ups_kernels

    return Kinematics(
        ups_kernels.index_kernel,
        ups_kernels.index_detail_kernel,
        ups_kernels.leg_kernel,
        ups_kernels.limits_kernel,
        ups_kernels.joint_derivatives_kernel,
        ups_direct_kernel.direct_kernel,
    )


def _pus() -> Kinematics:
    from hexa_check.kinematics import pus_direct_kernel, pus_kernels

    return Kinematics(
        pus_kernels.index_kernel,
        pus_kernels.index_detail_kernel,
        pus_kernels.leg_kernel,
        pus_kernels.limits_kernel,
        pus_kernels.joint_derivatives_kernel,
        pus_direct_kernel.direct_kernel,
    )


_FACTORIES: dict[str, Callable[[], Kinematics]] = {"6-RUS": _rus, "6-UPS": _ups, "6-PUS": _pus}
_TABLES: dict[str, Kinematics] = {}


def kinematics_of(robot: Robot) -> Kinematics:
    """The kernel table for ``robot.architecture`` (built once per architecture per process)."""
    table = _TABLES.get(robot.architecture)
    if table is None:
        table = _TABLES[robot.architecture] = _FACTORIES[robot.architecture]()
    return table
