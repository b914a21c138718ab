"""Escape locks: the one parser for every source (robot file, trajectory file, config, ``--lock``).

A lock zeroes a pose component of the escape direction (paper eq. 19). Every source gives a
list of axis names out of ``x y z roll pitch yaw`` (a comma-separated string is accepted too);
each axis at most once, and at most five: with all six locked an escape cannot move at all.
The programme's locks (else the robot's) always hold; a configuration or ``--lock`` adds to
them (:func:`escape_locks`): a lock keeps the platform off something, so none may drop it.
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from typing import Any

from hexa_check.errors import InputError
from hexa_check.robot.model import POSE_AXES

ALL_LOCKED = "all six axes locked; an escape could not move, expected at most five"


def parse_locks(
    value: Any,
    file: str | None = None,
    line: int | None = None,
    key: str = "lock",
    item_lines: Sequence[int | None] | None = None,
) -> tuple[str, ...]:
    """Axes to lock, validated: a list (or comma-separated string) of names out of x y z roll pitch yaw.

    ``key`` names the setting in messages (``lock``, ``locks``, ``--lock``); ``item_lines``
    locates each list item when known. Raises :class:`InputError` ("file:line: key: ...").
    """
    if isinstance(value, str):
        value = [v.strip() for v in value.split(",") if v.strip()]
    if not isinstance(value, (list, tuple)):
        raise InputError(f"{key}: expected a list of axes out of {', '.join(POSE_AXES)}, got {value!r}", file, line)
    for i, axis in enumerate(value):
        where = (item_lines[i] if item_lines is not None and i < len(item_lines) else None) or line
        if not isinstance(axis, str) or axis not in POSE_AXES:
            hint = difflib.get_close_matches(axis, POSE_AXES, n=1) if isinstance(axis, str) else []
            suggestion = f"; did you mean {hint[0]!r}?" if hint else ""
            raise InputError(
                f"{key}[{i}]: unknown axis {axis!r}, expected one of {', '.join(POSE_AXES)}{suggestion}", file, where
            )
        if axis in value[:i]:
            raise InputError(f"{key}[{i}]: axis {axis!r} listed twice; expected each axis at most once", file, where)
    if len(value) >= len(POSE_AXES):
        raise InputError(f"{key}: {ALL_LOCKED}", file, line)
    return tuple(value)


def parse_lock_option(items: Sequence[str]) -> tuple[str, ...]:
    """``--lock`` values (repeatable, each comma-separated) -> axes, validated as every other source."""
    axes = [a.strip() for item in items for a in item.split(",") if a.strip()]
    return parse_locks(axes, None, None, key="--lock")


def escape_locks(extra: Sequence[str] | None, programme: Sequence[str], robot: Sequence[str]) -> tuple[str, ...]:
    """The locks of an escape: the programme's (else the robot's), and ``extra`` (a configuration's
    or ``--lock``) added to them, in the order of POSE_AXES. An :class:`InputError` when together
    they lock every axis."""
    base = tuple(programme) or tuple(robot)
    union = {*base, *(extra or ())}
    if len(union) >= len(POSE_AXES):
        raise InputError(f"--lock / locks with the programme's lock {list(base)}: {ALL_LOCKED}")
    return tuple(axis for axis in POSE_AXES if axis in union)
