"""The braking check: a stop started at every sample must end clear (DOMAIN.md, "Braking").

For each sample, the stop from the actuators' state there (velocity interface to rest, the
robot's braking limits) is unsafe when any pose of it has I below the stop threshold, leaves
reach or leaves the joint limits. Stops are found for all samples at once (closed form for
the ``independent`` model, Ruckig per sample for ``phase``); those the screen cannot clear are
computed with Ruckig and followed through direct kinematics at every controller cycle.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.braking.screen import hermite_minimum, needs_full_stop
from hexa_check.errors import SolverError
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_OK, direct_sequences
from hexa_check.kinematics.inverse import leg_limits, passive_joints_inside
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

END_TOLERANCE_M = 1e-10  #: leg-length residual of the standstill poses [m]
CHUNK_SAMPLES = 65_536  #: samples checked at once (bounds the working memory)
FOLLOW_ROWS = 2_048  #: stops followed cycle by cycle at once

STOP_CLEAR = 0
STOP_INDEX = 1  #: the index falls below the stop threshold during the stop
STOP_JOINT_LIMIT = 2  #: a joint leaves its range (or a passive joint its cone) during the stop
STOP_UNREACHABLE = 3  #: direct kinematics fails or jumps branch during the stop

STOP_REASON_TEXT = {
    STOP_CLEAR: "clear",
    STOP_INDEX: "index below the stop threshold during the stop",
    STOP_JOINT_LIMIT: "a joint leaves its limits during the stop",
    STOP_UNREACHABLE: "the platform pose during the stop cannot be resolved",
}


@dataclass(frozen=True)
class BrakingResult:
    """A stop from every sample. Arrays have one row per sample of the sampled trajectory."""

    model: str  #: "independent" or "phase"
    duration_s: FloatArray  #: (N,) stop duration [s]
    end_joints: FloatArray  #: (N, 6) [rad] at standstill
    end_poses: FloatArray  #: (N, 6) [m, rad] at standstill
    end_index: FloatArray  #: (N,) [m], I at ``end_poses``
    index_min: FloatArray  #: (N,) lowest I during the stop [m]: exact where ``evaluated``
    index_min_time_s: FloatArray  #: (N,) time into the stop of that minimum [s] (evaluated rows)
    evaluated: NDArray[np.bool_]  #: (N,) the stop was followed cycle by cycle
    reason: NDArray[np.int8]  #: (N,) STOP_* per sample
    distance_m: FloatArray  #: (N,) straight-line platform travel from trip to standstill [m]
    joint_travel_rad: FloatArray  #: (N,) largest joint travel during the stop [rad]

    @property
    def safe(self) -> NDArray[np.bool_]:
        """Samples from which a stop stays clear, (N,)."""
        return self.reason == STOP_CLEAR


def check_braking(samples: SampledTrajectory, model: str = "independent", exhaustive: bool = False) -> BrakingResult:
    """Stops from every sample of ``samples`` under the robot's braking limits.

    Samples are checked in chunks of ``CHUNK_SAMPLES`` (the stops of different samples are
    independent), so the working memory stays bounded however long the programme is.
    """
    n = samples.times.size
    out = _empty_result(model, n)
    slope = np.gradient(samples.index, samples.times) if n > 1 else np.zeros(n)
    stopper = RuckigStopper(samples.robot.braking_limits, model)
    for first in range(0, n, CHUNK_SAMPLES):
        _check_chunk(samples, stopper, exhaustive, slope, out, slice(first, min(first + CHUNK_SAMPLES, n)))
    return out


def _empty_result(model: str, n: int) -> BrakingResult:
    """A result with its (N,) and (N, 6) arrays allocated, to be filled chunk by chunk."""
    return BrakingResult(
        model=model,
        duration_s=np.empty(n),
        end_joints=np.empty((n, 6)),
        end_poses=np.empty((n, 6)),
        end_index=np.empty(n),
        index_min=np.empty(n),
        index_min_time_s=np.zeros(n),
        evaluated=np.empty(n, dtype=np.bool_),
        reason=np.full(n, STOP_CLEAR, dtype=np.int8),
        distance_m=np.empty(n),
        joint_travel_rad=np.empty(n),
    )


def _check_chunk(
    samples: SampledTrajectory,
    stopper: RuckigStopper,
    exhaustive: bool,
    slope: FloatArray,
    out: BrakingResult,
    rows: slice,
) -> None:
    """The stops from the samples ``rows``, written into ``out`` (in place)."""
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
    del lowest, highest
    # views into ``out`` (written in place, also by _follow_stops below); a sample at rest
    # stops where it is: its standstill pose and index are its own
    end_poses, end_index, estimate = out.end_poses[rows], out.end_index[rows], out.index_min[rows]
    end_poses[:], end_index[:], estimate[:] = poses, index, index
    out.end_joints[rows] = end_joints
    screened_ok = np.ones(moving.size, dtype=np.bool_)  # read for moving samples only
    mv = np.flatnonzero(moving)
    if mv.size:
        # standstill poses: direct kinematics along the sequence of stop ends (warm-started,
        # one sequence per run of moving samples within a step), from the trip sample's pose
        step = samples.step_of_sample[rows][mv]
        restart = np.ones(mv.size, dtype=np.bool_)
        restart[1:] = (step[1:] != step[:-1]) | (np.diff(mv) != 1)
        ends = direct_sequences(robot, end_joints[mv], poses[mv], restart, tol_m=END_TOLERANCE_M, jump_m=0.05)
        moving_index, moving_status = index_with_status(robot, ends.poses)
        passive_ok = passive_joints_inside(robot, ends.poses)  # active joints: the excursion above
        end_poses[mv], end_index[mv] = ends.poses, moving_index
        screened_ok[mv] = (
            (ends.status == DK_OK) & (moving_status == kernels.STATUS_OK) & passive_ok & excursion_ok[mv]
        )
        estimate[mv] = hermite_minimum(index[mv], slope[rows][mv], moving_index, duration[mv])
    threshold = robot.stop_threshold_m + (samples.trajectory.margin_m or 0.0)
    full = moving & (exhaustive | needs_full_stop(estimate, index, end_index, threshold) | ~screened_ok)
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
        )
    out.duration_s[rows] = np.where(moving, duration, 0.0)
    out.evaluated[rows] = full | ~moving
    out.distance_m[rows] = np.linalg.norm(out.end_poses[rows, :3] - poses[:, :3], axis=1)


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
) -> None:
    """Compute the stops at ``rows`` with Ruckig and follow each cycle by cycle (in place)."""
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
    if failed:
        rows = np.array([k for k in rows if k not in set(failed)], dtype=np.intp)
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
    inside = leg_limits(robot, solution.poses).within_limits
    resolved = (solution.status == DK_OK) & (status == kernels.STATUS_OK)
    value = np.where(resolved, index, -np.inf)
    starts = np.concatenate([[0], np.cumsum(sizes)])
    for j, k in enumerate(rows):
        a, b = starts[j], starts[j + 1]
        worst = a + int(np.argmin(value[a:b]))
        index_min[k] = index[worst] if resolved[worst] else np.nan
        index_min_time[k] = times[worst]
        end_poses[k] = solution.poses[b - 1]
        end_index[k] = index[b - 1]
        if not resolved[a:b].all():
            reason[k] = STOP_UNREACHABLE
        elif not inside[a:b].all():
            reason[k] = STOP_JOINT_LIMIT
        elif index[a:b].min() < threshold:
            reason[k] = STOP_INDEX
        else:
            reason[k] = STOP_CLEAR
