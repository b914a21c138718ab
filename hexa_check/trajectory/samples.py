"""``samples`` segments: explicit timed poses, inline or from a CSV file.

Inline: ``samples: {times: [t0, t1, ...], poses: [[x, y, z, roll, pitch, yaw], ...]}``.
CSV: ``samples: {file: path.csv}``, the path relative to the trajectory file's folder; the
first line that is neither blank nor a ``#`` comment is the header ``t,x,y,z,roll,pitch,yaw``
(or ``t,x,y,z,qw,qx,qy,qz``: ``quaternions.py``), then one row per sample. Times [s] from the
segment start, poses in the trajectory's units.
Every error names the line of the offending item (the CSV line for CSV rows).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import NamedTuple

import numpy as np

from hexa_check.errors import InputError
from hexa_check.safe_text import token
from hexa_check.trajectory.angles import check_pose_rows
from hexa_check.trajectory.model import FloatArray, frozen_array, pose_from_si
from hexa_check.trajectory.quaternions import read_quaternion_rows
from hexa_check.trajectory.spec import (
    CSV_COLUMNS,
    CSV_HEADER,
    MAX_DURATION_S,
    MIN_SAMPLES,
    QUATERNION_COLUMNS,
    QUATERNION_HEADER,
    SAME_POSE_TOL_M,
    SAME_POSE_TOL_RAD,
)
from hexa_check.units import Units, bounded_pose
from hexa_check.yaml_source import LocatedDict, as_number, as_vector, line_of, read_text


class Samples(NamedTuple):
    """Validated samples: ``times_s`` (M,) [s], ``poses`` (M, 6) [m, rad], CSV ``source`` or None,
    and the line of each sample's pose (in the CSV file, or the trajectory file when inline)."""

    times_s: FloatArray
    poses: FloatArray
    source: str | None
    lines: tuple[int, ...] = ()


class _Located(NamedTuple):
    times: list[float]  # file units (s)
    poses: list[list[float]]  # file units
    file: str
    time_lines: list[int]
    pose_lines: list[int]
    first_line: int | None = None  # where the samples begin: the inline times, the CSV's header


def parse_samples(block: LocatedDict, what: str, units: Units, current: FloatArray) -> Samples:
    """Validate a ``samples`` mapping (keys already checked) that starts at ``current`` [m, rad]."""
    file = block.file
    if "file" in block and ("times" in block or "poses" in block):
        other = "times" if "times" in block else "poses"
        raise InputError(
            f"{what}: both 'file' and '{other}' given; expected either times and poses, or file",
            file,
            line_of(block, other),
        )
    if "file" in block:
        located = _read_csv(block, what, units)
        source: str | None = located.file
    elif "times" in block and "poses" in block:
        located = _inline(block, what)
        source = None
    else:
        missing = "poses" if "times" in block else "times"
        hint = f"missing key {missing!r}" if ("times" in block or "poses" in block) else "no samples"
        raise InputError(f"{what}: {hint}; expected 'times' and 'poses', or 'file'", file, block.line)
    return _validated(located, what, units, current, source)


def _inline(block: LocatedDict, what: str) -> _Located:
    file = block.file
    raw_times, raw_poses = block["times"], block["poses"]
    for key, raw in (("times", raw_times), ("poses", raw_poses)):
        if not isinstance(raw, list):
            raise InputError(f"{what}.{key}: expected a list, got {type(raw).__name__}", file, line_of(block, key))
    time_lines = [line_of(raw_times, i) or block.line for i in range(len(raw_times))]
    pose_lines = [line_of(raw_poses, i) or block.line for i in range(len(raw_poses))]
    times = [as_number(t, f"{what}.times[{i}] [s]", file, time_lines[i]) for i, t in enumerate(raw_times)]
    poses = [as_vector(p, 6, f"{what}.poses[{i}]", file, pose_lines[i]) for i, p in enumerate(raw_poses)]
    if len(times) != len(poses):
        raise InputError(
            f"{what}: {len(times)} times but {len(poses)} poses; expected one pose per time",
            file,
            line_of(block, "poses"),
        )
    return _Located(times, poses, file, time_lines, pose_lines, line_of(block, "times") or block.line)


