"""The certified bound between samples: a proven lower bound of I (and of the joint-limit and
passive-cone margins) over every controller period of the programmed path.

Per period, the pose travels at most the path lengths of hexa_check.timing.envelope; from each
end sample, hexa_check.index.bounds turns them into the largest fall of I, of each cone margin
and of each joint margin; ``period_minimum`` combines the two ends. A period whose ends clear
every criterion but whose proven bound does not is ``uncertified`` (a finding: the samples alone
cannot show it safe). Stops are certified in hexa_check.braking.check.
"""

from __future__ import annotations

import weakref

import numpy as np
from numpy.typing import NDArray

from hexa_check.index.bounds import GENERAL, PROPORTIONAL, pose_constants, pose_period_bounds
from hexa_check.path_certificate import CHUNK_PERIODS, PathCertificate, certificate_of
from hexa_check.sampling import SampledTrajectory
from hexa_check.timing.envelope import period_lengths
from hexa_check.timing.joint import JointPath
from hexa_check.timing.piece import Piece

FloatArray = NDArray[np.float64]


_LAST: list[tuple[weakref.ref[SampledTrajectory], float, PathCertificate]] = []


def certify_path(samples: SampledTrajectory, threshold_m: float) -> PathCertificate:
    """Proven bounds over every period of ``samples`` against ``threshold_m`` [m] (the last
    result is kept: the path stop model and the validation ask for the same one).

    A joint log's samples (``replay``) are bounded under the log's motion assumption instead
    (:func:`hexa_check.log_certificate.certify_log`)."""
    if _LAST and _LAST[0][0]() is samples and _LAST[0][1] == threshold_m:
        return _LAST[0][2]
    if samples.sample_lines is not None:  # a joint log (replay): no programmed path between its rows
        from hexa_check.log_certificate import certify_log

        certificate = certify_log(samples, threshold_m)
    else:
        certificate = _certify_path(samples, threshold_m)
    _LAST[:] = [(weakref.ref(samples), threshold_m, certificate)]
    return certificate


def _certify_path(samples: SampledTrajectory, threshold_m: float) -> PathCertificate:
    robot = samples.robot
    n = samples.times.size
    if n < 2:
        empty = np.empty(0)
        return PathCertificate(empty, empty, empty, np.zeros(n, dtype=np.bool_))
    length_x, length_rot, straight = period_lengths(samples.pieces, samples.times, samples.tool)
    mode = np.where(straight, PROPORTIONAL, GENERAL).astype(np.int8)
    index_bound, cone, joint = np.empty(n - 1), np.empty(n - 1), np.empty(n - 1)
    for lo in range(0, n - 1, CHUNK_PERIODS):  # chunks bound the working memory
        hi = min(lo + CHUNK_PERIODS, n - 1)
        rows = np.arange(lo, hi + 1)
        base = pose_constants(robot, samples.poses[rows], samples.index[rows], samples.limits.take(rows))
        first, second = base.subset(slice(0, hi - lo)), base.subset(slice(1, hi - lo + 1))
        part = slice(lo, hi)
        index_bound[part], cone[part], joint[part] = pose_period_bounds(
            robot, first, second, length_x[part], length_rot[part], mode[part]
        )
    _joint_move_periods(samples, index_bound, cone, joint)
    return certificate_of(samples, threshold_m, index_bound, cone, joint)


def certified_margin(path: PathCertificate, stop_bound: FloatArray, threshold_m: float) -> float | None:
    """Smallest proven I over the path and every stop, minus ``threshold_m`` [m]; None when some
    period or stop has no proven bound."""
    parts = [b for b in (path.index_bound, stop_bound) if b.size]
    if not parts:
        return None
    lowest = min(float(np.min(b)) for b in parts)
    if not np.isfinite(lowest) or any(np.isnan(b).any() for b in parts):
        return None
    return lowest - threshold_m


def is_certified(path: PathCertificate, margin_m: float | None) -> bool:
    """The proven bounds clear every criterion over the whole path and every stop."""
    if margin_m is None or margin_m < 0:
        return False
    return bool(path.cone_bound.size == 0 or ((path.cone_bound >= 0).all() and (path.joint_bound >= 0).all()))


