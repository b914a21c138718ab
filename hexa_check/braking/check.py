"""The braking check: a stop started at every sample must end clear (docs/domain.md, "Braking").

For each sample, the stop from the actuators' state there (velocity interface to rest, the
robot's braking limits) is unsafe when any pose of it has I below the stop threshold, leaves
reach or leaves the joint limits. Stops are found for all samples at once (closed form for
the ``independent`` model, Ruckig per sample for ``phase``).

The screen is sound: a stop is skipped (not followed) only where every criterion is proven
clear over the whole stop, from the exact per-axis joint excursion and the certified bounds of
hexa_check.index.bounds (how far I, the cone angles and the platform can move for that joint
box). Every other stop is computed with Ruckig and followed through direct kinematics at every
controller cycle, with a proven bound between cycles; the Hermite estimate of the screen only
sends more stops to be followed. A followed stop's proven bound is the better of its cycle bound
and the whole-stop bound, so ``--exhaustive`` gives the same reasons by construction.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.result import (  # re-exported: the stop reasons and the result live there
    FOLLOW_ROWS,
    STOP_CLEAR,
    STOP_INDEX,
    STOP_JOINT_LIMIT,
    STOP_UNCERTIFIED,
    STOP_UNREACHABLE,
    BrakingResult,
    empty_result,
)
from hexa_check.braking.ruckig_stop import RuckigStopper, StopPath
from hexa_check.braking.screen import hermite_minimum, needs_full_stop
from hexa_check.braking.window_tree import WindowProof, window_tree_proof
from hexa_check.errors import SolverError
from hexa_check.index.bounds import (
    PROPORTIONAL,
    SINGLE_ENDED,
    joint_period_bounds,
    pose_constants,
)
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_OK, direct_sequences
from hexa_check.kinematics.inverse import LegLimits, leg_limits, passive_joints_inside
from hexa_check.kinematics.threads import map_concurrent
from hexa_check.policy import stop_threshold
from hexa_check.robot.model import Robot
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

END_TOLERANCE_M = 1e-10  #: leg-length residual of the standstill poses [m]
CHUNK_SAMPLES = 32_768  #: samples checked at once (bounds the working memory) ...
CHUNKS_AT_ONCE = 2  #: ... by each of this many threads
MARGIN_GUARD = 0.5  #: a stop's windows are refined until its margin is this share of its ends' (at most of the
#: programme's lowest sampled margin) or to the depth limit


def check_braking(
    samples: SampledTrajectory, model: str = "independent", exhaustive: bool = False, *, _certify: bool = True
) -> BrakingResult:
    """Stops from every sample of ``samples`` under the robot's braking limits.

    Samples are checked in chunks of ``CHUNK_SAMPLES`` (the stops of different samples are
    independent), so the working memory stays bounded however long the programme is;
    ``CHUNKS_AT_ONCE`` chunks run on threads of their own (one chunk's Python overlaps the
    other's compiled kernels; the results do not depend on it).
    ``_certify=False`` is internal, for the benchmark only: 0.1.0's unsound screen (a stop the
    Hermite estimate clears is checked at its standstill only), to measure what the proof costs.
    """
    if model == "path":  # a controlled stop along the programmed path
        from hexa_check.braking.path_check import check_path_braking

        return check_path_braking(samples, exhaustive)
    n = samples.times.size
    out = empty_result(model, n)
    slope = np.gradient(samples.index, samples.times) if n > 1 else np.zeros(n)
    finite = samples.index[np.isfinite(samples.index)]
    lowest = float(finite.min()) if finite.size else np.inf  # the programme's, for every chunk's guard

    def check(rows: slice) -> None:  # (a Ruckig instance per chunk: chunks may run on threads of their own)
        stopper = RuckigStopper(samples.robot.braking_limits, model)
        _check_chunk(samples, stopper, exhaustive, slope, out, rows, lowest, _certify)

    # chunks write disjoint rows of ``out``; two at once overlap one's Python with the other's kernels
    chunks = [slice(first, min(first + CHUNK_SAMPLES, n)) for first in range(0, n, CHUNK_SAMPLES)]
    map_concurrent(check, chunks, at_once=CHUNKS_AT_ONCE)
    return out


def _check_chunk(
    samples: SampledTrajectory,
    stopper: RuckigStopper,
    exhaustive: bool,
    slope: FloatArray,
    out: BrakingResult,
    rows: slice,
    lowest_sampled: float,
    certify: bool = True,
) -> None:
    """The stops from the samples ``rows``, written into ``out`` (in place); ``lowest_sampled``:
    the programme's lowest finite sampled I [m] (inf: none), which caps the proofs' guard."""
    robot = samples.robot
    lim = robot.braking_limits
    q, qd, qdd = samples.joints[rows], samples.joint_velocity[rows], samples.joint_acceleration[rows]
    poses, index = samples.poses[rows], samples.index[rows]
    if stopper.model == "independent":
        axis_duration, displacement, low, high = independent_stops(qd, qdd, lim.acceleration, lim.jerk)
        duration = axis_duration.max(axis=1)
        end_joints = q + displacement
        lowest, highest = q + low, q + high
        del axis_duration, displacement, low, high
    else:
        duration, end_joints, lowest, highest = _ruckig_ends(stopper, q, qd, qdd)
    out.joint_travel_rad[rows] = np.abs(end_joints - q).max(axis=1)
    moving = np.asarray((np.abs(qd) > 0).any(axis=1) | (np.abs(qdd) > 0).any(axis=1), dtype=np.bool_)
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    with np.errstate(invalid="ignore"):
        excursion_ok = np.asarray(((lowest >= lo) & (highest <= hi)).all(axis=1), dtype=np.bool_)
        box = np.maximum(q - lowest, highest - q)  # joint travel bound over the whole stop [rad]
    del lowest, highest
    # views into ``out`` (written in place, also by _follow_stops below); a sample at rest
    # stops where it is: its standstill pose and index are its own
    end_poses, end_index, estimate = out.end_poses[rows], out.end_index[rows], out.index_min[rows]
    end_poses[:], end_index[:], estimate[:] = poses, index, index
    assert out.end_joints is not None  # (a fresh result holds them)
    out.end_joints[rows] = end_joints
    screened_ok = np.ones(moving.size, dtype=np.bool_)  # read for moving samples only
    bound, cones_proven = out.index_bound[rows], np.zeros(moving.size, dtype=np.bool_)
    bound[:] = index  # a sample at rest stays where it is
    mv = np.flatnonzero(moving)
    threshold = stop_threshold(robot, samples.trajectory)
    proof = None  # the independent model's window proof: it solves each stop's standstill too
    if certify and mv.size and stopper.model == "independent":
        proof = _window_proof(samples, rows, mv, duration[mv], threshold, lowest_sampled)
    if mv.size:
        stand_poses, moving_index, resolved = _standstills(samples, rows, mv, end_joints[mv], proof)
        passive_ok = passive_joints_inside(robot, stand_poses)  # active joints: the excursion above
        end_poses[mv], end_index[mv] = stand_poses, moving_index
        screened_ok[mv] = resolved & passive_ok & excursion_ok[mv]
        estimate[mv] = hermite_minimum(index[mv], slope[rows][mv], moving_index, duration[mv])
    if not certify:  # the benchmark's reference only (0.1.0): standstill checks, no proof
        bound[mv], cones_proven[mv] = np.inf, True
    elif proof is not None:
        bound[mv], cones_proven[mv] = proof.bound, proof.cones
    elif mv.size:
        bound[mv], cones_proven[mv] = _stop_proof(samples, rows, mv, box[mv])
    with np.errstate(invalid="ignore"):
        proven = screened_ok & (bound >= threshold) & cones_proven
    # the Hermite estimate is no proof: it can only send more stops to be followed
    full = moving & (exhaustive | needs_full_stop(estimate, index, end_index, threshold) | ~proven)
    reason = out.reason[rows]
    reason[~moving & ~np.isfinite(index)] = STOP_UNREACHABLE
    reason[~moving & np.isfinite(index) & (index < threshold)] = STOP_INDEX
    followed = np.flatnonzero(full)
    for part in range(0, followed.size, FOLLOW_ROWS):
        _follow_stops(
            samples,
            stopper,
            followed[part : part + FOLLOW_ROWS] + rows.start,
            threshold,
            out.index_min,
            out.index_min_time_s,
            out.reason,
            out.end_poses,
            out.end_index,
            out.index_bound,
            cones_proven[followed[part : part + FOLLOW_ROWS]],
            excursion_ok[followed[part : part + FOLLOW_ROWS]],
        )
    out.duration_s[rows] = np.where(moving, duration, 0.0)
    out.evaluated[rows] = full | ~moving
    out.distance_m[rows] = np.linalg.norm(out.end_poses[rows, :3] - poses[:, :3], axis=1)


def _stop_proof(
    samples: SampledTrajectory, rows: slice, mv: NDArray[np.intp], box: FloatArray
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Proven lower bound of I [m] over each whole stop from the samples ``rows`` at ``mv``, and
    whether every passive cone is proven clear over it, from the joint box (N, 6) [rad]."""
    robot = samples.robot
    picked = np.arange(rows.start, rows.stop)[mv]
    base = pose_constants(robot, samples.poses[picked], samples.index[picked], _rows_of(samples.limits, picked))
    lower, cone = joint_period_bounds(robot, base, base, box, box, SINGLE_ENDED)
    return lower, np.asarray(cone >= 0, dtype=np.bool_)


