"""Which stops can possibly matter: a cheap estimate of the lowest index a stop reaches.

The index along a stop runs from I_0 (the trip sample, slope dI/dt there) to I_1 at the
standstill pose (slope 0). Its cubic Hermite interpolant estimates the minimum; a stop is
evaluated in full (Ruckig, direct kinematics at every controller cycle) whenever that estimate
comes within ``SCREEN_MARGIN_M`` + ``SCREEN_RELATIVE`` * |I_0 - I_1| of the stop threshold.
Tests compare the screened findings with evaluating every stop (``--exhaustive``).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

SCREEN_MARGIN_M = 2e-3  #: [m]
SCREEN_RELATIVE = 0.5  #: share of |I_0 - I_1| added to the margin


def hermite_minimum(i0: FloatArray, slope0: FloatArray, i1: FloatArray, duration: FloatArray) -> FloatArray:
    """Minimum over [0, T] of the cubic with values i0, i1 and slopes slope0 [m/s], 0 at the ends."""
    m0 = slope0 * duration
    # h(x) = (2x^3 - 3x^2 + 1) i0 + (x^3 - 2x^2 + x) m0 + (-2x^3 + 3x^2) i1, x in [0, 1]
    qa = 6 * i0 + 3 * m0 - 6 * i1
    qb = -6 * i0 - 4 * m0 + 6 * i1
    qc = m0
    best = np.minimum(i0, i1)
    with np.errstate(invalid="ignore", divide="ignore"):
        disc = np.sqrt(np.maximum(qb * qb - 4 * qa * qc, 0.0))
        linear_root = np.where(qb != 0, -qc / qb, np.nan)
        for sign in (-1.0, 1.0):
            x = np.where(np.abs(qa) > 1e-300, (-qb + sign * disc) / (2 * qa), linear_root)
            inside = (x > 0) & (x < 1)
            h = (2 * x**3 - 3 * x**2 + 1) * i0 + (x**3 - 2 * x**2 + x) * m0 + (-2 * x**3 + 3 * x**2) * i1
            best = np.where(inside & np.isfinite(h), np.minimum(best, h), best)
    return best


def needs_full_stop(estimate: FloatArray, i0: FloatArray, i1: FloatArray, threshold_m: float) -> NDArray[np.bool_]:
    """Stops whose estimated minimum comes near the threshold (or is not finite)."""
    margin = SCREEN_MARGIN_M + SCREEN_RELATIVE * np.abs(i0 - i1)
    with np.errstate(invalid="ignore"):
        near = estimate < threshold_m + margin
    return near | ~np.isfinite(estimate)
