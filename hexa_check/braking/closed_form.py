"""Closed-form time-optimal jerk-limited stop of one axis, vectorised over samples and axes.

From velocity v0 and acceleration a0 to rest (v = 0, a = 0) with |a| <= a_max, |j| <= j_max:
jerk -j_max to a peak deceleration a_p, a plateau at -a_max if a_p would exceed it, then jerk
+j_max back to a = 0 (mirrored when the axis must reverse). For a0 = 0 and v0 >= a_max^2/j_max
this is docs/domain.md's duration v0/a_max + a_max/j_max and distance (v0/2)(v0/a_max + a_max/j_max).
It is the profile Ruckig's velocity interface computes per axis with ``Synchronization.No``
(tests check both agree); the validator uses it to screen samples and Ruckig for the stops
it reports.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from hexa_check.kinematics.jit import FAST, inline
from hexa_check.kinematics.threads import run_rows


@inline
def _phase(x, v, a, j, t, low, high):
    """Advance (x, v, a) by a constant-jerk phase of length t; track the lowest and highest x."""
    # interior turning points: v(tau) = v + a tau + j tau^2 / 2 = 0
    if j != 0.0:
        disc = a * a - 2.0 * j * v
        if disc >= 0.0:
            root = math.sqrt(disc)
            for tau in ((-a - root) / j, (-a + root) / j):
                if 0.0 < tau < t:
                    xt = x + v * tau + 0.5 * a * tau * tau + j * tau**3 / 6.0
                    low, high = min(low, xt), max(high, xt)
    elif a != 0.0:
        tau = -v / a
        if 0.0 < tau < t:
            xt = x + v * tau + 0.5 * a * tau * tau
            low, high = min(low, xt), max(high, xt)
    x_end = x + v * t + 0.5 * a * t * t + j * t**3 / 6.0
    low, high = min(low, x_end), max(high, x_end)
    return x_end, v + a * t + 0.5 * j * t * t, a + j * t, low, high


@njit(cache=True, error_model="numpy", fastmath=FAST)
def _stop_1d(v0, a0, a_max, j_max):
    """(duration [s], displacement [rad], lowest and highest displacement on the way [rad]).

    An acceleration beyond a_max is first brought back to the limit at full jerk (Ruckig's
    brake pre-phase); then jerk towards the peak deceleration, a plateau at a_max if needed,
    and jerk back to a = 0 at v = 0.
    """
    x, v, a, low, high, total_t = 0.0, v0, a0, 0.0, 0.0, 0.0
    if abs(a) > a_max:
        tb = (abs(a) - a_max) / j_max
        x, v, a, low, high = _phase(x, v, a, -j_max if a > 0.0 else j_max, tb, low, high)
        a = a_max if a > 0.0 else -a_max
        total_t = tb
    if v == 0.0 and a == 0.0:
        return total_t, x, low, high
    v_free = v + a * abs(a) / (2.0 * j_max)  # velocity left after jerking a to 0 now
    sign = 1.0 if v_free >= 0.0 else -1.0
    vm, am = sign * v, sign * a  # mirrored: the stop decelerates (negative acceleration)
    peak_sq = j_max * vm + 0.5 * am * am
    if peak_sq <= a_max * a_max:
        a_p = -math.sqrt(max(peak_sq, 0.0))
        t2 = 0.0
    else:
        a_p = -a_max
        t2 = (vm + 0.5 * am * am / j_max - a_max * a_max / j_max) / a_max
    t1 = max((am - a_p) / j_max, 0.0)
    t3 = -a_p / j_max
    for j, t in ((-sign * j_max, t1), (0.0, t2), (sign * j_max, t3)):
        x, v, a, low, high = _phase(x, v, a, j, t, low, high)
    return total_t + t1 + t2 + t3, x, low, high


@njit(cache=True, error_model="numpy", fastmath=FAST, nogil=True)
def stop_kernel(v0, a0, a_max, j_max, out_duration, out_displacement, out_low, out_high):
    """Per-axis stops for N samples: v0, a0 (N, 6); limits (6,); outputs (N, 6)."""
    for n in range(v0.shape[0]):
        for i in range(v0.shape[1]):
            t, x, lo, hi = _stop_1d(v0[n, i], a0[n, i], a_max[i], j_max[i])
            out_duration[n, i] = t
            out_displacement[n, i] = x
            out_low[n, i] = lo
            out_high[n, i] = hi


def independent_stops(
    velocity: NDArray[np.float64],
    acceleration: NDArray[np.float64],
    a_max: NDArray[np.float64],
    j_max: NDArray[np.float64],
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Per-axis stop durations [s], displacements [rad] and the lowest and highest displacement
    reached on the way [rad], each (N, 6), for ``velocity`` [rad/s] and ``acceleration``
    [rad/s^2] (N, 6) under braking limits (6,)."""
    v0 = np.ascontiguousarray(velocity, dtype=np.float64)
    a0 = np.ascontiguousarray(acceleration, dtype=np.float64)
    duration = np.empty_like(v0)
    displacement = np.empty_like(v0)
    low = np.empty_like(v0)
    high = np.empty_like(v0)
    run_rows(
        stop_kernel,
        (v0, a0),
        (np.ascontiguousarray(a_max), np.ascontiguousarray(j_max)),
        (duration, displacement, low, high),
    )
    return duration, displacement, low, high