def _window_proof(
    samples: SampledTrajectory,
    rows: slice,
    mv: NDArray[np.intp],
    duration: FloatArray,
    threshold: float,
    lowest_sampled: float,
) -> WindowProof:
    """Proven lower bound of I [m] over each whole independent-model stop, whether every passive
    cone is proven clear, window by window (hexa_check.braking.window_tree), and each stop's
    standstill pose.

    A window is split until its bound reaches the threshold plus ``MARGIN_GUARD`` of the smaller
    of the ends' margin and the programme's lowest sampled margin (and its cone margin is proven)
    or it is one of 2 ** DEPTH windows of its stop.
    """
    picked = np.arange(rows.start, rows.stop)[mv]
    trip_index = samples.index[picked]
    # proven, and not needlessly far below the stop's own ends (the reported margin is the lowest
    # proven bound: a coarse proof just above the threshold would understate it). Only the lowest
    # matters for the report, so no stop is refined beyond the programme's lowest sampled I: the
    # reported margin stays at least MARGIN_GUARD of the lowest ends' margin, as with each stop's
    # own ends. A stop whose ends fail is followed, its proof refined to the depth limit for the
    # reported bound.
    lowest = max(lowest_sampled, threshold)

    def wanted_bound(stops: NDArray[np.intp], end_index: FloatArray) -> FloatArray:
        ends = np.minimum(trip_index[stops], end_index)
        with np.errstate(invalid="ignore"):
            guarded = threshold + MARGIN_GUARD * (np.minimum(ends, lowest) - threshold)
            return np.asarray(np.where(ends >= threshold, guarded, np.inf), dtype=np.float64)

    return window_tree_proof(samples, picked, duration, wanted_bound)


