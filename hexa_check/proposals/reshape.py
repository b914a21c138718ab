"""A reshaped linear step that keeps I above the release threshold plus a margin.

Only the degrees of freedom the step declares ``free`` (with their tolerances) change; when
none are declared or they do not suffice, the least deviation with every axis free (up to
50 mm / 15 deg) is proposed instead, and its summary says so (a reviewer decides). The
offset from the programmed path is w(s) * delta: w is a smooth bump (zero value, slope and
curvature at both ends, so the reshaped step blends in and out with continuous velocity and
acceleration) peaking where the path dips, or a smoothstep when the dip is at the step's end.
delta grows along the tolerance-scaled gradient of I at the worst pose, each time by the least
amount that lifts the minimum of I to the target (bisection): the least deviation in that
direction. The proposal writes it as a few blended ``linear`` moves through via points on
the offset path (:mod:`hexa_check.proposals.via_points`), or, when none of those validates,
as the ``samples`` step built here on the original timing.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from hexa_check.index.measure import index_detail, index_with_status
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.model import POSE_AXES, Robot
from hexa_check.sampling import SampledTrajectory
from hexa_check.timing.path import LinearPath
from hexa_check.timing.piece import Piece
from hexa_check.trajectory.model import Step, frozen_array, frozen_mapping

FloatArray = NDArray[np.float64]

MARGIN_M = 0.002  #: target: I >= release + this margin on the reshaped step [m]
GRID = 241  #: path points checked
SAMPLE_RATE_HZ = 200.0  #: rate of the written samples
OUTER_ITERATIONS = 6
BISECTIONS = 30
#: the box searched when the declared tolerances do not suffice [m, m, m, rad, rad, rad]
GENEROUS = (0.05, 0.05, 0.05, float(np.radians(15)), float(np.radians(15)), float(np.radians(15)))
END_PEAK = 0.98  #: a bump peaking this close to the step's end moves the end pose (bump())
NEGLIGIBLE = 1e-3  #: offsets below this share of GENEROUS (0.05 mm, 0.015 deg) are dropped


@dataclass(frozen=True)
class Reshape:
    """Outcome of a reshape attempt."""

    step: Step | None  #: the new samples step; None when no reshape within the tolerances exists
    offset: FloatArray  #: delta per axis [m, rad]
    index_min: float  #: lowest I on the reshaped step [m]
    summary: str
    peak: float = 1.0  #: path parameter s of the bump's peak (1: the end pose moves too)


def bump(s: FloatArray, peak: float) -> FloatArray:
    """Smooth weight w(s) on [0, 1]: 0 with zero slope and curvature at 0 (and at 1 unless peak = 1)."""
    if peak >= END_PEAK:
        return s**3 * (10.0 - 15.0 * s + 6.0 * s * s)  # C2 smoothstep: the end pose moves too
    peak = min(max(peak, 0.02), END_PEAK)
    a = 3.0 * max(1.0, peak / (1.0 - peak))
    b = 3.0 * max(1.0, (1.0 - peak) / peak)
    return (s / peak) ** a * ((1.0 - s) / (1.0 - peak)) ** b


def find_reshape(robot: Robot, samples: SampledTrajectory, index: int, margin_m: float = MARGIN_M) -> Reshape:
    """Reshape linear step ``index`` of the sampled trajectory within its ``free`` tolerances."""
    piece = samples.pieces[index]
    step = piece.step
    path = piece.path
    if step.kind in ("joint", "ptp"):
        return Reshape(
            None,
            np.zeros(6),
            np.nan,
            f"line {step.line}: {step.kind} moves are not reshaped (their path is whatever the joints give); "
            "a linear move to the same pose, or a via pose, takes another path",
        )
    if step.kind != "linear":
        return Reshape(
            None, np.zeros(6), np.nan, f"line {step.line}: only linear steps can be reshaped, not {step.kind}"
        )
    if not isinstance(path, LinearPath):  # one window of a blended chain
        return Reshape(
            None, np.zeros(6), np.nan, f"line {step.line}: blended moves are not reshaped; remove the blend to get one"
        )
    target = robot.release_threshold_m + margin_m
    s = np.linspace(0.0, 1.0, GRID)
    base = path.poses(s)
    tolerance = np.array([step.free.get(axis, 0.0) for axis in POSE_AXES])
    base_index, _ = index_with_status(robot, base)
    worst = int(np.nanargmin(np.where(np.isfinite(base_index), base_index, -np.inf)))
    weight = bump(s, float(s[worst]))
    delta, low = np.zeros(6), -np.inf
    if tolerance.any():
        delta, low = _grow(robot, base, weight, tolerance, target)
    head = "reshaped within free tolerances"
    if low < target:  # beyond the declared tolerances: the least deviation with every axis free, flagged
        reason = (
            f"no reshape within the free tolerances (lowest I {low:.4f} m < {target:.3f} m)"
            if tolerance.any()
            else "the step declares no free axes"
        )
        delta, wide_low = _grow(robot, base, weight, np.asarray(GENEROUS), target)
        if wide_low < target:
            return Reshape(
                None,
                delta,
                wide_low,
                f"line {step.line}: {reason}; even 50 mm / 15 deg on every axis would not lift I to {target:.3f} m: "
                "choose another path",
            )
        used = np.abs(delta) > NEGLIGIBLE * np.asarray(GENEROUS)  # again on the axes that matter
        fewer, fewer_low = _grow(robot, base, weight, np.where(used, GENEROUS, 0.0), target)
        delta, low = (fewer, fewer_low) if fewer_low >= target else (delta, wide_low)
        head = f"{reason}: reshaped with every axis free (review: the path leaves the programmed one)"
    new_step = _as_samples(step, piece, path, delta, float(s[worst]))
    units = samples.trajectory.units
    scale = [units.length_to_m] * 3 + [units.angle_to_rad] * 3
    names = [units.length] * 3 + [units.angle] * 3
    parts = [f"{axis} {delta[i] / scale[i]:+.3g} {names[i]}" for i, axis in enumerate(POSE_AXES) if abs(delta[i]) > 0]
    end_moves = float(s[worst]) >= END_PEAK  # bump(): the end pose moves with the offset
    moved = "end pose moved by" if end_moves else "peak offset"
    summary = (
        f"line {step.line}: {head} ({moved} {', '.join(parts)}); lowest I on the step {low:.4f} m >= {target:.3f} m"
    )
    if end_moves:
        summary += "; the steps after it start from the moved end pose"
    return Reshape(new_step, delta, low, summary, float(s[worst]))


def _lowest(robot: Robot, poses: FloatArray) -> float:
    """Lowest I over poses, -inf if any is unreachable or outside the limits."""
    index, status = index_with_status(robot, poses)
    if not (leg_limits(robot, poses).within_limits.all() and np.all(status == 0)):
        return -np.inf
    return float(index.min())


def _grow(
    robot: Robot, base: FloatArray, weight: FloatArray, tolerance: FloatArray, target: float
) -> tuple[FloatArray, float]:
    """Offset delta inside the tolerance box lifting min I to ``target`` (or as far as it gets)."""
    delta = np.zeros(6)
    low = _lowest(robot, base)
    for _ in range(OUTER_ITERATIONS):
        if low >= target:
            break
        poses = base + weight[:, None] * delta
        index, _ = index_with_status(robot, poses)
        worst = int(np.nanargmin(np.where(np.isfinite(index), index, -np.inf)))
        gradient = index_detail(robot, poses[worst : worst + 1]).gradient[0]
        if not np.all(np.isfinite(gradient)):
            break
        direction = gradient * tolerance**2  # steepest ascent with the tolerances as the scale
        if not direction.any():
            break
        direction = direction / np.max(np.abs(direction[tolerance > 0]) / tolerance[tolerance > 0])
        room = _room(delta, direction, tolerance)
        if room <= 1e-12:
            break

        def lowest_at(t: float, d: FloatArray = direction, offset: FloatArray = delta) -> float:
            return _lowest(robot, base + weight[:, None] * (offset + t * d))

        if lowest_at(room) < target:
            delta = delta + room * direction
            low = lowest_at(0.0)
            continue
        lo, hi = 0.0, room
        for _ in range(BISECTIONS):
            middle = 0.5 * (lo + hi)
            lo, hi = (lo, middle) if lowest_at(middle) >= target else (middle, hi)
        delta = delta + hi * direction
        low = _lowest(robot, base + weight[:, None] * delta)
    return delta, low


def _room(delta: FloatArray, direction: FloatArray, tolerance: FloatArray) -> float:
    """Largest t with |delta + t direction| <= tolerance in every axis."""
    room = np.inf
    for i in range(6):
        if direction[i] > 0:
            room = min(room, (tolerance[i] - delta[i]) / direction[i])
        elif direction[i] < 0:
            room = min(room, (-tolerance[i] - delta[i]) / direction[i])
    return max(0.0, float(room))


def _as_samples(step: Step, piece: Piece, path: LinearPath, delta: FloatArray, peak: float) -> Step:
    """The reshaped step as timed samples on the original move's timing."""
    duration = float(piece.duration_s)
    assert piece.profile is not None  # a linear move is timed by its path profile
    count = max(3, int(np.ceil(duration * SAMPLE_RATE_HZ)) + 1)
    times = np.linspace(0.0, duration, count)
    s, _, _ = piece.profile.evaluate(times)
    poses = path.poses(s) + bump(np.clip(s, 0.0, 1.0), peak)[:, None] * delta
    name = f"{step.name} (reshaped)" if step.name else "reshaped by hexa-check"
    return replace(
        step,
        kind="samples",
        name=name,
        target=None,
        speed_mps=None,
        angular_speed_rps=None,
        duration_s=duration,
        times_s=frozen_array(times),
        poses=frozen_array(poses),
        free=frozen_mapping(),
        blend_m=None,
        source=None,
    )
