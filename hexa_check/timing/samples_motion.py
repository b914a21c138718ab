"""``samples`` steps are timed motion: their joint velocity, acceleration and jerk, checked.

Between its rows a samples step follows a cubic spline in pose (``SplinePath``). Consecutive
samples steps (the next one's times starting at 0) share one spline; at its ends the robot is
at rest (before the first step, a dwell, a linear move, a hold before a first time t0 > 0,
the end of the programme), so the spline is clamped to zero velocity there. A step that moves
away from rest at speed, ends at speed, or kinks, so shows as joint acceleration.

For every knot interval of a spline the joint rates are evaluated on the interval's own cubic
(the pose polynomial, not the spline across a knot) at its start and at points no further
apart than one controller period of the robot and than ``MOTION_STEP_S`` (1 ms),
independently of the sampling rate:
q_dot, q_ddot by central differences of the IK in time (step ``TIME_STEP_S``, at most an
eighth of the interval) and the jerk by a central difference of q_ddot. At the spline's two
ends the acceleration jumps from 0 (rest) to the spline's: the controller applies that step
within one period, a jerk of |q_ddot| / T.
Every maximal run of points beyond the motion limits is one :class:`LimitNote`, located at the
row (knot) nearest its worst point. A run of points where a leg cannot reach the path (no
rates) is a note of cause ``unreachable`` (fail closed: the rows may be reachable while the
spline between them is not).
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.architecture import kinematics_of
from hexa_check.kinematics.threads import run_rows
from hexa_check.motion_limits import MOTION_STEP_S, RATE_TOL, VELOCITY_TOL, figure
from hexa_check.runs import true_runs
from hexa_check.timing.path import SplinePath

if TYPE_CHECKING:
    from hexa_check.robot.model import Robot
    from hexa_check.timing.piece import LimitNote, Piece

FloatArray = NDArray[np.float64]

TIME_STEP_S = 1e-4  #: finite-difference step in time for q_dot, q_ddot and the jerk (of q_ddot) [s]
QUANTITIES = (("velocity", "/s"), ("acceleration", "/s^2"), ("jerk", "/s^3"))  #: after the joint unit


def join_samples(pieces: list[Piece]) -> list[Piece]:
    """``pieces`` with every run of consecutive samples steps on one clamped spline.

    A samples step continues the one before it (no rest between) when both are samples steps
    and its times start at 0; a first time t0 > 0 holds the first pose for t0 (rest).
    """
    out = list(pieces)
    k = 0
    while k < len(out):
        if out[k].step.kind != "samples":
            k += 1
            continue
        group = [k]
        while group[-1] + 1 < len(out) and _continues(out[group[-1] + 1]):
            group.append(group[-1] + 1)
        origin = out[k].start_s
        times, poses = [], []
        for n, j in enumerate(group):
            step = out[j].step
            assert step.times_s is not None and step.poses is not None
            first = 0 if n == 0 else 1  # a continuing step's first sample is the previous one's last
            times.append(out[j].start_s - origin + step.times_s[first:])
            poses.append(step.poses[first:])
        path = SplinePath.through(np.concatenate(times), np.concatenate(poses))
        for j in group:
            out[j] = replace(out[j], path=replace(path, offset_s=out[j].start_s - origin))
        k = group[-1] + 1
    return out


def _continues(piece: Piece) -> bool:
    times = piece.step.times_s
    return piece.step.kind == "samples" and times is not None and float(times[0]) == 0.0


def samples_motion_notes(robot: Robot, pieces: list[Piece] | tuple[Piece, ...], file: str) -> list[LimitNote]:
    """A note per run of samples-step motion beyond the robot's motion limits (in time order)."""
    notes: list[LimitNote] = []
    k = 0
    while k < len(pieces):
        path = pieces[k].path
        if not isinstance(path, SplinePath) or pieces[k].step.kind != "samples":
            k += 1
            continue
        group = [k]
        while group[-1] + 1 < len(pieces):
            other = pieces[group[-1] + 1].path
            if not (isinstance(other, SplinePath) and other.times is path.times):
                break
            group.append(group[-1] + 1)
        notes.extend(_group_notes(robot, [pieces[j] for j in group], file))
        k = group[-1] + 1
    return notes


def _knot_rows(group: list[Piece], file: str) -> tuple[list[int], list[int], list[str]]:
    """Step index, file line and file of every knot of a group's spline."""
    steps, lines, files = [], [], []
    for n, piece in enumerate(group):
        step = piece.step
        assert step.times_s is not None
        count = step.times_s.size
        rows = list(step.sample_lines) if len(step.sample_lines) == count else [step.line] * count
        where = step.source if step.source is not None and len(step.sample_lines) == count else file
        first = 0 if n == 0 else 1
        steps += [step.index] * (count - first)
        lines += rows[first:]
        files += [where] * (count - first)
    return steps, lines, files


