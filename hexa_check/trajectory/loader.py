"""Trajectory files: versioned YAML in the file's units -> a frozen SI :class:`Trajectory`.

Format version 1 (keys and bounds in ``spec.py``, the JSON Schema in ``schema.py``)::

    version: 1
    robot: hexa                       # built-in name, or a robot file (relative: to this file)
    units: {length: mm, angle: deg}   # length m|mm|cm, angle rad|deg
    start: [0, 0, 500, 0, 0, 0]
    segments:
      - linear: {to: [0, 0, 500, 0, 20, 0], duration: 2.0}
      - dwell: 0.5
      - linear: {to: [40, 0, 520, 0, 0, 0], speed: 100}

Every error is an :class:`InputError` at the line of the offending key or item.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.locks import parse_locks
from hexa_check.robot.loader import BUILTIN_ROBOTS
from hexa_check.safe_text import token
from hexa_check.trajectory import spec
from hexa_check.trajectory.angles import check_pose_angles
from hexa_check.trajectory.model import FloatArray, Step, Trajectory, frozen_array, frozen_mapping
from hexa_check.trajectory.segments import parse_steps, text_value
from hexa_check.units import Units, bounded_pose, make_units
from hexa_check.yaml_source import (
    LocatedDict,
    as_number,
    as_vector,
    check_keys,
    line_of,
    load_yaml,
    require_mapping,
)


def load_trajectory(path: str | Path) -> Trajectory:
    """Read and validate the trajectory file at ``path`` (the file is only read)."""
    return parse_trajectory(load_yaml(path, "trajectory file"), str(path))


def parse_trajectory(doc: Any, file: str) -> Trajectory:
    """Validate a loaded trajectory document; relative paths in it are resolved from ``file``'s folder."""
    doc = require_mapping(doc, "trajectory file", file, 1)
    if "version" in doc:
        version = doc["version"]
        if isinstance(version, bool) or version != spec.FORMAT_VERSION:
            raise InputError(
                f"version: expected {spec.FORMAT_VERSION} (the trajectory format this hexa-check reads), "
                f"got {token(version)}",
                file,
                line_of(doc, "version"),
            )
    check_keys(doc, "trajectory", required=spec.TOP_REQUIRED, optional=spec.TOP_OPTIONAL)
    if "$schema" in doc and not isinstance(doc["$schema"], str):  # for editors only: not read further
        raise InputError(
            f"$schema: expected the schema's path or URL as text, got {token(doc['$schema'])}",
            file,
            line_of(doc, "$schema"),
        )
    units = _units(doc, file)
    robot_ref, robot_path = _robot(doc, file)
    start_line = line_of(doc, "start") or doc.line
    start = frozen_array(
        bounded_pose(
            units.pose_to_si(as_vector(doc["start"], 6, "start", file, start_line)), units, "start", file, start_line
        )
    )
    check_pose_angles(start, units, "start", file, start_line)
    tool = None
    if "tool" in doc:
        tool_line = line_of(doc, "tool") or doc.line
        tool = frozen_array(units.pose_to_si(as_vector(doc["tool"], 6, "tool", file, tool_line)))
    steps = parse_steps(doc, units, start, file, robot_path, tool)
    _check_unit_hints(units, start, steps, file, start_line)
    k = units.length_to_m
    margin = None
    if "margin" in doc:
        margin = as_number(doc["margin"], f"margin [{units.length}]", file, line_of(doc, "margin"), minimum=0.0)
    return Trajectory(
        file=file,
        name=text_value(doc, "name", "") if "name" in doc else Path(file).stem,
        robot_ref=robot_ref,
        robot_path=robot_path,
        robot_line=line_of(doc, "robot") or doc.line,
        units=units,
        rate_hz=_rate(doc, file),
        start=start,
        start_line=start_line,
        steps=steps,
        stop_model=_choice(doc, "stop_model", spec.STOP_MODELS, file) if "stop_model" in doc else None,
        locks=_locks(doc, file) if "lock" in doc else (),
        margin_m=margin * k if margin is not None else None,
        description=text_value(doc, "description", "") if "description" in doc else "",
        tool=tool,
        lines=frozen_mapping(doc.key_lines),
    )


