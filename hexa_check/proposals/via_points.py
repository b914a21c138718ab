"""A reshape written as a few ``linear`` moves through via points, with ``blend``: reviewable in a diff.

The reshaped path of :mod:`hexa_check.proposals.reshape` is p(s) = path(s) + w(s) delta. Via
points are taken on it at s = k / (K + 1), k = 1..K; the moves between them keep the programmed
move's speeds (or share its duration by path parameter), and each corner is blended with the
largest radius allowed (half the shorter neighbouring move) or a fraction of it. Candidates go
from the fewest moves and the roundest corners up; the first whose moves validate safe on their
own (from the step's start pose, at the run's options) is taken. When none does but one fails
only by its stops (braking, limits, uncertified), that one is proposed at the largest common
speed factor that makes it safe. None: nothing works, and the reshape stays a ``samples`` step.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING, Protocol

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.proposals.reshape import bump
from hexa_check.trajectory.model import Step, Trajectory, frozen_array, frozen_mapping
from hexa_check.vocabulary import Status

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions, Validator
    from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]


class PathLike(Protocol):
    """A step's geometric path: poses at path parameters s in [0, 1]."""

    def poses(self, s: FloatArray) -> FloatArray:
        """Poses (M, 6) [m, rad] at ``s`` (M,)."""
        ...


VIA_COUNTS = (1, 2, 3, 4)  #: via points tried, fewest first
BLEND_SHARES = (0.9, 0.5, 0.0)  #: share of the largest blend radius tried per count (0: stop at each via)


def via_poses(path: PathLike, delta: FloatArray, peak: float, count: int) -> FloatArray:
    """``count`` poses on the reshaped path at s = k / (count + 1), then its end, shape (count + 1, 6) [m, rad]."""
    s = np.append(np.arange(1, count + 1) / (count + 1), 1.0)
    return np.asarray(path.poses(s), dtype=np.float64) + bump(s, peak)[:, None] * delta


def via_moves(step: Step, start: FloatArray, poses: FloatArray, blend_share: float) -> tuple[Step, ...]:
    """Linear moves from ``start`` through ``poses`` (the last is the end), timed as ``step``."""
    points = np.vstack([start, poses])
    lengths = np.linalg.norm(np.diff(points[:, :3], axis=0), axis=1)
    moves = []
    for k in range(poses.shape[0]):
        blend = None
        if k < poses.shape[0] - 1 and blend_share > 0:
            radius = blend_share * 0.5 * min(lengths[k], lengths[k + 1])
            blend = float(radius) if radius > 1e-6 else None
        duration = None if step.duration_s is None else float(step.duration_s) / poses.shape[0]  # equal s shares
        name = f"{step.name or 'reshaped'} ({k + 1}/{poses.shape[0]})"
        moves.append(
            replace(
                step,
                name=name,
                target=frozen_array(poses[k]),
                duration_s=duration,
                free=frozen_mapping(),
                blend_m=blend,
            )
        )
    return tuple(moves)


def find_via_moves(
    robot: Robot,
    trajectory: Trajectory,
    index: int,
    path: PathLike,
    delta: FloatArray,
    peak: float,
    options: ValidationOptions,
    validate: Validator,
) -> tuple[tuple[Step, ...], float] | None:
    """The fewest blended linear moves along the reshape of step ``index`` that validate safe (with the
    run's ``validate`` and ``options``) and their speed factor (1: the step's own speeds), or None."""
    from hexa_check.proposals.slowdown import step_start_pose

    step = trajectory.steps[index]
    start = step_start_pose(trajectory, index)
    slower: tuple[Step, ...] | None = None  # the first candidate that only brakes badly

    def alone(moves: tuple[Step, ...]) -> Trajectory:
        return replace(trajectory, start=start, steps=tuple(replace(m, index=k) for k, m in enumerate(moves)))

    for count in VIA_COUNTS:
        poses = via_poses(path, delta, peak, count)
        for share in BLEND_SHARES:
            moves = via_moves(step, start, poses, share)
            try:
                check = validate(robot, alone(moves), options)
            except HexaCheckError:  # a candidate the timing refuses (e.g. a blend too large): try the next
                continue
            if check.status == Status.SAFE:
                return moves, 1.0
            if slower is None and check.findings and all(f.cause in SLOWER_FIXES for f in check.findings):
                slower = moves
    if slower is not None:  # the path clears, only its stops do not: the same moves, slower
        return _slowed(slower, lambda moves: validate(robot, alone(moves), options).status == Status.SAFE)
    return None


SLOWER_FIXES = ("braking", "limits", "uncertified")  #: the causes a slower move can fix


def _slowed(moves: tuple[Step, ...], safe: Callable[[tuple[Step, ...]], bool]) -> tuple[tuple[Step, ...], float] | None:
    """``moves`` at the largest common speed factor (bisection, as a slowdown) whose moves are ``safe``, or None."""
    from hexa_check.proposals.slowdown import BISECTION_STEPS, MIN_FACTOR, scaled_step

    def scaled(factor: float) -> tuple[Step, ...]:
        return tuple(scaled_step(m, factor) for m in moves)

    if not safe(scaled(MIN_FACTOR)):
        return None
    low, high = MIN_FACTOR, 1.0
    for _ in range(BISECTION_STEPS):
        middle = float(np.sqrt(low * high))
        low, high = (middle, high) if safe(scaled(middle)) else (low, middle)
    factor = float(np.floor(low * 1000) / 1000)  # a round figure, on the safe side
    return scaled(factor), factor
