"""Segments of a trajectory file: linear, dwell, samples (joint, ptp, circular: own modules) -> :class:`Step`.

Each item of ``segments`` is a one-key mapping naming its kind. Lengths and angles are in the
file's units and converted to SI here; durations are seconds. Each segment starts where the
previous one ends (``Step.end_pose``), which the zero-length and sample-start checks use.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.safe_text import token
from hexa_check.trajectory import spec
from hexa_check.trajectory.angles import check_pose_angles, check_rotation
from hexa_check.trajectory.circular_steps import parse_circular_step
from hexa_check.trajectory.joint_steps import parse_joint_step
from hexa_check.trajectory.model import FloatArray, Step, frozen_array, frozen_mapping
from hexa_check.trajectory.samples import parse_samples
from hexa_check.trajectory.timing_keys import parse_duration, timing_keys
from hexa_check.units import Units, bounded_pose
from hexa_check.yaml_source import LocatedDict, as_number, as_vector, check_keys, line_of, require_mapping


def text_value(mapping: LocatedDict, key: str, prefix: str = "") -> str:
    """``mapping[key]`` as a string; ``prefix`` (e.g. ``"segments[2]."``) names it in errors."""
    value = mapping[key]
    if not isinstance(value, str):
        raise InputError(f"{prefix}{key}: expected a text, got {token(value)}", mapping.file, line_of(mapping, key))
    return value


def parse_steps(
    doc: LocatedDict,
    units: Units,
    start: FloatArray,
    file: str,
    robot_path: str | None = None,
    tool: FloatArray | None = None,
) -> tuple[Step, ...]:
    """The ``segments`` list of ``doc`` as steps in SI units, the first starting at ``start`` [m, rad].

    ``robot_path`` (a built-in name or robot file) and ``tool`` (the programme's TCP offset, None: the
    robot's) are needed by ``joint`` steps only.
    """
    segments = doc["segments"]
    line = line_of(doc, "segments")
    if not isinstance(segments, list) or not segments:
        got = "an empty list" if isinstance(segments, list) else repr(segments)
        kinds = ", ".join(spec.SEGMENT_KINDS)
        raise InputError(f"segments: expected a non-empty list of segments ({kinds}), got {got}", file, line)
    steps: list[Step] = []
    current = start
    for index in range(len(segments)):
        step = _step(segments, index, units, current, file, robot_path, tool)
        steps.append(step)
        current = step.end_pose(current)
    return tuple(steps)


def _step(
    segments: list[Any],
    index: int,
    units: Units,
    current: FloatArray,
    file: str,
    robot_path: str | None = None,
    tool: FloatArray | None = None,
) -> Step:
    item = segments[index]
    line = line_of(segments, index) or 0
    what = f"segments[{index}]"
    kinds = ", ".join(spec.SEGMENT_KINDS)
    if not isinstance(item, dict):
        raise InputError(f"{what}: expected a mapping with one of {kinds}, got {token(item)}", file, line)
    item = require_mapping(item, what, file, line)
    for key in item:
        if key in spec.UNSUPPORTED_KINDS:
            raise InputError(f"{what}: {spec.UNSUPPORTED_KINDS[key]}", file, line_of(item, key))
    check_keys(item, what, required=[], optional=spec.SEGMENT_KINDS)
    if len(item) != 1:
        first, second = list(item)[:2] if item else ("", "")
        problem = f"two kinds in one item ({first!r} and {second!r})" if item else "no segment kind"
        raise InputError(
            f"{what}: {problem}; expected exactly one of {kinds} per item (start a new '- ' item for each)",
            file,
            line_of(item, second) if item else line,
        )
    kind = next(iter(item))
    where = f"{what}.{kind}"
    if kind == "dwell":
        return _dwell(item, where, index, line, file)
    block = require_mapping(item[kind], where, file, line_of(item, kind))
    if kind == "linear":
        return _linear(block, where, index, line, units, current)
    if kind in ("joint", "ptp"):
        return parse_joint_step(kind, block, where, index, line, units, current, robot_path, tool)
    if kind == "circular":
        return parse_circular_step(block, where, index, line, units, current)
    if kind == "ros":
        from hexa_check.trajectory.ros import parse_ros_step

        step: Step = parse_ros_step(block, where, index, line, units, current, robot_path, tool)
        return step
    check_keys(block, where, required=[], optional=spec.SAMPLES_KEYS)
    samples = parse_samples(block, where, units, current)
    return Step(
        kind="samples",
        index=index,
        line=line,
        name=text_value(block, "name", f"{where}.") if "name" in block else None,
        times_s=samples.times_s,
        poses=samples.poses,
        duration_s=float(samples.times_s[-1]),
        source=samples.source,
        sample_lines=samples.lines,
    )


def _dwell(item: LocatedDict, where: str, index: int, line: int, file: str) -> Step:
    value = item["dwell"]
    name = None
    if isinstance(value, dict):
        block = require_mapping(value, where, file, line_of(item, "dwell"))
        check_keys(block, where, required=["duration"], optional=spec.DWELL_KEYS)
        duration = parse_duration(block["duration"], f"{where}.duration", file, line_of(block, "duration"))
        name = text_value(block, "name", f"{where}.") if "name" in block else None
    else:
        duration = parse_duration(value, where, file, line_of(item, "dwell"))
    return Step(kind="dwell", index=index, line=line, name=name, duration_s=duration)


def _linear(block: LocatedDict, where: str, index: int, line: int, units: Units, current: FloatArray) -> Step:
    file = block.file
    check_keys(block, where, required=["to"], optional=spec.LINEAR_KEYS)
    k, r = units.length_to_m, units.angle_to_rad
    to_line = line_of(block, "to")
    target = frozen_array(
        bounded_pose(
            units.pose_to_si(as_vector(block["to"], 6, f"{where}.to", file, to_line)),
            units,
            f"{where}.to",
            file,
            to_line,
        )
    )
    check_pose_angles(target, units, f"{where}.to", file, to_line)
    check_rotation(current, target, units, f"{where}.to", file, to_line)
    has = timing_keys(block, where)
    speed = _optional(block, "speed", f"{where}.speed [{units.length}/s]", k, strict_min=True)
    angular = _optional(block, "angular_speed", f"{where}.angular_speed [{units.angle}/s]", r, strict_min=True)
    duration = None
    if has["duration"]:
        duration = parse_duration(block["duration"], f"{where}.duration", file, line_of(block, "duration"))
    else:
        _check_timable(where, current, target, speed, angular, units, file, to_line)
    free = _free(block, where, units) if "free" in block else {}
    blend = _optional(block, "blend", f"{where}.blend [{units.length}]", k, strict_min=False)
    return Step(
        kind="linear",
        index=index,
        line=line,
        name=text_value(block, "name", f"{where}.") if "name" in block else None,
        target=target,
        speed_mps=speed,
        angular_speed_rps=angular,
        duration_s=duration,
        free=frozen_mapping(free),
        blend_m=blend,
    )


def _optional(block: LocatedDict, key: str, what: str, scale: float, *, strict_min: bool) -> float | None:
    """``block[key]`` (> 0 or >= 0) times ``scale``, or None when absent."""
    if key not in block:
        return None
    value = as_number(block[key], what, block.file, line_of(block, key), minimum=0.0, strict_min=strict_min)
    return value * scale


def _check_timable(
    where: str,
    current: FloatArray,
    target: FloatArray,
    speed: float | None,
    angular: float | None,
    units: Units,
    file: str,
    line: int | None,
) -> None:
    """A move timed by speeds must move along what the given speeds measure."""
    delta = np.abs(target - current)
    translates = bool(delta[:3].max() > spec.SAME_POSE_TOL_M)
    rotates = bool(delta[3:].max() > spec.SAME_POSE_TOL_RAD)
    if not translates and not rotates:
        raise InputError(
            f"{where}: linear move to the pose it already is at (zero length); a speed cannot time it, "
            "give a duration instead (or use a dwell)",
            file,
            line,
        )
    if angular is None and not translates:
        raise InputError(
            f"{where}: the move only rotates, so speed [{units.length}/s] cannot time it; "
            "expected an angular_speed or a duration",
            file,
            line,
        )
    if speed is None and not rotates:
        raise InputError(
            f"{where}: the move only translates, so angular_speed [{units.angle}/s] cannot time it; "
            "expected a speed or a duration",
            file,
            line,
        )


def _free(block: LocatedDict, where: str, units: Units) -> dict[str, float]:
    free = require_mapping(block["free"], f"{where}.free", block.file, line_of(block, "free"))
    check_keys(free, f"{where}.free", required=[], optional=spec.AXES)
    out = {}
    for axis in spec.AXES:
        if axis in free:
            is_length = axis in spec.LENGTH_AXES
            unit = units.length if is_length else units.angle
            value = as_number(free[axis], f"{where}.free.{axis} [{unit}]", free.file, line_of(free, axis), minimum=0.0)
            out[axis] = value * (units.length_to_m if is_length else units.angle_to_rad)
    return out