def _units(doc: LocatedDict, file: str) -> Units:
    value = doc["units"]
    if isinstance(value, str):  # `units: mm` or `units: mm,deg`: say the form that is meant
        words = [w for w in value.replace(",", " ").split() if w]
        length = next((w for w in words if w in spec.LENGTH_UNITS), "mm")
        angle = next((w for w in words if w in spec.ANGLE_UNITS), "deg")
        raise InputError(
            f"units: expected a mapping of both units, e.g. units: {{length: {length}, angle: {angle}}}, "
            f"got the text {token(value)}",
            file,
            line_of(doc, "units"),
        )
    block = require_mapping(value, "units", file, line_of(doc, "units"))
    check_keys(block, "units", required=["length", "angle"])
    for key, probe in (("length", (block["length"], "rad")), ("angle", ("m", block["angle"]))):
        if not isinstance(block[key], str):  # make_units would fail on an unhashable list
            names = ", ".join(spec.LENGTH_UNITS if key == "length" else spec.ANGLE_UNITS)
            raise InputError(
                f"units.{key}: expected one of {names}, got {token(block[key])}", file, line_of(block, key)
            )
        try:
            make_units(*probe)
        except InputError as exc:
            raise InputError(f"units.{key}: {exc.message}", file, line_of(block, key)) from None
    return make_units(block["length"], block["angle"])


def _robot(doc: LocatedDict, file: str) -> tuple[str, str]:
    ref = doc["robot"]
    line = line_of(doc, "robot")
    if not isinstance(ref, str) or not ref.strip():
        raise InputError(
            f"robot: expected a built-in robot name ({', '.join(BUILTIN_ROBOTS)}) or a robot file path, "
            f"got {token(ref)}",
            file,
            line,
        )
    if ref in BUILTIN_ROBOTS:
        return ref, ref
    if not ref.endswith((".yaml", ".yml")):
        raise InputError(
            f"robot: unknown robot {token(ref)}; expected a built-in name ({', '.join(BUILTIN_ROBOTS)}) "
            "or the path of a robot file ending in .yaml or .yml",
            file,
            line,
        )
    path = Path(ref).expanduser()
    if not path.is_absolute():
        path = Path(file).parent / path
    if not path.is_file():
        raise InputError(f"robot: no such robot file {token(ref)} (looked for {path})", file, line)
    return ref, str(path)


def _rate(doc: LocatedDict, file: str) -> float | None:
    if "rate" not in doc:
        return None
    return as_number(
        doc["rate"], "rate [Hz]", file, line_of(doc, "rate"), minimum=spec.RATE_MIN_HZ, maximum=spec.RATE_MAX_HZ
    )


def _choice(doc: LocatedDict, key: str, choices: tuple[str, ...], file: str) -> str:
    value = doc[key]
    if value not in choices or not isinstance(value, str):
        raise InputError(f"{key}: expected one of {', '.join(choices)}, got {token(value)}", file, line_of(doc, key))
    return value


def _locks(doc: LocatedDict, file: str) -> tuple[str, ...]:
    value = doc["lock"]
    if not isinstance(value, list):
        axes = ", ".join(spec.AXES)
        raise InputError(f"lock: expected a list of axes out of {axes}, got {token(value)}", file, line_of(doc, "lock"))
    item_lines = [line_of(value, i) for i in range(len(value))]
    return parse_locks(value, file, line_of(doc, "lock"), key="lock", item_lines=item_lines)


def _check_unit_hints(units: Units, start: FloatArray, steps: tuple[Step, ...], file: str, line: int) -> None:
    """Catch poses written in metres under ``units.length: mm`` (or cm), and the reverse.

    Heuristic (thresholds in ``spec.py``): a Hexa platform hangs well below its base, so a
    start z under 5 mm, with every position value in the file under 2 (file units), means
    metres were written as millimetres; a start z over 10 m under ``length: m`` means the reverse.
    """
    k = units.length_to_m
    z_file = float(start[2]) / k
    if units.length != "m" and abs(start[2]) < spec.TINY_START_Z_M:
        positions = [start[:3]]
        positions += [s.target[:3] for s in steps if s.target is not None]
        positions += [s.poses[:, :3].ravel() for s in steps if s.poses is not None]
        largest = max(float(np.abs(p).max()) for p in positions) / k
        if largest < spec.TINY_POSITION:
            raise InputError(
                f"start: z = {z_file:g} {units.length} looks like metres; units.length is {units.length} "
                f"(every position is below {spec.TINY_POSITION:g} {units.length}); "
                f"expected positions in {units.length}, or units.length: m",
                file,
                line,
            )
    if units.length == "m" and abs(start[2]) > spec.HUGE_START_Z_M:
        raise InputError(
            f"start: z = {z_file:g} m looks like millimetres; units.length is m; "
            "expected positions in metres, or units.length: mm",
            file,
            line,
        )
