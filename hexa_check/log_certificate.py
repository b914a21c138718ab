"""The certified bound between the rows of a joint log (``replay``), under a stated assumption.

A log has no programmed motion between its rows, so the bound rests on an assumption about
it (docs/certified_bounds.md, section 8): **between two logged rows every joint obeys the
robot's motion limits, |qdd_i| <= A_i** (``actuators.motion.acceleration``). Over a period of
length h from row k to row k + 1, with dq_i = q_i(k+1) - q_i(k):

- the joint lies within its chord +- A_i h^2 / 8 (|f - chord| <= A t (h - t) / 2 for |f''| <= A),
  so |q_i(t) - q_i(end)| <= |dq_i| + A_i h^2 / 8 from either end: a joint box, bounded from each
  end alone (SINGLE_ENDED);
- its speed differs from the chord's by at most A_i h / 2 (q_dot(t) - dq/h is the mean of
  q_dot(t) - q_dot(s) over the period, each at most A |t - s|), so its path length from row k
  to a fraction lambda of the period is at most lambda (|dq_i| + A_i h^2 / 2), and from row
  k + 1 (1 - lambda) times the same: path lengths growing with one fraction (PROPORTIONAL).

hexa_check.index.bounds.joint_period_bounds turns each into a proven lower bound of I and of
the passive-cone margins (the better of the two is kept); a joint's limit margin falls at most
A_i h^2 / 8 below the lower of its two ends'. The log itself is checked against the assumption:
a second divided difference 2 q[t_k-1, t_k, t_k+1] equals q_dd somewhere between t_k-1 and
t_k+1, so one above A_i proves the assumption false there (:func:`assumption_breaks`; the
periods around it are not proven and the rows are a ``limits`` finding).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_check.index.bounds import PROPORTIONAL, SINGLE_ENDED, joint_period_bounds, pose_constants
from hexa_check.kinematics import kernels
from hexa_check.path_certificate import CHUNK_PERIODS, PathCertificate, certificate_of
from hexa_check.robot.model import Robot
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

ACCELERATION_TOLERANCE = 1e-3  #: relative: a second difference this far over the limit still counts as within it
GAP_PERIODS = 1.5  #: rows this many controller periods apart (or more) leave cycles out of the log


def assumption_text(robot: Robot) -> str:
    """What a joint log's certificate assumes, in one sentence (terminal, HTML, JSON)."""
    lim = robot.motion_limits
    values = np.unique(np.round(lim.acceleration * lim.scale, 6))
    shown = "/".join(f"{v:g}" for v in values)
    return (
        f"between logged rows each joint accelerates at most at the robot's motion limit "
        f"(|qdd| <= {shown} {lim.unit}/s^2), so it lies within its chord +- A h^2/8 over a row period h; "
        "the log's second differences are checked against it; its jerk is not checked (a third difference of "
        "recorded positions is their noise)"
    )


def second_differences(times: FloatArray, joints: FloatArray) -> FloatArray:
    """2 q[t_k-1, t_k, t_k+1] per interior row, (N, 6) [rad/s^2 or m/s^2]; 0 at the first and last row.

    Each equals q_dd at some time between t_k-1 and t_k+1 (the mean-value theorem for divided
    differences), whatever the motion between the rows.
    """
    out = np.zeros_like(joints)
    if times.size < 3:
        return out
    h = np.diff(times)
    slope = np.diff(joints, axis=0) / h[:, None]
    out[1:-1] = 2.0 * np.diff(slope, axis=0) / (h[:-1] + h[1:])[:, None]
    return out


def assumption_breaks(samples: SampledTrajectory) -> NDArray[np.bool_]:
    """Rows (N,) whose second difference proves some joint above its acceleration limit (fail
    closed: a NaN difference counts as above)."""
    limit = samples.robot.motion_limits.acceleration * (1.0 + ACCELERATION_TOLERANCE)
    with np.errstate(invalid="ignore"):
        over = ~(np.abs(second_differences(samples.times, samples.joints)) <= limit)
    return np.asarray(over.any(axis=1), dtype=np.bool_)


def broken_rows(samples: SampledTrajectory) -> NDArray[np.bool_]:
    """Rows (N,) of every second difference that breaks the assumption (:func:`assumption_breaks`):
    the row and its two neighbours, the three rows the difference is taken over."""
    breaks = assumption_breaks(samples)
    rows = breaks.copy()
    rows[:-1] |= breaks[1:]
    rows[1:] |= breaks[:-1]
    return rows


def row_gaps(samples: SampledTrajectory) -> NDArray[np.intp]:
    """Periods k (rows k, k + 1) at least GAP_PERIODS controller periods long: the controller ran
    cycles there that the log does not hold."""
    period = 1.0 / samples.robot.rate_hz
    return np.flatnonzero(np.diff(samples.times) >= GAP_PERIODS * period * (1.0 - 1e-9)).astype(np.intp)


