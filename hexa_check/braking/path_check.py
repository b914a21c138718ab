"""The braking check for the ``path`` stop model (hexa_check.braking.path_stop), as a BrakingResult.

Screen and proof in one: a path stop's poses are the programmed path's over the stretch it
covers, so its proven bounds are the path certificate's (hexa_check.certification) over the
controller periods of that stretch. A stop proven clear there is not followed; every other one
(all with ``exhaustive``) is followed every controller period through the path's own poses.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.path_stop import PathStops, path_stops, programme_poses, stop_times, stretch_bounds
from hexa_check.braking.result import (
    FOLLOW_ROWS,
    STOP_CLEAR,
    STOP_INDEX,
    STOP_JOINT_LIMIT,
    STOP_NO_STOP,
    STOP_UNCERTIFIED,
    STOP_UNREACHABLE,
    BrakingResult,
    empty_result,
)
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.policy import stop_threshold
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

END_ROWS = 65_536  #: stop ends whose legs are solved at once (bounds the working memory)


def check_path_braking(samples: SampledTrajectory, exhaustive: bool = False) -> BrakingResult:
    """Path stops from every sample of ``samples``, checked against the stop threshold (+ margin)."""
    from hexa_check.certification import certify_path

    robot = samples.robot
    n = samples.times.size
    out = empty_result("path", n)
    threshold = stop_threshold(robot, samples.trajectory)
    stops = path_stops(samples)
    duration, advance = stops.duration, stops.advance
    refused = ~np.isfinite(duration)
    moving = refused | (duration > 0)
    certificate = certify_path(samples, threshold)
    bound, cone, joint = stretch_bounds(
        samples,
        np.where(refused, np.nan, advance),
        certificate.index_bound,
        certificate.cone_bound,
        certificate.joint_bound,
    )
    with np.errstate(invalid="ignore"):
        proven = (bound >= threshold) & (cone >= 0) & (joint >= 0)
    ends = samples.times + np.where(refused, 0.0, advance)
    out.end_poses[:] = programme_poses(samples, ends)
    end_joints = out.end_joints
    assert end_joints is not None  # (a fresh result holds them)
    for first in range(0, n, END_ROWS):  # the legs of the end poses in chunks: only their joints are kept
        chunk = slice(first, min(first + END_ROWS, n))
        end_joints[chunk] = leg_limits(robot, out.end_poses[chunk]).joints
        out.end_index[chunk] = index_with_status(robot, out.end_poses[chunk])[0]
    out.duration_s[:] = np.where(refused, np.nan, duration)
    out.index_min[:] = np.minimum(samples.index, out.end_index)  # the estimate where not followed
    out.index_bound[:] = bound
    travel = out.joint_travel_rad  # the largest joint travel, joint by joint: no (N, 6) temporaries
    travel[:] = np.abs(end_joints[:, 0] - samples.joints[:, 0])
    for i in range(1, end_joints.shape[1]):
        np.maximum(travel, np.abs(end_joints[:, i] - samples.joints[:, i]), out=travel)
    out.distance_m[:] = np.linalg.norm(out.end_poses[:, :3] - samples.poses[:, :3], axis=1)
    reason = out.reason
    with np.errstate(invalid="ignore"):
        reason[~moving & ~np.isfinite(samples.index)] = STOP_UNREACHABLE
        reason[~moving & np.isfinite(samples.index) & (samples.index < threshold)] = STOP_INDEX
    reason[refused] = STOP_NO_STOP  # no path stop within the braking limits: fail closed
    out.index_min[refused], out.index_bound[refused] = np.nan, -np.inf
    full = moving & ~refused & (exhaustive | ~proven)
    followed = np.flatnonzero(full)
    for part in range(0, followed.size, FOLLOW_ROWS):
        _follow(samples, followed[part : part + FOLLOW_ROWS], stops, threshold, proven, out)
    out.evaluated[:] = full | ~moving
    return out


def _follow(
    samples: SampledTrajectory,
    rows: NDArray[np.intp],
    stops: PathStops,
    threshold: float,
    proven: NDArray[np.bool_],
    out: BrakingResult,
) -> None:
    """Follow the path stops from ``rows`` every controller period (in place into ``out``)."""
    robot = samples.robot
    cycles = [stop_times(float(stops.duration[k]), samples.period_s) for k in rows]
    sizes = np.array([c.size for c in cycles])
    owner = np.repeat(np.arange(rows.size), sizes)
    t = np.concatenate(cycles)
    x, _, _ = stops.positions(rows[owner], t)
    poses = programme_poses(samples, samples.times[rows][owner] + x)
    limits = leg_limits(robot, poses)
    index, status = index_with_status(robot, poses)
    resolved = (status == kernels.STATUS_OK) & np.isfinite(index) & limits.reachable
    value = np.where(resolved, index, -np.inf)
    starts = np.concatenate([[0], np.cumsum(sizes)])
    end_joints = out.end_joints
    assert end_joints is not None  # (a fresh result holds them)
    for j, k in enumerate(rows):
        lo, hi = starts[j], starts[j + 1]
        worst = lo + int(np.argmin(value[lo:hi]))
        out.index_min[k] = index[worst] if resolved[worst] else np.nan
        out.index_min_time_s[k] = t[worst]
        out.end_poses[k], out.end_index[k], end_joints[k] = poses[hi - 1], index[hi - 1], limits.joints[hi - 1]
        if not resolved[lo:hi].all():
            out.reason[k] = STOP_UNREACHABLE
        elif not limits.within_limits[lo:hi].all():
            out.reason[k] = STOP_JOINT_LIMIT
        elif index[lo:hi].min() < threshold:
            out.reason[k] = STOP_INDEX
        elif not proven[k]:
            out.reason[k] = STOP_UNCERTIFIED
        else:
            out.reason[k] = STOP_CLEAR