def _standstills(
    samples: SampledTrajectory,
    rows: slice,
    mv: NDArray[np.intp],
    end_joints: FloatArray,
    proof: WindowProof | None,
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """The standstill poses (M, 6), their I [m] and whether direct kinematics and I resolved
    there, of the moving stops ``mv`` of ``rows`` (joints ``end_joints`` (M, 6) [rad]).

    From the window proof where it solved them (its last boundary of each stop); the others by
    direct kinematics along the sequence of stop ends (warm-started, one sequence per run of
    moving samples within a step), from the trip sample's pose.
    """
    robot = samples.robot
    stand_poses, stand_index = np.full((mv.size, 6), np.nan), np.full(mv.size, np.nan)
    resolved = np.zeros(mv.size, dtype=np.bool_)
    todo = np.arange(mv.size)
    if proof is not None:
        known = proof.end_known
        stand_poses[known], stand_index[known], resolved[known] = (
            proof.end_pose[known], proof.end_index[known], proof.end_ok[known],
        )  # fmt: skip
        todo = np.flatnonzero(~known)
    if todo.size:
        at = mv[todo]
        step = samples.step_of_sample[rows][at]
        restart = np.ones(at.size, dtype=np.bool_)
        restart[1:] = (step[1:] != step[:-1]) | (np.diff(at) != 1)
        ends = direct_sequences(
            robot, end_joints[todo], samples.poses[rows][at], restart, tol_m=END_TOLERANCE_M, jump_m=0.05
        )
        index_there, status = index_with_status(robot, ends.poses)
        stand_poses[todo], stand_index[todo] = ends.poses, index_there
        resolved[todo] = (ends.status == DK_OK) & (status == kernels.STATUS_OK)
    return stand_poses, stand_index, resolved


def _rows_of(limits: LegLimits | None, take: NDArray[np.intp]) -> LegLimits:
    """The LegLimits rows ``take``."""
    assert limits is not None  # (sampling computes them)
    return LegLimits(*(getattr(limits, f)[take] for f in limits.__dataclass_fields__))


def _ruckig_ends(
    stopper: RuckigStopper, q: FloatArray, qd: FloatArray, qdd: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """Stop durations, end joints and the lowest / highest joint positions, from Ruckig per sample.

    A stop Ruckig cannot compute gets NaN (the sample is then followed and fails closed).
    """
    n = q.shape[0]
    duration = np.zeros(n)
    end, lowest, highest = q.copy(), q.copy(), q.copy()
    for k in np.flatnonzero((np.abs(qd) > 0).any(axis=1) | (np.abs(qdd) > 0).any(axis=1)):
        try:
            traj = stopper.calculate(q[k], qd[k], qdd[k])
        except SolverError:
            duration[k], end[k], lowest[k], highest[k] = np.nan, np.nan, np.nan, np.nan
            continue
        duration[k] = traj.duration
        end[k] = traj.at_time(traj.duration)[0]
        lowest[k] = [e.min for e in traj.position_extrema]
        highest[k] = [e.max for e in traj.position_extrema]
    return duration, end, lowest, highest


def _follow_stops(
    samples: SampledTrajectory,
    stopper: RuckigStopper,
    rows: NDArray[np.intp],
    threshold: float,
    index_min: FloatArray,
    index_min_time: FloatArray,
    reason: NDArray[np.int8],
    end_poses: FloatArray,
    end_index: FloatArray,
    index_bound: FloatArray,
    cones_proven: NDArray[np.bool_],
    excursion_ok: NDArray[np.bool_],
) -> None:
    """Compute the stops at ``rows`` with Ruckig and follow each cycle by cycle (in place).

    ``index_bound`` holds each stop's whole-stop proven bound on entry and its best proven bound
    on return; ``cones_proven`` and ``excursion_ok`` (one per row) are the whole-stop proofs.
    """
    robot = samples.robot
    period = samples.period_s
    paths, failed = [], []
    for k in rows:
        try:
            paths.append(
                stopper.stop(samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k], period)
            )
        except SolverError:  # no stop computed: fail closed
            failed.append(k)
    for k in failed:
        reason[k] = STOP_UNREACHABLE
        index_min[k] = np.nan
        index_bound[k] = -np.inf
    if failed:
        keep = np.array([k not in set(failed) for k in rows], dtype=np.bool_)
        rows, cones_proven, excursion_ok = rows[keep], cones_proven[keep], excursion_ok[keep]
    if rows.size == 0:
        return
    sizes = np.array([p.times.size for p in paths])
    joints = np.concatenate([p.joints for p in paths])
    times = np.concatenate([p.times for p in paths])
    owner = np.repeat(np.arange(rows.size), sizes)
    restart = np.zeros(joints.shape[0], dtype=np.bool_)
    restart[np.concatenate([[0], np.cumsum(sizes)[:-1]])] = True
    guesses = samples.poses[rows][owner]
    solution = direct_sequences(robot, joints, guesses, restart, jump_m=0.05)
    index, status = index_with_status(robot, solution.poses)
    limits = leg_limits(robot, solution.poses)
    inside = limits.within_limits
    resolved = (solution.status == DK_OK) & (status == kernels.STATUS_OK)
    value = np.where(resolved, index, -np.inf)
    starts = np.concatenate([[0], np.cumsum(sizes)])
    cycle_index, cycle_cones = _cycle_bounds(robot, paths, solution.poses, index, limits, starts)
    for j, k in enumerate(rows):
        a, b = starts[j], starts[j + 1]
        worst = a + int(np.argmin(value[a:b]))
        index_min[k] = index[worst] if resolved[worst] else np.nan
        index_min_time[k] = times[worst]
        end_poses[k] = solution.poses[b - 1]
        end_index[k] = index[b - 1]
        index_bound[k] = max(index_bound[k], cycle_index[j])
        if not resolved[a:b].all():
            reason[k] = STOP_UNREACHABLE
        elif not (inside[a:b].all() and excursion_ok[j]):
            reason[k] = STOP_JOINT_LIMIT
        elif index[a:b].min() < threshold:
            reason[k] = STOP_INDEX
        elif not (index_bound[k] >= threshold and (cones_proven[j] or cycle_cones[j])):
            reason[k] = STOP_UNCERTIFIED
        else:
            reason[k] = STOP_CLEAR


def _cycle_bounds(
    robot: Robot,
    paths: list[StopPath],
    poses: FloatArray,
    index: FloatArray,
    limits: LegLimits,
    starts: NDArray[np.intp],
) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Per followed stop: the proven lower bound of I [m] over all its cycles and between them,
    and whether every passive-cone margin is proven >= 0 there.

    Between cycles j and j+1 (h apart) each joint travels at most h (|v_j| + |v_j+1| + A h) / 2,
    A the stop's largest |acceleration| of that axis (exact over its constant-jerk phases).
    """
    base = pose_constants(robot, poses, index, limits)
    travel = np.zeros((poses.shape[0], 6))
    for j, p in enumerate(paths):
        if p.velocities is None or p.acceleration_bound is None or p.times.size < 2:
            travel[starts[j] : starts[j + 1]] = np.inf if p.times.size >= 2 else 0.0
            continue
        h = np.diff(p.times)[:, None]
        speed = np.abs(p.velocities)
        travel[starts[j] : starts[j + 1] - 1] = h * (speed[:-1] + speed[1:] + p.acceleration_bound * h) / 2
    last = starts[1:] - 1  # a stop's last row ends it: no period after it
    head = np.ones(poses.shape[0], dtype=np.bool_)
    head[last] = False
    first_rows = np.flatnonzero(head)
    b0, b1 = base.subset(first_rows), base.subset(first_rows + 1)
    # travel bounds grow with the time into the cycle: proportional
    period_index, period_cones = joint_period_bounds(
        robot, b0, b1, travel[first_rows], travel[first_rows], PROPORTIONAL
    )
    per_row_index = np.where(np.isfinite(index), index, -np.inf)
    per_row_cones = np.full(poses.shape[0], np.inf)
    per_row_index[first_rows] = np.minimum(per_row_index[first_rows], period_index)
    per_row_cones[first_rows] = period_cones
    stop_index = np.minimum.reduceat(per_row_index, starts[:-1])
    stop_cones = np.minimum.reduceat(per_row_cones, starts[:-1])
    return np.where(np.isnan(stop_index), -np.inf, stop_index), np.asarray(stop_cones >= 0, dtype=np.bool_)
