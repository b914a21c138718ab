"""Closed-form time-optimal jerk-limited stop of one axis, vectorised over samples and axes.

From velocity v0 and acceleration a0 to rest (v = 0, a = 0) with |a| <= a_max, |j| <= j_max:
jerk -j_max to a peak deceleration a_p, a plateau at -a_max if a_p would exceed it, then jerk
+j_max back to a = 0 (mirrored when the axis must reverse). For a0 = 0 and v0 >= a_max^2/j_max
this is DOMAIN.md's duration v0/a_max + a_max/j_max and distance (v0/2)(v0/a_max + a_max/j_max).
It is the profile Ruckig's velocity interface computes per axis with ``Synchronization.No``
(tests check both agree); the validator uses it to screen samples and Ruckig for the stops
it reports.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from hexa_check.kinematics.kernels import _FAST


@njit(cache=True, error_model="numpy", fastmath=_FAST)
def _stop_1d(v0, a0, a_max, j_max):  # type: ignore[no-untyped-def]
    """(duration [s], displacement [rad], peak |displacement| on the way [rad]) of one axis."""
    if v0 == 0.0 and a0 == 0.0:
        return 0.0, 0.0, 0.0
    v_free = v0 + a0 * abs(a0) / (2.0 * j_max)  # velocity left after jerking a to 0 now
    sign = 1.0 if v_free >= 0.0 else -1.0
    v, a = sign * v0, sign * a0
    peak_sq = j_max * v + 0.5 * a * a
    if peak_sq <= a_max * a_max:
        a_p = -math.sqrt(max(peak_sq, 0.0))
        t2 = 0.0
    else:
        a_p = -a_max
        t2 = (v + 0.5 * a * a / j_max - a_max * a_max / j_max) / a_max
    t1 = (a - a_p) / j_max
    t3 = -a_p / j_max
    x1 = v * t1 + 0.5 * a * t1 * t1 - j_max * t1 ** 3 / 6.0
    v1 = v + a * t1 - 0.5 * j_max * t1 * t1
    x2 = v1 * t2 + 0.5 * a_p * t2 * t2
    v2 = v1 + a_p * t2
    x3 = v2 * t3 + 0.5 * a_p * t3 * t3 + j_max * t3 ** 3 / 6.0
    total = x1 + x2 + x3
    # an axis that must reverse (v0 and v_free of opposite signs) first runs on past its start
    # position's velocity zero: the farthest point lies where v crosses 0 in phase 1
    extreme = total
    if v0 != 0.0 and (v0 > 0.0) != (sign > 0.0):
        # in the mirrored frame v starts negative and rises; v(t) = v + a t - j t^2 / 2 = 0
        disc = a * a + 2.0 * j_max * v
        if disc >= 0.0:
            tz = (a - math.sqrt(disc)) / j_max
            if 0.0 <= tz <= t1:
                xz = v * tz + 0.5 * a * tz * tz - j_max * tz ** 3 / 6.0
                if abs(xz) > abs(total):
                    extreme = xz
    return t1 + t2 + t3, sign * total, sign * extreme


@njit(cache=True, error_model="numpy", fastmath=_FAST)
def stop_kernel(v0, a0, a_max, j_max, out_duration, out_displacement, out_extreme):  # type: ignore[no-untyped-def]
    """Per-axis stops for N samples: v0, a0 (N, 6); limits (6,); outputs (N, 6)."""
    for n in range(v0.shape[0]):
        for i in range(v0.shape[1]):
            t, x, e = _stop_1d(v0[n, i], a0[n, i], a_max[i], j_max[i])
            out_duration[n, i] = t
            out_displacement[n, i] = x
            out_extreme[n, i] = e


def independent_stops(
    velocity: NDArray[np.float64], acceleration: NDArray[np.float64], a_max: NDArray[np.float64], j_max: NDArray[np.float64]
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Per-axis stop durations [s], displacements [rad] and extreme excursions [rad], each (N, 6).

    ``velocity`` [rad/s] and ``acceleration`` [rad/s^2] shape (N, 6); braking limits (6,).
    """
    v0 = np.ascontiguousarray(velocity, dtype=np.float64)
    a0 = np.ascontiguousarray(acceleration, dtype=np.float64)
    duration = np.empty_like(v0)
    displacement = np.empty_like(v0)
    extreme = np.empty_like(v0)
    stop_kernel(v0, a0, np.ascontiguousarray(a_max), np.ascontiguousarray(j_max), duration, displacement, extreme)
    return duration, displacement, extreme
