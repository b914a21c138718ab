"""Units at the file boundary: everything inside hexa-check is SI (m, rad, s).

Conversion happens once, when a file or an option is read (see STYLE.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from hexa_check.errors import InputError

LENGTH_UNITS_M = {"m": 1.0, "mm": 1e-3, "cm": 1e-2}
ANGLE_UNITS_RAD = {"rad": 1.0, "deg": math.pi / 180.0}


@dataclass(frozen=True)
class Units:
    """A length unit and an angle unit, e.g. ``Units("mm", "deg")``."""

    length: str = "m"
    angle: str = "rad"

    @property
    def length_to_m(self) -> float:
        """Factor from the file's length unit to metres."""
        return LENGTH_UNITS_M[self.length]

    @property
    def angle_to_rad(self) -> float:
        """Factor from the file's angle unit to radians."""
        return ANGLE_UNITS_RAD[self.angle]

    def pose_to_si(self, pose: list[float] | tuple[float, ...]) -> list[float]:
        """[x y z roll pitch yaw] in these units -> SI [m m m rad rad rad]."""
        k, r = self.length_to_m, self.angle_to_rad
        return [pose[0] * k, pose[1] * k, pose[2] * k, pose[3] * r, pose[4] * r, pose[5] * r]

    def __str__(self) -> str:
        return f"{self.length},{self.angle}"


SI = Units("m", "rad")


def make_units(length: object, angle: object, file: str | None = None, line: int | None = None) -> Units:
    """Validate unit names and build :class:`Units`; raise :class:`InputError` otherwise."""
    if not isinstance(length, str) or length not in LENGTH_UNITS_M:
        raise InputError(f"unknown length unit {length!r}, expected one of {', '.join(LENGTH_UNITS_M)}", file, line)
    if not isinstance(angle, str) or angle not in ANGLE_UNITS_RAD:
        raise InputError(f"unknown angle unit {angle!r}, expected one of {', '.join(ANGLE_UNITS_RAD)}", file, line)
    return Units(str(length), str(angle))


def parse_units_option(text: str) -> Units:
    """Parse a ``--units`` option such as ``mm,deg`` or ``m,rad`` (order free)."""
    parts = [p.strip() for p in text.split(",") if p.strip()]
    length = next((p for p in parts if p in LENGTH_UNITS_M), None)
    angle = next((p for p in parts if p in ANGLE_UNITS_RAD), None)
    unknown = [p for p in parts if p not in LENGTH_UNITS_M and p not in ANGLE_UNITS_RAD]
    if unknown or length is None or angle is None or len(parts) != 2:
        raise InputError(f"--units {text!r}: expected a length and an angle unit, e.g. 'mm,deg' or 'm,rad'")
    return Units(length, angle)


MAX_POSITION_M = 1000.0  #: a pose coordinate beyond this [m] is absurd for any robot (and overflows maths)
MAX_ANGLE_RAD = 1000.0  #: an angle beyond this [rad] likewise (stricter angle checks come after)


def bounded_pose(pose_si: list[float], units: Units, what: str, file: str | None, line: int | None) -> list[float]:
    """``pose_si`` [m m m rad rad rad] itself, or an :class:`InputError` for an absurd magnitude."""
    for axis, value in enumerate(pose_si):
        bound, scale, unit = (
            (MAX_POSITION_M, units.length_to_m, units.length)
            if axis < 3
            else (MAX_ANGLE_RAD, units.angle_to_rad, units.angle)
        )
        if abs(value) > bound:
            raise InputError(
                f"{what}: {value / scale:.6g} {unit} is absurd; expected at most {bound / scale:g} {unit} in magnitude",
                file,
                line,
            )
    return pose_si


def command_line_pose(pose: tuple[float, ...] | list[float], units: Units, option: str = "--pose") -> list[float]:
    """A pose from the command line in ``units``, in SI [m m m rad rad rad]; an :class:`InputError`
    (exit 2) for a value that is not finite or of an absurd magnitude, as a file's pose would be."""
    if not all(math.isfinite(v) for v in pose):
        raise InputError(f"{option}: expected finite numbers, got {' '.join(f'{v:g}' for v in pose)}")
    return bounded_pose(units.pose_to_si(list(pose)), units, option, None, None)