def _joint_move_periods(
    samples: SampledTrajectory, index_bound: FloatArray, cone: FloatArray, joint: FloatArray
) -> None:
    """Periods of joint moves (timing/joint.py), in place: proven from the joint travel, as stops are.

    The joints move on a line, so over a period each joint travels at most |dq_i| times the
    s-length (timing/envelope.py) and its margin lies between the two ends' margins; the index
    and cone bounds come from ``joint_period_bounds`` (PROPORTIONAL). A period that shares its
    time with another step is cut at the step boundaries (``_shared_periods``).
    """
    from hexa_check.index.bounds import joint_period_bounds
    from hexa_check.timing.joint import JointPath

    times, pieces = samples.times, samples.pieces
    n = times.size - 1
    shared: set[int] = set()
    for piece in pieces:
        if not isinstance(piece.path, JointPath) or piece.profile is None:
            continue
        start, end = piece.start_s, piece.start_s + piece.duration_s
        lo = max(int(np.searchsorted(times, start, side="right")) - 1, 0)
        hi = min(int(np.searchsorted(times, end, side="left")), n)
        k = np.arange(lo, hi)
        if k.size == 0:
            continue
        # a period that reaches past the move's ends is cut at the step boundaries below
        inside = (times[k] >= start - 1e-12) & (times[k + 1] <= end + 1e-12)
        shared.update(int(x) for x in k[~inside])
        k = k[inside]
        if k.size == 0:
            continue
        t0 = np.maximum(times[k], start) - start
        t1 = np.minimum(times[k + 1], end) - start
        travel = _joint_travel(piece, t0, t1)
        robot = samples.robot
        b0 = pose_constants(robot, samples.poses[k], samples.index[k], samples.limits.take(k))
        b1 = pose_constants(robot, samples.poses[k + 1], samples.index[k + 1], samples.limits.take(k + 1))
        lowest, cones = joint_period_bounds(robot, b0, b1, travel, travel, PROPORTIONAL)
        index_bound[k] = lowest
        cone[k] = cones
        joint[k] = np.minimum(b0.joint_margin.min(axis=1), b1.joint_margin.min(axis=1))
    if shared:
        _shared_periods(samples, np.array(sorted(shared), dtype=np.intp), index_bound, cone, joint)


def _joint_travel(piece: Piece, t0: FloatArray, t1: FloatArray) -> FloatArray:
    """Per-joint travel bound (M, 6) [rad] of a joint move over its local times [t0, t1] [s]."""
    from hexa_check.timing.envelope import _s_length

    profile, path = piece.profile, piece.path
    assert isinstance(path, JointPath) and profile is not None  # (only joint moves come here)
    return np.asarray(_s_length(profile, t0, t1)[:, None] * np.abs(path.q_end - path.q_start))


def _shared_periods(
    samples: SampledTrajectory, periods: NDArray[np.intp], index_bound: FloatArray, cone: FloatArray, joint: FloatArray
) -> None:
    """Periods that a joint move shares with other steps, in place: each is cut at the step
    boundaries inside it, every part proven on its own step (joint travel on a joint move, the
    pose path lengths of timing/envelope.py elsewhere) from the programmed poses at its ends; the
    period's bound is the lowest part's. Fail closed (-inf) where a part cannot be proven."""
    from hexa_check.braking.path_stop import programme_poses
    from hexa_check.index.bounds import boundary_constants, joint_period_bounds
    from hexa_check.timing.joint import JointPath

    robot, times, pieces = samples.robot, samples.times, samples.pieces
    edges = np.array([p.start_s for p in pieces] + [pieces[-1].start_s + pieces[-1].duration_s])
    for k in periods:
        t_a, t_b = float(times[k]), float(times[k + 1])
        cuts = np.unique(np.concatenate([[t_a, t_b], edges[(edges > t_a + 1e-12) & (edges < t_b - 1e-12)]]))
        poses = programme_poses(samples, cuts)
        poses[0], poses[-1] = samples.poses[k], samples.poses[k + 1]
        base, status = boundary_constants(robot, poses)
        lowest, lowest_cone, lowest_joint = np.inf, np.inf, np.inf
        for j in range(cuts.size - 1):
            u0, u1 = cuts[j], cuts[j + 1]
            middle = (u0 + u1) / 2
            owner = next(p for p in pieces if p.start_s <= middle <= p.start_s + p.duration_s)
            ends = np.array([j, j + 1])
            if status[ends].max() != 0 or not np.isfinite(base.index[ends]).all():
                lowest = lowest_cone = lowest_joint = -np.inf
                break
            b0, b1 = base.subset(ends[:1]), base.subset(ends[1:])
            if isinstance(owner.path, JointPath) and owner.profile is not None:
                travel = _joint_travel(owner, np.array([u0 - owner.start_s]), np.array([u1 - owner.start_s]))
                part, part_cone = joint_period_bounds(robot, b0, b1, travel, travel, PROPORTIONAL)
                part_joint = np.array([min(base.joint_margin[j].min(), base.joint_margin[j + 1].min())])
            else:
                length_x, length_rot, straight = period_lengths(tuple(pieces), np.array([u0, u1]), samples.tool)
                mode = np.where(straight, PROPORTIONAL, GENERAL).astype(np.int8)
                part, part_cone, part_joint = pose_period_bounds(robot, b0, b1, length_x, length_rot, mode)
            lowest = min(lowest, float(part[0]))
            lowest_cone = min(lowest_cone, float(part_cone[0]))
            lowest_joint = min(lowest_joint, float(part_joint[0]))
        index_bound[k], cone[k], joint[k] = lowest, lowest_cone, lowest_joint
