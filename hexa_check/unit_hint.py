"""A hint when a pose is out of reach only because of its units (mm written under m, deg under rad).

Tries every other pair of file units on the same figures, fewest changes first, and returns the
first under which the robot reaches the pose inside its joint limits; angles beyond +-2 pi rad
are never a candidate (they would be wrapped, see ``trajectory/angles.py``).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from hexa_check.robot.model import Robot
from hexa_check.units import ANGLE_UNITS_RAD, LENGTH_UNITS_M, Units


def reachable_units(robot: Robot, values: Sequence[float], units: Units) -> Units | None:
    """Other units under which ``values`` (a pose as written) is reachable, or None."""
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import leg_limits, solve_legs

    if len(values) != 6 or not all(math.isfinite(v) for v in values):
        return None
    candidates = [
        Units(length, angle)
        for length in LENGTH_UNITS_M
        for angle in ANGLE_UNITS_RAD
        if (length, angle) != (units.length, units.angle)
    ]
    candidates.sort(key=lambda u: (u.length != units.length) + (u.angle != units.angle))
    for other in candidates:
        pose = np.array(other.pose_to_si(list(values)))
        if np.any(np.abs(pose[3:]) > 2.0 * math.pi):
            continue
        legs = solve_legs(robot, pose)
        if legs.status[0] == kernels.STATUS_OK and bool(leg_limits(robot, pose).within_limits[0]):
            return other
    return None


def unit_hint(robot: Robot, values: Sequence[float], units: Units) -> str | None:
    """``"read as mm,deg it is reachable"``, or None when no other units help."""
    other = reachable_units(robot, values, units)
    if other is None:
        return None
    return f"read as {other.length},{other.angle} it is reachable"
