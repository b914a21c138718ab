"""Reaction time: a stop begins ``r`` samples after the trip sample (ISO 13855, docs/domain.md).

A supervisor sees I at cycle k and can command the stop at cycle k + 1 at the earliest; the
stopping time is reaction plus braking. Meanwhile the programme runs on. So a trip at sample
k is safe only if the path from k to k + r stays clear and the stop started at sample k + r
ends clear. Past the end of the programme the robot is at rest at its last pose: a stop from
there is the last sample's own (zero) stop.

:func:`with_reaction` turns the stops from every sample (what :func:`check_braking` computes)
into the stops *tripped* at every sample, so that the findings, their segments and the latest
safe trip all account for the reaction time. ``r = 0`` returns the stops unchanged.
"""

from __future__ import annotations

from dataclasses import fields, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.result import STOP_CLEAR, STOP_INDEX, STOP_JOINT_LIMIT, STOP_UNREACHABLE, BrakingResult
from hexa_check.kinematics import kernels
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

SHIFT_ROWS = 65_536  #: rows shifted at once in place (bounds the working memory)


def with_reaction(
    braking: BrakingResult,
    samples: SampledTrajectory,
    threshold_m: float,
    reaction_samples: int,
    *,
    consume: bool = False,
) -> BrakingResult:
    """The stops tripped at each sample when each begins ``reaction_samples`` samples later.

    Row k of the result is the stop from sample min(k + r, N - 1), with its lowest I also
    taken over the path samples k .. k + r, its duration counted from the trip (reaction plus
    braking) and its travel measured from the trip pose. A path sample in the reaction window
    that is unreachable, outside the joint limits or below ``threshold_m`` [m] makes the trip
    unsafe with that reason. ``consume``: ``braking`` is not used afterwards, so its per-sample
    arrays are shifted in place rather than copied (a long programme's memory peak).
    """
    n = samples.times.size
    r = int(reaction_samples)
    if r <= 0 or n == 0:
        return braking
    status = samples.index_status
    evaluable = (status == kernels.STATUS_OK) | (status == kernels.STATUS_TRANSLATIONAL)
    path = np.where(evaluable & np.isfinite(samples.index), samples.index, -np.inf)
    path_min, path_at = _forward_min(path, r)
    unreachable = _forward_any(~evaluable, r)
    outside = _forward_any(evaluable & ~samples.limits.within_limits & (status == kernels.STATUS_OK), r)
    stop_min = _ahead(braking.index_min, r)
    path_low = np.where(np.isfinite(path_min), path_min, np.nan)
    with np.errstate(invalid="ignore"):
        path_lower = ~(stop_min <= path_low)  # NaN in either: the path's (unresolved) value
    index_min = np.where(path_lower, path_low, stop_min)
    times = samples.times
    elapsed = _ahead(times, r) - times  # the reaction actually elapsed (less near the end) [s]
    index_min_time = np.where(path_lower, times[path_at] - times, elapsed + _ahead(braking.index_min_time_s, r))
    reason = _ahead(braking.reason, r)
    clear = reason == STOP_CLEAR
    with np.errstate(invalid="ignore"):
        low = ~(path_min >= threshold_m)
    reason[clear & low] = STOP_INDEX
    reason[clear & outside] = STOP_JOINT_LIMIT
    reason[clear & unreachable] = STOP_UNREACHABLE
    known = {"reason", "index_min", "index_min_time_s", "duration_s", "distance_m", "joint_travel_rad", "stop_start"}
    shifted: dict[str, Any] = {}
    for f in fields(braking):
        value = getattr(braking, f.name)
        if f.name not in known and isinstance(value, np.ndarray) and value.shape[:1] == (n,):
            shifted[f.name] = _shift_ahead(value, r) if consume else _ahead(value, r)
    end_poses = shifted["end_poses"]
    return replace(
        braking,
        **shifted,
        reason=reason,
        index_min=index_min,
        index_min_time_s=index_min_time,
        duration_s=elapsed + _ahead(braking.duration_s, r),
        distance_m=_row_norm(end_poses[:, :3], samples.poses[:, :3]),
        joint_travel_rad=_row_max_abs(shifted["end_joints"], samples.joints),
        stop_start=_ahead(np.arange(n, dtype=np.intp) if braking.stop_start is None else braking.stop_start, r),
    )


def _row_norm(a: FloatArray, b: FloatArray) -> FloatArray:
    """Euclidean norm of each row of a - b, (N, k) -> (N,) (column by column: faster than a narrow
    axis-1 reduce, and no (N, k) difference is held)."""
    total = np.zeros(a.shape[0])
    for j in range(a.shape[1]):
        d = a[:, j] - b[:, j]
        total += d * d
    return np.sqrt(total)


def _row_max_abs(a: FloatArray, b: FloatArray) -> FloatArray:
    """max |a[k] - b[k]| per row, (N, k) -> (N,); NaN propagates (fail closed)."""
    out = np.abs(a[:, 0] - b[:, 0])
    for j in range(1, a.shape[1]):
        np.maximum(out, np.abs(a[:, j] - b[:, j]), out=out)
    return out


def _ahead(values: np.ndarray, r: int) -> np.ndarray:
    """Row min(k + r, N - 1) of ``values`` for every k (a copy; the last row repeats at the end)."""
    out = np.empty_like(values)
    n = values.shape[0]
    r = min(r, n - 1)
    out[: n - r] = values[r:]
    out[n - r :] = values[n - 1]
    return out


def _shift_ahead(values: np.ndarray, r: int) -> np.ndarray:
    """``_ahead`` in place: ``values`` itself, row k replaced by row min(k + r, N - 1)."""
    n = values.shape[0]
    r = min(r, n - 1)
    for first in range(0, n - r, SHIFT_ROWS):  # in rising order: a chunk's source is not yet overwritten
        last = min(first + SHIFT_ROWS, n - r)
        values[first:last] = values[first + r : last + r]  # (numpy buffers an overlap within the chunk)
    values[n - r :] = values[n - 1]
    return values


def _forward_min(values: FloatArray, r: int) -> tuple[FloatArray, NDArray[np.intp]]:
    """min(values[k : k + r + 1]) and where it is, per k (the window clipped at the end).

    Doubling (a sparse table): O(N log r) whatever the reaction time.
    """
    n = values.size
    rows = np.arange(n)
    best, at = values.copy(), rows.copy()
    width = 1  # best[k] = min(values[k : k + width])
    target = r + 1
    while width * 2 <= target:
        other = np.minimum(rows + width, n - 1)
        take = best[other] < best
        best, at = np.where(take, best[other], best), np.where(take, at[other], at)
        width *= 2
    if width < target:  # two overlapping windows of ``width`` cover k .. k + r
        other = np.minimum(rows + (target - width), n - 1)
        take = best[other] < best
        best, at = np.where(take, best[other], best), np.where(take, at[other], at)
    return best, at


def _forward_any(flags: NDArray[np.bool_], r: int) -> NDArray[np.bool_]:
    """Whether any of flags[k : k + r + 1] is set, per k."""
    low, _ = _forward_min(np.where(flags, -1.0, 0.0), r)
    return np.asarray(low < 0.0, dtype=np.bool_)
