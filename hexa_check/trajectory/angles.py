"""Angle checks at the file boundary: no silent wrap, no ambiguous rotation.

- An angle beyond +-360 deg (+-2 pi rad) is refused: under ``angle: rad`` a pitch of 31.4 would
  otherwise become -0.9 deg once composed into a rotation, and values that large are degrees
  written under rad (or a typo).
- A ``linear`` move interpolates its orientation by slerp, which takes the shortest way. A
  programmed change of 180 deg or more about one axis (a full turn among them: ``yaw: 360``) is
  therefore not what the robot would do; the move must be split into parts under 180 deg each.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.errors import InputError
from hexa_check.trajectory import spec
from hexa_check.trajectory.model import FloatArray
from hexa_check.units import Units

FULL_TURN_RAD = 2.0 * math.pi
HALF_TURN_RAD = math.pi
TOLERANCE_RAD = 1e-9


def check_pose_angles(pose: FloatArray, units: Units, what: str, file: str, line: int | None) -> None:
    """Refuse a pose [m, rad] whose roll, pitch or yaw is beyond +-360 deg; name the file's unit."""
    for axis, value in zip(spec.AXES[3:], pose[3:], strict=True):
        if abs(float(value)) <= FULL_TURN_RAD + TOLERANCE_RAD:
            continue
        written = float(value) / units.angle_to_rad
        if units.angle == "rad":
            hint = (
                f"; {written:g} looks like degrees: write units.angle: deg"
                if abs(written) <= 360.0
                else "; expected an angle within +-2 pi rad"
            )
            raise InputError(
                f"{what}: {axis} {written:g} rad is beyond +-2 pi rad (+-360 deg); units.angle is rad{hint}",
                file,
                line,
            )
        raise InputError(
            f"{what}: {axis} {written:g} deg is beyond +-360 deg; units.angle is deg, expected an angle "
            "within +-360 deg",
            file,
            line,
        )


def check_pose_rows(poses: FloatArray, units: Units, what: str, file: str, lines: list[int]) -> None:
    """:func:`check_pose_angles` for every row of ``poses``, shape (N, 6) (vectorised)."""
    if poses.size == 0:
        return
    bad = np.flatnonzero(~(np.abs(poses[:, 3:]) <= FULL_TURN_RAD + TOLERANCE_RAD).all(axis=1))
    finite = np.isfinite(poses[bad, 3:]).all(axis=1) if bad.size else np.zeros(0, dtype=bool)
    bad = bad[finite]
    if bad.size:
        row = int(bad[0])
        check_pose_angles(poses[row], units, f"{what}[{row}]", file, lines[row] if row < len(lines) else None)


def check_rotation(
    current: FloatArray, target: FloatArray, units: Units, what: str, file: str, line: int | None
) -> None:
    """Refuse a linear move whose programmed rotation is ambiguous.

    Angles are orientations, and a move turns the shortest way (170 deg to -170 deg is a
    20 deg turn). A move is refused when that way is not what the file says: a change of
    180 deg or more about one axis written with an angle outside (-180, 180] deg (counting
    turns: ``yaw: 360`` is a full turn, ``yaw: 200`` from 0 a turn the long way), or a
    rotation of exactly a half turn (both ways as short).
    """
    from hexa_check.kinematics.rotation import rpy_to_matrix

    delta = np.asarray(target[3:], dtype=float) - np.asarray(current[3:], dtype=float)
    for axis, change, ends in zip(spec.AXES[3:], delta, zip(current[3:], target[3:], strict=True), strict=True):
        counted = any(not -HALF_TURN_RAD < float(v) <= HALF_TURN_RAD + TOLERANCE_RAD for v in ends)
        if abs(float(change)) < HALF_TURN_RAD - TOLERANCE_RAD or not counted:
            continue
        written = float(change) / units.angle_to_rad
        turns = abs(float(change)) / FULL_TURN_RAD
        parts = max(2, math.ceil(abs(float(change)) / (HALF_TURN_RAD * 0.5) - 1e-9))  # 90 deg or less each
        kind = "a full turn" if abs(turns - round(turns)) < 1e-9 and round(turns) >= 1 else "180 deg or more"
        raise InputError(
            f"{what}: {axis} changes by {written:g} {units.angle} in one move ({kind}); the orientation is "
            f"interpolated the shortest way, so this rotation is ambiguous; split the move into {parts} linear "
            f"moves of at most {written / parts:g} {units.angle} of {axis} each (each under 180 deg)",
            file,
            line,
        )
    relative = rpy_to_matrix(np.asarray(current[3:], dtype=float)).T @ rpy_to_matrix(
        np.asarray(target[3:], dtype=float)
    )
    if (float(np.trace(relative)) - 1.0) / 2.0 <= -1.0 + 1e-12:
        raise InputError(
            f"{what}: the move rotates by a half turn (180 deg), which is as short either way round; split it into "
            "two linear moves of 90 deg each, the first towards the side to turn",
            file,
            line,
        )
