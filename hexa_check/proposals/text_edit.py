"""A proposal as an edit of the input's own text: comments, layout and every unchanged line kept.

Only the lines of the changed segments are rewritten, each as a one-line flow mapping like the
input's (``- linear: {to: [...], speed: 85.5, name: ...}``); a slowdown changes only the
numbers of ``speed`` / ``angular_speed`` / ``duration`` on its line. Where that is not possible
(a changed segment written over several lines, a file that refers to other files by relative
paths, which a proposal in another folder would break) the caller writes the whole programme
instead. The edited text is loaded and validated again by the caller: what is written is what
was checked.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence

import numpy as np

from hexa_check.trajectory.model import Step, Trajectory, Units

#: one segment item on one line: indentation, kind, the flow mapping, an optional comment
_ITEM = re.compile(r"^(?P<indent>\s*)- (?P<kind>\w+): (?P<body>\{.*\})(?P<tail>\s*(?:#.*)?)$")
_FILE_KEY = re.compile(r"^\s*(?:-\s+)?(?:\w+:\s*\{[^#]*\bfile\s*:|file\s*:)", re.M)
_PLAIN = re.compile(r"^[A-Za-z0-9_ ./()+-]*[A-Za-z0-9_./()+-]$")  #: a name that needs no quotes in flow YAML


def _number(value: float) -> str:
    """A figure as written into a programme: 6 significant digits, no trailing zeros."""
    text = f"{value:.6g}"
    return text if "e" not in text else f"{value:.6f}".rstrip("0").rstrip(".")


def _name(text: str) -> str:
    return text if _PLAIN.match(text) and not text[0].isdigit() else json.dumps(text)


def _pose(pose: np.ndarray, units: Units) -> str:
    scale = [units.length_to_m] * 3 + [units.angle_to_rad] * 3
    return "[" + ", ".join(_number(float(v) / k) for v, k in zip(pose, scale, strict=True)) + "]"


def linear_item(step: Step, units: Units) -> str:
    """The flow mapping of a linear move in the file's units (what follows ``- linear: ``)."""
    assert step.target is not None
    parts = [f"to: {_pose(step.target, units)}"]
    if step.speed_mps is not None:
        parts.append(f"speed: {_number(step.speed_mps / units.length_to_m)}")
    if step.angular_speed_rps is not None:
        parts.append(f"angular_speed: {_number(step.angular_speed_rps / units.angle_to_rad)}")
    if step.duration_s is not None:
        parts.append(f"duration: {_number(step.duration_s)}")
    if step.blend_m is not None:
        parts.append(f"blend: {_number(step.blend_m / units.length_to_m)}")
    if step.name:
        parts.append(f"name: {_name(step.name)}")
    return "{" + ", ".join(parts) + "}"


def move_item(step: Step, units: Units, prismatic: bool = False) -> str:
    """The flow mapping of a linear, ``ptp`` or ``joint`` move in the file's units (what follows
    ``- KIND: ``); a joint target in the angle unit, or the length unit on a robot with prismatic
    actuators."""
    if step.kind == "linear":
        return linear_item(step, units)
    if step.kind == "joint":
        assert step.joints is not None
        scale = units.length_to_m if prismatic else units.angle_to_rad
        parts = ["to: [" + ", ".join(_number(float(q) / scale) for q in step.joints) + "]"]
    else:
        assert step.target is not None
        parts = [f"to: {_pose(step.target, units)}"]
    if step.speed_fraction is not None:
        parts.append(f"speed: {_number(step.speed_fraction)}")
    if step.angular_speed_rps is not None:
        parts.append(f"angular_speed: {_number(step.angular_speed_rps / units.angle_to_rad)}")
    if step.duration_s is not None:
        parts.append(f"duration: {_number(step.duration_s)}")
    if step.name:
        parts.append(f"name: {_name(step.name)}")
    return "{" + ", ".join(parts) + "}"


def _retimed(body: str, old: Step, new: Step, units: Units) -> str | None:
    """``body`` with the timing figures of ``new`` (a slowdown of ``old``), or None when a key moves."""
    angle = units.angle_to_rad
    length = units.length_to_m
    speed_scale = 1.0 if new.kind in ("joint", "ptp") else length
    pairs = [
        ("speed", old.speed_fraction if old.kind in ("joint", "ptp") else old.speed_mps,
         new.speed_fraction if new.kind in ("joint", "ptp") else new.speed_mps, speed_scale),
        ("angular_speed", old.angular_speed_rps, new.angular_speed_rps, angle),
        ("duration", old.duration_s, new.duration_s, 1.0),
    ]  # fmt: skip
    for key, before, after, scale in pairs:
        pattern = re.compile(rf"(\b{key}:\s*)([-+0-9.eE]+)")
        present = pattern.search(body) is not None
        if before is None and after is None:
            continue
        if after is None or not present:  # a key to add or to drop: not an in-place edit
            return None
        figure = _number(after / scale)
        body = pattern.sub(lambda m: m.group(1) + figure, body, count=1)  # noqa: B023 (used at once)
    return body


def edited_text(
    source: str,
    original: Trajectory,
    replacements: dict[int, Step | tuple[Step, ...]],
    header: str,
    prismatic: bool = False,
) -> str | None:
    """The input ``source`` with the segments ``replacements`` changes rewritten in place, and
    ``header`` as leading ``#`` lines; None when the edit cannot keep the file's meaning.
    ``prismatic``: the robot's actuators are prismatic (joint targets are lengths)."""
    if original.robot_path.endswith((".yaml", ".yml")) or _FILE_KEY.search(source):
        return None  # relative paths would not resolve from the proposal's folder
    lines = source.splitlines(keepends=True)
    for index in sorted(replacements, reverse=True):
        old = original.steps[index]
        row = old.line - 1
        if not 0 <= row < len(lines):
            return None
        text = lines[row].rstrip("\n")
        match = _ITEM.match(text)
        if match is None or match["kind"] != old.kind or match["body"].count("{") != match["body"].count("}"):
            return None
        new = replacements[index]
        if isinstance(new, Step) and new.kind == old.kind:
            body = _retimed(match["body"], old, new, original.units)
            if body is None:
                return None
            rows = [f"{match['indent']}- {old.kind}: {body}{match['tail']}"]
        else:
            moves: Sequence[Step] = (new,) if isinstance(new, Step) else new
            if any(m.kind not in ("linear", "ptp", "joint") or m.target is None for m in moves):
                return None
            rows = [f"{match['indent']}- {m.kind}: {move_item(m, original.units, prismatic)}" for m in moves]
            rows[0] += match["tail"]
        newline = "\n" if lines[row].endswith("\n") else ""
        lines[row : row + 1] = [r + "\n" for r in rows[:-1]] + [rows[-1] + newline]
    head = "".join(f"# {line}".rstrip() + "\n" for line in header.splitlines())
    return head + "".join(lines)


def unified_diff(before: str, after: str, from_name: str, to_name: str) -> str:
    """``diff -u`` of two texts (empty when equal)."""
    import difflib

    return "".join(
        difflib.unified_diff(
            before.splitlines(keepends=True), after.splitlines(keepends=True), fromfile=from_name, tofile=to_name
        )
    )
