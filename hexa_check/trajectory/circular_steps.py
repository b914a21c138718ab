"""``circular`` segments -> :class:`Step` (the path itself: ``hexa_check/timing/circular.py``).

::

    - circular: {via: [x, y, z, roll, pitch, yaw], to: [x, y, z, roll, pitch, yaw], speed: 100}

The arc runs from the pose the segment starts at through ``via``'s position to ``to``; the
orientation goes by slerp from the start's to ``to``'s (``via``'s orientation is not used).
Timing as a linear move: a duration, or a speed [length/s] along the arc and/or an
angular_speed [angle/s]. Coincident or collinear points are errors at the line of the point
that makes them so.
"""

from __future__ import annotations

from hexa_check.errors import InputError
from hexa_check.trajectory import spec
from hexa_check.trajectory.angles import check_pose_angles, check_rotation
from hexa_check.trajectory.model import FloatArray, Step, frozen_array
from hexa_check.trajectory.timing_keys import parse_duration, timing_keys
from hexa_check.units import Units
from hexa_check.yaml_source import LocatedDict, as_number, as_vector, check_keys, line_of


def parse_circular_step(
    block: LocatedDict, where: str, index: int, line: int, units: Units, current: FloatArray
) -> Step:
    """A ``circular`` item (``block`` is its mapping) starting at ``current`` [m, rad]."""
    from hexa_check.timing.circular import circle_through

    file = block.file
    check_keys(block, where, required=["via", "to"], optional=spec.CIRCULAR_KEYS)
    poses = {}
    for key in ("via", "to"):
        key_line = line_of(block, key)
        pose = frozen_array(units.pose_to_si(as_vector(block[key], 6, f"{where}.{key}", file, key_line)))
        check_pose_angles(pose, units, f"{where}.{key}", file, key_line)
        poses[key] = pose
    check_rotation(current, poses["to"], units, f"{where}.to", file, line_of(block, "to"))
    circle = circle_through(current[:3], poses["via"][:3], poses["to"][:3])
    if isinstance(circle, str):
        tol = f"{spec.SAME_POSE_TOL_M / units.length_to_m:g} {units.length}"
        if circle == "collinear":
            raise InputError(
                f"{where}.via: the start, via and to positions lie on one line, so no circle passes through them; "
                "expected a via point off the line from the start to 'to' (or a linear move)",
                file,
                line_of(block, "via"),
            )
        first, second = circle.split(":")[1].split("-")
        key = "to" if second == "end" else "via"
        names = {"start": "the start (where the previous segment ends)", "via": "via", "end": "to"}
        hint = (
            "two circular moves for a full circle" if (first, second) == ("start", "end") else "three distinct points"
        )
        raise InputError(
            f"{where}.{key}: {names[first]} and {names[second]} are the same position (within {tol}); expected {hint}",
            file,
            line_of(block, key),
        )
    speed, angular, duration = _timing(block, where, units)
    rotates = bool(abs(poses["to"][3:] - current[3:]).max() > spec.SAME_POSE_TOL_RAD)
    if speed is None and duration is None and not rotates:
        raise InputError(
            f"{where}: the move does not rotate, so angular_speed [{units.angle}/s] cannot time it; "
            "expected a speed or a duration",
            file,
            line_of(block, "angular_speed"),
        )
    name = None
    if "name" in block:
        if not isinstance(block["name"], str):
            raise InputError(f"{where}.name: expected a text, got {block['name']!r}", file, line_of(block, "name"))
        name = block["name"]
    return Step(
        kind="circular",
        index=index,
        line=line,
        name=name,
        target=poses["to"],
        via=poses["via"],
        speed_mps=speed,
        angular_speed_rps=angular,
        duration_s=duration,
    )


def _timing(block: LocatedDict, where: str, units: Units) -> tuple[float | None, float | None, float | None]:
    file = block.file
    has = timing_keys(block, where)
    values = []
    for key, what, scale in (
        ("speed", f"{where}.speed [{units.length}/s]", units.length_to_m),
        ("angular_speed", f"{where}.angular_speed [{units.angle}/s]", units.angle_to_rad),
    ):
        value = None
        if has[key]:
            value = as_number(block[key], what, file, line_of(block, key), minimum=0.0, strict_min=True) * scale
        values.append(value)
    duration = None
    if has["duration"]:
        duration = parse_duration(block["duration"], f"{where}.duration", file, line_of(block, "duration"))
    return values[0], values[1], duration
