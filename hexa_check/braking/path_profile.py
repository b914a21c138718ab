"""The path parameter's jerk-limited stop profile, shared by the path stop and its refinement.

The path speed sigma (1 at the trip, normalised) brakes to rest under |alpha| <= a and |beta| <= b
(normalised path acceleration and jerk): jerk -b, a plateau, jerk +b (closed_form's phases).
"""

from __future__ import annotations

import math

from numba import njit

from hexa_check.braking.closed_form import _phase
from hexa_check.kinematics.kernels import _FAST


@njit(cache=True, fastmath=_FAST)
def stop_profile(a, b):
    """(t1, t2, t3, peak) of the jerk-limited stop of tau from sigma = 1, alpha = 0 under |alpha| <= a,
    |beta| <= b: jerk -b for t1, plateau -peak for t2, jerk +b for t3 (closed_form._stop_1d)."""
    if 1.0 * b <= a * a:  # the peak stays below a
        peak = math.sqrt(b)
        return peak / b, 0.0, peak / b, peak
    return a / b, 1.0 / a - a / b, a / b, a


@njit(cache=True, fastmath=_FAST)
def advance(t, a, b):
    """Path advance x(t), sigma(t), alpha(t) of the stop at time t (clamped to its end)."""
    t1, t2, t3, _peak = stop_profile(a, b)
    x, v, acc = 0.0, 1.0, 0.0
    left = t
    for j, d in ((-b, t1), (0.0, t2), (b, t3)):
        step = min(d, left)
        if step > 0.0:
            x, v, acc, _, _ = _phase(x, v, acc, j, step, 0.0, 0.0)
        left -= step
        if left <= 0.0:
            break
    return x, max(v, 0.0), acc
