"""The timing keys of a move (linear, circular, joint): which of speed, angular_speed, duration."""

from __future__ import annotations

from typing import Any

from hexa_check.errors import InputError
from hexa_check.trajectory import spec
from hexa_check.yaml_source import LocatedDict, as_number, line_of

TIMING_KEYS = ("speed", "duration", "angular_speed")


def timing_keys(
    block: LocatedDict, where: str, expected: str = "one of speed, duration, angular_speed"
) -> dict[str, bool]:
    """Which timing keys ``block`` has; a duration beside a speed, or no timing at all, is an
    error at its line (``expected`` says what a move of this kind takes)."""
    has = {key: key in block for key in TIMING_KEYS}
    if has["duration"] and (has["speed"] or has["angular_speed"]):
        other = "speed" if has["speed"] else "angular_speed"
        raise InputError(
            f"{where}: both duration and {other}; expected a duration, or a speed and/or an angular_speed",
            block.file,
            line_of(block, other),
        )
    if not any(has.values()):
        raise InputError(f"{where}: no timing; expected {expected}", block.file, block.line)
    return has


def parse_duration(value: Any, what: str, file: str, line: int | None) -> float:
    """A duration [s]: a finite number > 0 and at most one day (``spec.MAX_DURATION_S``)."""
    return as_number(value, f"{what} [s]", file, line, minimum=0.0, strict_min=True, maximum=spec.MAX_DURATION_S)