def _read_csv(block: LocatedDict, what: str, units: Units) -> _Located:
    ref = block["file"]
    line = line_of(block, "file")
    if not isinstance(ref, str) or not ref.strip():
        raise InputError(f"{what}.file: expected the path of a CSV file, got {ref!r}", block.file, line)
    path = Path(ref)
    if not path.is_absolute():
        path = Path(block.file).parent / path
    if path.is_dir():
        raise InputError(f"{what}.file: {ref!r} is a folder, expected a CSV file (looked for {path})", block.file, line)
    if not path.is_file():
        raise InputError(f"{what}.file: no such CSV file {ref!r} (looked for {path})", block.file, line)
    csv = str(path)
    text = read_text(path, "samples CSV file").lstrip("\ufeff")
    rows = [(n, raw.strip()) for n, raw in enumerate(text.splitlines(), start=1)]
    rows = [(n, raw) for n, raw in rows if raw and not raw.startswith("#")]
    if not rows:
        raise InputError(f"empty samples file, expected the header {CSV_HEADER!r} and rows", csv, 1)
    header_line, header = rows[0]
    names = tuple(h.strip() for h in header.split(","))
    if names == QUATERNION_COLUMNS:  # orientation as quaternions: trajectory/quaternions.py
        data = rows[1:]
        lines = [n for n, _ in data]
        times, poses = read_quaternion_rows([raw for _, raw in data], lines, csv, units)
        return _Located(times, poses, csv, lines, lines, header_line)
    if names != CSV_COLUMNS:
        raise InputError(
            f"header {token(header)}: expected {CSV_HEADER!r} or {QUATERNION_HEADER!r} (t in s, poses in the "
            "trajectory's units)",
            csv,
            header_line,
        )
    data = rows[1:]
    lines = [n for n, _ in data]
    table = _parse_table([raw for _, raw in data], lines, csv)
    return _Located(table[:, 0].tolist(), table[:, 1:].tolist(), csv, lines, lines, header_line)


def _parse_table(rows: list[str], lines: list[int], csv: str) -> np.ndarray:
    """Rows of 7 comma-separated finite numbers as an (M, 7) array; bad rows by CSV line."""
    if not rows:
        return np.zeros((0, 7))
    try:
        table = np.loadtxt(io.StringIO("\n".join(rows)), delimiter=",", ndmin=2, comments=None, dtype=float)
        ok = table.shape[1] == 7
    except ValueError:
        ok = False
    if ok and np.isfinite(table).all():
        return table
    bad = [(line, problem) for line, row in zip(lines, rows, strict=True) if (problem := _row_problem(row))]
    first_line, problem = bad[0] if bad else (lines[0], "unreadable rows")
    more = ""
    if len(bad) > 1:
        others = ", ".join(str(n) for n, _ in bad[1:6]) + (", ..." if len(bad) > 6 else "")
        more = f" (and {len(bad) - 1} more bad rows: lines {others})"
    raise InputError(f"{problem}{more}", csv, first_line)


def _row_problem(row: str) -> str | None:
    cells = [c.strip() for c in row.split(",")]
    if len(cells) != len(CSV_COLUMNS):
        return f"expected {len(CSV_COLUMNS)} comma-separated numbers ({CSV_HEADER}), got {len(cells)}"
    for name, cell in zip(CSV_COLUMNS, cells, strict=True):
        try:
            value = float(cell) if "_" not in cell else float("x")  # NumPy refuses 1_0, Python reads 10
        except ValueError:
            return f"{name}: expected a number, got {token(cell)}"
        if not math.isfinite(value):
            return f"{name}: expected a finite number, got {token(cell)}"
    return None


def _validated(located: _Located, what: str, units: Units, current: FloatArray, source: str | None) -> Samples:
    times, file = located.times, located.file
    if len(times) < MIN_SAMPLES:
        where = located.time_lines[-1] if times else located.first_line
        raise InputError(f"{what}: {len(times)} sample(s); expected at least {MIN_SAMPLES}", file, where)
    if times[0] < 0:
        raise InputError(
            f"{what}: first time {times[0]:g} s; expected >= 0 (from the segment start)", file, located.time_lines[0]
        )
    for i in range(1, len(times)):
        if times[i] <= times[i - 1]:
            raise InputError(
                f"{what}: time {times[i]:g} s is not after the previous {times[i - 1]:g} s; "
                "expected strictly increasing times",
                file,
                located.time_lines[i],
            )
    if times[-1] > MAX_DURATION_S:
        raise InputError(
            f"{what}: time {times[-1]:g} s; expected at most {MAX_DURATION_S:g} s (one day)",
            file,
            located.time_lines[-1],
        )
    poses = np.array(
        [
            bounded_pose(units.pose_to_si(p), units, what, file, n)
            for p, n in zip(located.poses, located.pose_lines, strict=True)
        ]
    )
    check_pose_rows(poses, units, f"{what}.poses", file, located.pose_lines)
    gap = np.abs(poses[0] - current)
    if gap[:3].max() > SAME_POSE_TOL_M or gap[3:].max() > SAME_POSE_TOL_RAD:
        raise InputError(
            f"{what}: samples start at {_pose_text(poses[0], units)} but the previous segment ends at "
            f"{_pose_text(current, units)}; expected the first sample at the current pose "
            f"(within {SAME_POSE_TOL_M:g} m / {SAME_POSE_TOL_RAD:g} rad)",
            file,
            located.pose_lines[0],
        )
    return Samples(frozen_array(times), frozen_array(poses), source, tuple(located.pose_lines))


def _pose_text(pose: FloatArray, units: Units) -> str:
    values = ", ".join(f"{v:g}" for v in pose_from_si(pose, units))
    return f"[{values}] ({units.length}, {units.angle})"
