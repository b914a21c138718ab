"""Joint logs as a controller records them: time plus the six actuator angles, one row per cycle.

CSV, comma or whitespace separated, ``#`` comments. The first non-comment line is the header:
``t,q1,q2,q3,q4,q5,q6`` (``time`` is accepted for ``t``). Units are declared per column in
brackets (``t[s],q1[deg],...``), by a comment line ``# units: deg`` (or ``rad``), or by the
caller (``--units``); a declared unit that contradicts the option is an error. Times are in
seconds (or ``ms``), strictly increasing. The CSV log ``simulate --log-dir`` writes
(``t_s,state,index_m,...,q1_rad..q6_rad``, ``q1_m..q6_m`` on prismatic robots) is read too: its time
and joint columns, in SI.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError
from hexa_check.safe_text import token
from hexa_check.units import ANGLE_UNITS_RAD, LENGTH_UNITS_M
from hexa_check.yaml_source import read_text

TIME_UNITS_S = {"s": 1.0, "ms": 1e-3}
_COLUMN = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[\s*([A-Za-z]+)\s*\])?\s*$")
MAX_ROWS = 20_000_000
MIN_STEP_S = 1e-5  #: a logged cycle shorter than this [s] (a log over 100 kHz, the --rate bound) is refused
MAX_LOG_S = 86_400.0  #: a log longer than this [s] (one day) is refused, like a programme


@dataclass(frozen=True)
class JointLog:
    """A joint log in SI: times [s] (N,) and actuator angles [rad] (N, 6)."""

    file: str
    times: NDArray[np.float64]
    joints: NDArray[np.float64]
    lines: NDArray[np.int64]  #: file line of each row


def read_joint_log(path: str | Path, angle_unit: str | None = None, prismatic: bool = False) -> JointLog:
    """Read a joint log; ``angle_unit`` ("rad"/"deg") applies when the file declares none.

    ``prismatic``: the robot's actuators are lengths (6-UPS, 6-PUS): the log's unit must then be a
    length unit (m, mm, cm), and the joints come out in metres.
    """
    table = LENGTH_UNITS_M if prismatic else ANGLE_UNITS_RAD
    kind, choices = ("length", "m, mm or cm") if prismatic else ("angle", "rad or deg")
    text = read_text(path, "joint log")
    declared: str | None = None
    header: list[str] | None = None
    header_line = 1
    time_scale = 1.0
    angle_scale: float | None = None
    rows: list[list[float]] = []
    lines: list[int] = []
    picked: list[int] | None = None  #: the columns t, q1..q6 of a simulation log
    for number, raw in enumerate(text.splitlines(), start=1):
        stripped = raw.strip()
        if stripped.startswith("#"):
            match = re.match(r"#\s*units\s*:\s*(\w+)\s*$", stripped)
            if match:
                declared = match.group(1)
                if declared not in table:
                    raise InputError(
                        f"units: {token(declared)} is not {'a' if prismatic else 'an'} {kind} unit, expected {choices}",
                        path,
                        number,
                    )
            continue
        if not stripped:
            continue
        fields = _fields(stripped, path, number)
        simulated = _sim_columns(fields) if header is None else None
        if simulated is not None:  # a `simulate --log-dir` log: SI columns
            picked, si_unit = simulated
            if si_unit != ("m" if prismatic else "rad"):
                actuators = "prismatic (lengths, m)" if prismatic else "revolute (angles, rad)"
                raise InputError(
                    f"a simulation log with joint columns in {si_unit}, expected {actuators} for this robot's "
                    "actuators",
                    path,
                    number,
                )
            if (angle_unit or declared or si_unit) != si_unit:
                raise InputError(
                    f"a simulation log's joint columns are in {si_unit} (SI), not {angle_unit or declared}",
                    path,
                    number,
                )
            header_line, header = number, fields
            angle_scale = 1.0
            continue
        if header is None:
            header_line = number
            header, units = _header(fields, path, number, table, kind, choices)
            time_scale = TIME_UNITS_S[units[0] or "s"]
            column_unit = {u for u in units[1:] if u}
            if len(column_unit) > 1:
                raise InputError(f"joint columns declare different units, expected one {kind} unit", path, number)
            if column_unit:
                column = column_unit.pop()
                if declared and declared != column:
                    raise InputError(
                        f"units: the comment says {declared} but the columns say {column}, expected one {kind} unit",
                        path,
                        number,
                    )
                declared = column
            unit = declared or angle_unit
            if angle_unit is not None and angle_unit not in table:
                raise InputError(f"--units {angle_unit}: expected {choices} for this robot's actuators", path, number)
            if declared and angle_unit and declared != angle_unit:
                raise InputError(f"the file declares {declared} but --units says {angle_unit}", path, number)
            if unit is None:
                raise InputError(
                    "no length unit: add '# units: mm' (or m, cm) or column units like q1[mm], or pass --units"
                    if prismatic
                    else "no angle unit: add '# units: deg' (or rad) or column units like q1[deg], or pass --units",
                    path,
                    number,
                )
            angle_scale = table[unit]
            continue
        if picked is not None:  # the simulation log's own row: its time and q1..q6 columns (SI)
            if len(fields) != len(header):
                raise InputError(f"expected {len(header)} values as in the header, got {len(fields)}", path, number)
            fields = [fields[k] for k in picked]
        if len(fields) != 7:
            raise InputError(f"expected 7 values (t and q1..q6), got {len(fields)}", path, number)
        try:
            values = [float(f) for f in fields]
        except ValueError:
            raise InputError(f"expected numbers, got {token(stripped)}", path, number) from None
        if not all(math.isfinite(v) for v in values):
            raise InputError("expected finite numbers, got NaN or infinity", path, number)
        if rows and values[0] * time_scale <= rows[-1][0]:
            raise InputError(
                f"time {values[0]:g} does not increase (previous row {rows[-1][0] / time_scale:g})", path, number
            )
        if rows and values[0] * time_scale - rows[-1][0] < MIN_STEP_S:
            raise InputError(
                f"time step {values[0] * time_scale - rows[-1][0]:.3g} s after the previous row; expected steps of "
                f"at least {MIN_STEP_S:g} s (a log of at most {1 / MIN_STEP_S:,.0f} Hz)",
                path,
                number,
            )
        if rows and values[0] * time_scale - rows[0][0] > MAX_LOG_S:
            raise InputError(f"the log lasts more than {MAX_LOG_S:g} s (one day), expected a bounded log", path, number)
        rows.append([values[0] * time_scale, *values[1:]])
        lines.append(number)
        if len(rows) > MAX_ROWS:
            raise InputError(f"more than {MAX_ROWS} rows, expected a bounded log", path, number)
    if header is None:
        raise InputError("empty joint log, expected a header t,q1,...,q6 and rows", path, 1)
    if len(rows) < 2:
        raise InputError("expected at least two rows of samples", path, max(lines, default=header_line))
    data = np.array(rows)
    assert angle_scale is not None
    return JointLog(str(path), data[:, 0].copy(), data[:, 1:] * angle_scale, np.array(lines))


#: what replay takes from a simulation log: time and the joints, in rad (revolute) or m (prismatic)
SIM_LOG_COLUMNS = {unit: ("t_s", *(f"q{i}_{unit}" for i in range(1, 7))) for unit in ("rad", "m")}


def _fields(row: str, path: str | Path, number: int) -> list[str]:
    """The values of one row: separated by commas or semicolons (none empty; one at the row's end is
    allowed), else by white space."""
    if "," not in row and ";" not in row:
        return row.split()
    fields = [f.strip() for f in re.split(r"[,;]", row)]
    if len(fields) > 1 and fields[-1] == "":  # one separator at the end of the row: no value after it
        fields.pop()
    if "" in fields:
        raise InputError(f"column {fields.index('') + 1} is empty, expected a value in every column", path, number)
    return fields


def _sim_columns(fields: list[str]) -> tuple[list[int], str] | None:
    """The positions of t_s and q1..q6 in a ``simulate --log-dir`` header (hexa_check.sim_log) and
    the joints' unit ("rad" or "m"), or None when ``fields`` is not such a header."""
    names = [f.strip().lower() for f in fields]
    if not names or names[0] != "t_s" or "state" not in names:
        return None
    for unit, columns in SIM_LOG_COLUMNS.items():
        if set(columns) <= set(names):
            return [names.index(column) for column in columns], unit
    return None


def _header(
    fields: list[str],
    path: str | Path,
    number: int,
    table: dict[str, float] = ANGLE_UNITS_RAD,
    kind: str = "angle",
    choices: str = "rad or deg",
) -> tuple[list[str], list[str | None]]:
    names, units = [], []
    for field in fields:
        match = _COLUMN.match(field)
        if not match:
            raise InputError(f"header: cannot read column {token(field)}, expected t,q1,...,q6", path, number)
        names.append(match.group(1).lower())
        units.append(match.group(2))
    expected = ["t", "q1", "q2", "q3", "q4", "q5", "q6"]
    if names and names[0] == "time":
        names[0] = "t"
    if names != expected:
        raise InputError(f"header: expected columns t,q1,q2,q3,q4,q5,q6, got {token(','.join(names))}", path, number)
    if units[0] not in (None, *TIME_UNITS_S):
        raise InputError(f"header: time unit {units[0]!r}, expected s or ms", path, number)
    for unit in units[1:]:
        if unit is not None and unit not in table:
            raise InputError(f"header: {kind} unit {unit!r}, expected {choices}", path, number)
    return names, units