def joint_rates(robot: Robot, path: SplinePath) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Joint velocity [rad/s], acceleration [rad/s^2] and jerk [rad/s^3], each (P, 6), along a
    spline, at the spline-clock times (P,) [s] returned first: every knot, and points at most one
    controller period of the robot, and at most MOTION_STEP_S, apart within each interval (each
    on its interval's cubic)."""
    knots = path.times
    spline = path.spline
    widths = np.diff(knots)
    spacing = min(robot.period_s, MOTION_STEP_S)
    per = np.maximum(2, np.ceil(widths / spacing - 1e-9)).astype(np.int64)
    interval = np.repeat(np.arange(widths.size), per)
    starts = np.concatenate([[0], np.cumsum(per)[:-1]])
    fraction = (np.arange(interval.size) - np.repeat(starts, per)) / np.repeat(per, per)
    local = fraction * widths[interval]
    # the last knot, on the last interval's cubic
    interval = np.append(interval, widths.size - 1)
    local = np.append(local, widths[-1])
    c3, c2, c1, c0 = (np.ascontiguousarray(spline.c[k][interval]) for k in range(4))  # highest power first
    # difference steps: TIME_STEP_S, or an eighth of the interval where it is shorter, so the
    # stencil stays on and next to the interval it describes
    step = np.minimum(TIME_STEP_S, widths[interval] / 8.0)

    def at(multiple: int) -> FloatArray:
        s = (local + multiple * step)[:, None]
        return np.ascontiguousarray(((c3 * s + c2) * s + c1) * s + c0)

    poses = {m: at(m) for m in (-2, -1, 0, 1, 2)}  # the five poses the three stencils share
    if np.any(robot.tool):  # the rows are TCP poses: the IK wants the platform's (kinematics/tool.py)
        from hexa_check.kinematics.tool import tcp_to_platform

        poses = {m: np.ascontiguousarray(tcp_to_platform(p, robot.tool)) for m, p in poses.items()}
    first, second = [], []
    for m in (-1, 0, 1):
        q1, q2 = np.empty(poses[m].shape), np.empty(poses[m].shape)
        stencil = (poses[m - 1], poses[m + 1], poses[m], step)
        run_rows(kinematics_of(robot).joint_derivatives, stencil, robot.geometry, (q1, q2))
        first.append(q1)
        second.append(q2)
    del poses
    jerk = (second[2] - second[0]) / (2.0 * step[:, None])
    return knots[interval] + local, first[1], second[1], jerk


def _group_notes(robot: Robot, group: list[Piece], file: str) -> list[LimitNote]:
    from hexa_check.timing.piece import LimitNote

    path = group[0].path
    assert isinstance(path, SplinePath)
    origin = group[0].start_s - path.offset_s  # programme time of the spline clock's 0 [s]
    clock, qd, qdd, jerk = joint_rates(robot, path)
    lim = robot.motion_limits
    ratios = np.stack([np.abs(qd) / lim.velocity, np.abs(qdd) / lim.acceleration, np.abs(jerk) / lim.jerk])
    # at both ends the acceleration steps from rest's 0 to the spline's within one period
    step_jerk = np.zeros_like(jerk)
    step_jerk[[0, -1]] = np.abs(qdd[[0, -1]]) / robot.period_s
    ratios[2] = np.fmax(ratios[2], step_jerk / lim.jerk)
    tolerance = np.array([1 + VELOCITY_TOL, 1 + RATE_TOL, 1 + RATE_TOL])[:, None, None]
    over = np.nan_to_num(ratios, nan=0.0) > tolerance
    bad = np.asarray(over.any(axis=(0, 2)), dtype=np.bool_)
    out_of_reach = np.asarray(np.isnan(ratios).any(axis=(0, 2)), dtype=np.bool_)
    if not (bad.any() or out_of_reach.any()):
        return []
    steps, lines, files = _knot_rows(group, file)
    knots = path.times
    notes = []
    for a, b in true_runs(out_of_reach):
        legs = np.flatnonzero(np.isnan(ratios[:, a:b]).any(axis=(0, 1)))
        knot = int(np.argmin(np.abs(knots - clock[a])))
        t0, t1 = origin + float(clock[a]), origin + float(clock[b - 1])
        text = (
            f"samples: leg {', '.join(str(leg + 1) for leg in legs)} cannot reach the path between the rows "
            f"from t = {t0:.3f} s to {t1:.3f} s"
        )
        notes.append(
            LimitNote(steps[knot], lines[knot], text, from_s=t0, to_s=t1, file=files[knot], cause="unreachable")
        )
    for a, b in true_runs(bad):
        # named after the most basic quantity over its limit (velocity, then acceleration, then jerk)
        which = int(np.flatnonzero(over[:, a:b].any(axis=(1, 2)))[0])
        window = np.nan_to_num(ratios[which, a:b], nan=0.0)
        row, leg = np.unravel_index(int(np.argmax(window)), window.shape)
        worst = a + int(row)
        knot = int(np.argmin(np.abs(knots - clock[worst])))
        t = origin + float(clock[worst])
        name, per = QUANTITIES[which]
        unit = lim.unit + per
        values = (qd, qdd, jerk)[which]
        limit = (lim.velocity, lim.acceleration, lim.jerk)[which][int(leg)]
        value = float(np.abs(values[worst, leg]))
        if which == 2 and step_jerk[worst, leg] / lim.jerk[leg] >= ratios[2, worst, leg] - 1e-12:
            value = float(step_jerk[worst, leg])
        text = (
            f"samples need leg {leg + 1} at {figure(value * lim.scale)} {unit} {name} "
            f"(limit {figure(limit * lim.scale)} {unit}) at t = {t:.3f} s{_context(float(clock[worst]), knots)}"
        )
        notes.append(
            LimitNote(
                steps[knot],
                lines[knot],
                text,
                from_s=origin + float(clock[a]),
                to_s=origin + float(clock[b - 1]),
                file=files[knot],
            )
        )
    return notes


def _context(clock_s: float, knots: FloatArray) -> str:
    """Why, where the worst point sits in the first or last interval of the spline."""
    if clock_s < knots[1]:
        return " (the robot is at rest before these samples)"
    if clock_s > knots[-2]:
        return " (the robot comes to rest after these samples)"
    return ""
