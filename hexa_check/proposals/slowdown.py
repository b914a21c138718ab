"""The smallest speed reduction that makes every stop from a step safe.

Steps start and end at rest (blends aside, see ``alone``), so a step can be checked on its
own: a one-step trajectory from the pose the step starts at. The speed factor is found by
bisection (largest factor whose step validates safe), then the whole adjusted trajectory is
validated again.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from hexa_check.robot.model import Robot
from hexa_check.trajectory.model import Step, Trajectory
from hexa_check.vocabulary import Status

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions, Validator

BISECTION_STEPS = 10
MIN_FACTOR = 0.02


@dataclass(frozen=True)
class Slowdown:
    """A slower version of one step."""

    step: Step  #: the adjusted step
    factor: float  #: new speed / old speed
    summary: str


def step_start_pose(trajectory: Trajectory, index: int) -> np.ndarray:
    """The pose a step starts at [m, rad]."""
    pose = np.asarray(trajectory.start, dtype=float)
    for step in trajectory.steps[:index]:
        pose = np.asarray(step.end_pose(pose), dtype=float)
    return pose


def scaled_step(step: Step, factor: float) -> Step:
    """``step`` run at ``factor`` times its speed (durations and sample times stretched)."""
    if step.kind in ("linear", "circular"):
        if step.speed_mps is None and step.angular_speed_rps is None:
            return replace(step, duration_s=(step.duration_s or 0.0) / factor)
        return replace(
            step,
            speed_mps=None if step.speed_mps is None else step.speed_mps * factor,
            angular_speed_rps=None if step.angular_speed_rps is None else step.angular_speed_rps * factor,
        )
    if step.kind in ("joint", "ptp"):
        if step.speed_fraction is None and step.angular_speed_rps is None:
            return replace(step, duration_s=(step.duration_s or 0.0) / factor)
        fraction = 1.0 if step.speed_fraction is None else step.speed_fraction
        return replace(
            step,
            speed_fraction=fraction * factor,
            angular_speed_rps=None if step.angular_speed_rps is None else step.angular_speed_rps * factor,
        )
    if step.kind == "samples" and step.times_s is not None:
        times = step.times_s / factor
        times.setflags(write=False)
        return replace(step, times_s=times, duration_s=float(times[-1]))
    return step


def alone(trajectory: Trajectory, step: Step, start: np.ndarray) -> Trajectory:
    """A trajectory holding only ``step``, from ``start``, ending at rest (its blend, if any, left out).

    A blended step is so checked as if it stopped at its target; the whole adjusted trajectory,
    blends included, is validated again before it is proposed.
    """
    return replace(trajectory, start=start, steps=(replace(step, index=0, blend_m=None),))


def find_slowdown(
    robot: Robot, trajectory: Trajectory, index: int, options: ValidationOptions, validate: Validator
) -> Slowdown | None:
    """The largest speed factor < 1 that makes step ``index`` validate safe, or None.

    Every trial is validated by ``validate`` with the run's ``options`` (rate, stop model,
    ``--exhaustive``) and the trajectory's own margin, so the factor found is the one the run
    would accept.
    """

    step = trajectory.steps[index]
    if step.kind not in ("linear", "samples", "joint", "ptp", "circular"):
        return None
    start = step_start_pose(trajectory, index)

    def safe(factor: float) -> bool:
        return validate(robot, alone(trajectory, scaled_step(step, factor), start), options).status == Status.SAFE

    if not safe(MIN_FACTOR):
        return None
    low, high = MIN_FACTOR, 1.0  # safe at low, unsafe at high
    for _ in range(BISECTION_STEPS):
        middle = np.sqrt(low * high)
        low, high = (middle, high) if safe(middle) else (low, middle)
    factor = float(np.floor(low * 1000) / 1000)  # a round figure, on the safe side
    new = scaled_step(step, factor)
    return Slowdown(new, factor, describe_slowdown(step, new, trajectory, factor))


def describe_slowdown(old: Step, new: Step, trajectory: Trajectory, factor: float) -> str:
    """``line N: speed A -> B unit/s (F% of the programmed speed) so that every stop ends clear``."""
    what = _speed_text(old, new, trajectory)
    return f"line {old.line}: {what} ({factor * 100:.1f}% of the programmed speed) so that every stop ends clear"


def _speed_text(old: Step, new: Step, trajectory: Trajectory) -> str:
    units = trajectory.units
    if old.speed_mps is not None and new.speed_mps is not None:
        return (
            f"speed {old.speed_mps / units.length_to_m:.4g} -> {new.speed_mps / units.length_to_m:.4g} {units.length}/s"
        )
    if old.kind in ("joint", "ptp") and new.speed_fraction is not None:
        before = 1.0 if old.speed_fraction is None else old.speed_fraction
        return f"speed {before:.4g} -> {new.speed_fraction:.4g} (fraction of the motion limits)"
    if old.angular_speed_rps is not None and new.angular_speed_rps is not None:
        k = units.angle_to_rad
        return f"angular speed {old.angular_speed_rps / k:.4g} -> {new.angular_speed_rps / k:.4g} {units.angle}/s"
    return f"duration {old.duration_s:.4g} -> {new.duration_s:.4g} s"