def _twist_bounds(
    samples: SampledTrajectory, periods: NDArray[np.intp], step: FloatArray, sag: FloatArray, shortest_s: float
) -> tuple[FloatArray, FloatArray]:
    """The direction-aware bound (docs/certified_bounds.md, section 4) over ``periods`` (M,), each
    one window: the platform twist at each end from the chord velocity c = dq / h (and no
    acceleration), the remainder J_0 (q_dot(s) - c) of at most a_i A_i h / 2 per joint. The
    kernel integrates that remainder as a_i j_i s^2 / 2; with j_i = 12 A_i / h_min its integral over
    a window of h (or over a half window, h / 2) is at least the remainder's, which is all the
    bound uses. |q_dot_i(s)| <= |c_i| + A_i h / 2, within the kernel's |c_i| + A_i dt for dt >= h / 2.
    -inf where an end is not resolved."""
    from hexa_check.index.bounds import boundary_states, joint_windows_twist_bounds

    robot = samples.robot
    m = periods.size
    times, joints = samples.times, samples.joints
    h = times[periods + 1] - times[periods]
    chord = (joints[periods + 1] - joints[periods]) / h[:, None]
    ends = np.stack([samples.poses[periods], samples.poses[periods + 1]], axis=1).reshape(-1, 6)
    rates = np.repeat(chord, 2, axis=0)
    base, status, twist = boundary_states(robot, ends, rates, np.zeros_like(rates))
    position = np.stack([np.zeros_like(chord), joints[periods + 1] - joints[periods]], axis=1)
    low = (np.minimum(position[:, 0], position[:, 1]) - sag)[:, None, :]
    high = (np.maximum(position[:, 0], position[:, 1]) + sag)[:, None, :]
    accel = np.broadcast_to(robot.motion_limits.acceleration, (m, 6))
    jerk = 12.0 * robot.motion_limits.acceleration / shortest_s
    lowest, cone = joint_windows_twist_bounds(
        robot, base, twist, rates.reshape(m, 2, 6), position, low, high, h[:, None], accel, jerk
    )
    resolved = (status == kernels.STATUS_OK).reshape(m, 2).all(axis=1)
    return np.where(resolved, lowest, -np.inf), np.where(resolved, cone, -np.inf)


def certify_log(samples: SampledTrajectory, threshold_m: float) -> PathCertificate:
    """Proven bounds over every period of a joint log against ``threshold_m`` [m], under the
    assumption of this module. Periods around a row that breaks the assumption are not proven
    (-inf) and are not marked ``uncertified`` (they are a ``limits`` finding instead)."""
    robot = samples.robot
    n = samples.times.size
    if n < 2:
        empty = np.empty(0)
        return PathCertificate(empty, empty, empty, np.zeros(n, dtype=np.bool_))
    h = np.diff(samples.times)
    accel = robot.motion_limits.acceleration
    step = np.abs(np.diff(samples.joints, axis=0))  # (N-1, 6)
    sag = accel[None, :] * (h * h)[:, None] / 8.0
    box = step + sag
    length = step + 4.0 * sag  # |dq| + A h^2 / 2
    half = step / 2.0 + sag  # the half period next to an end: |q - q_end| <= |dq| / 2 + A h^2 / 8
    index_bound, cone = np.empty(n - 1), np.empty(n - 1)
    for lo in range(0, n - 1, CHUNK_PERIODS):  # chunks bound the working memory
        hi = min(lo + CHUNK_PERIODS, n - 1)
        rows = np.arange(lo, hi + 1)
        base = pose_constants(robot, samples.poses[rows], samples.index[rows], samples.limits.take(rows))
        first, second = base.subset(slice(0, hi - lo)), base.subset(slice(1, hi - lo + 1))
        part = slice(lo, hi)
        by_box = joint_period_bounds(robot, first, second, box[part], box[part], SINGLE_ENDED)
        by_length = joint_period_bounds(robot, first, second, length[part], length[part], PROPORTIONAL)
        # each half of the period from its own end, in the half's box (each end alone: start = end)
        early = joint_period_bounds(robot, first, first, half[part], half[part], SINGLE_ENDED)
        late = joint_period_bounds(robot, second, second, half[part], half[part], SINGLE_ENDED)
        by_halves = np.minimum(early[0], late[0]), np.minimum(early[1], late[1])
        by_twist = _twist_bounds(samples, np.arange(lo, hi), step[part], sag[part], float(h.min()))
        index_bound[part] = np.maximum.reduce([by_box[0], by_length[0], by_halves[0], by_twist[0]])
        cone[part] = np.maximum.reduce([by_box[1], by_length[1], by_halves[1], by_twist[1]])
    margins = samples.limits.joint_margin
    with np.errstate(invalid="ignore"):
        joint = (np.minimum(margins[:-1], margins[1:]) - sag).min(axis=1)
    joint = np.where(np.isnan(joint), -np.inf, joint)
    explained = broken_rows(samples)
    broken = explained[:-1] & explained[1:]  # periods between two of those rows
    index_bound[broken], cone[broken], joint[broken] = -np.inf, -np.inf, -np.inf
    return certificate_of(samples, threshold_m, index_bound, cone, joint, excluded=broken)
