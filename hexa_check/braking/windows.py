"""A stop cut into K windows: joint states at the window boundaries and each window's exact
per-axis joint excursion, for the independent (per-axis, closed-form) stop model.

The screen proves a stop clear window by window (hexa_check.braking.check): the platform
poses at the K + 1 boundaries come from direct kinematics, and the bounds of
hexa_check.index.bounds cover each window's joint box from both of its ends. Each axis runs the
profile of hexa_check.braking.closed_form (brake pre-phase, jerk, plateau, jerk), then rests.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit
from numpy.typing import NDArray

from hexa_check.braking.closed_form import _phase
from hexa_check.kinematics.kernels import _FAST, _inline
from hexa_check.kinematics.threads import run_rows

FloatArray = NDArray[np.float64]


@_inline
def _phases(v0, a0, a_max, j_max):
    """The four constant-jerk phases (jerk, duration) of closed_form._stop_1d, in order."""
    x, v, a = 0.0, v0, a0
    jb, tb = 0.0, 0.0
    if abs(a) > a_max:
        tb = (abs(a) - a_max) / j_max
        jb = -j_max if a > 0.0 else j_max
        x, v, a, _, _ = _phase(x, v, a, jb, tb, 0.0, 0.0)
        a = a_max if a > 0.0 else -a_max
    if v == 0.0 and a == 0.0:
        return jb, tb, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, a
    v_free = v + a * abs(a) / (2.0 * j_max)
    sign = 1.0 if v_free >= 0.0 else -1.0
    vm, am = sign * v, sign * a
    peak_sq = j_max * vm + 0.5 * am * am
    if peak_sq <= a_max * a_max:
        a_p = -math.sqrt(max(peak_sq, 0.0))
        t2 = 0.0
    else:
        a_p = -a_max
        t2 = (vm + 0.5 * am * am / j_max - a_max * a_max / j_max) / a_max
    t1 = max((am - a_p) / j_max, 0.0)
    t3 = -a_p / j_max
    return jb, tb, -sign * j_max, t1, 0.0, t2, sign * j_max, t3, a


@njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)
def windows_kernel(v0, a0, a_max, j_max, duration, windows, out_position, out_velocity, out_accel, out_low, out_high):
    """Per sample n and axis i: displacement at the ``windows`` + 1 boundaries of [0, duration[n]]
    (out_position (N, K+1, 6)) [rad], the velocity and acceleration there (out_velocity,
    out_accel (N, K+1, 6)) [rad/s, rad/s^2] and the lowest / highest displacement within each
    window (out_low, out_high (N, K, 6)) [rad].

    Boundaries at T (1 - sqrt(1 - w / K)): equal travel for a linear fall of speed, so the
    early (fast) windows are short and the late ones long.
    """
    for n in range(v0.shape[0]):
        for i in range(v0.shape[1]):
            jb, tb, j1, t1, j2, t2, j3, t3, a_after = _phases(v0[n, i], a0[n, i], a_max[i], j_max[i])
            jerks = (jb, j1, j2, j3)
            lengths = (tb, t1, t2, t3)
            x, v, a = 0.0, v0[n, i], a0[n, i]
            phase, used = 0, 0.0  # current phase and time spent in it
            out_position[n, 0, i] = 0.0
            out_velocity[n, 0, i] = v
            out_accel[n, 0, i] = a
            for w in range(windows):
                low, high = x, x
                begin = duration[n] * (1.0 - math.sqrt(1.0 - w / windows))
                end = duration[n] if w == windows - 1 else duration[n] * (1.0 - math.sqrt(1.0 - (w + 1) / windows))
                left = end - begin
                while left > 0.0 and phase < 4:
                    if phase == 1 and used == 0.0 and tb > 0.0:
                        a = a_after if abs(a) > a_max[i] else a  # the pre-phase ends exactly at the limit
                    step = min(lengths[phase] - used, left)
                    if step > 0.0:
                        x, v, a, low, high = _phase(x, v, a, jerks[phase], step, low, high)
                    used += step
                    left -= step
                    if used >= lengths[phase]:
                        phase += 1
                        used = 0.0
                out_position[n, w + 1, i] = x
                out_velocity[n, w + 1, i] = v
                out_accel[n, w + 1, i] = a
                out_low[n, w, i] = low
                out_high[n, w, i] = high


@_inline
def _advance(x, v, a, phase, used, left, jerks, lengths, tb, a_after, a_max, low, high):
    """Walk one axis's profile ``left`` [s] on from (x, v, a) in ``phase`` (``used`` [s] into it),
    as windows_kernel does; returns the new (x, v, a, phase, used, low, high)."""
    while left > 0.0 and phase < 4:
        if phase == 1 and used == 0.0 and tb > 0.0:
            a = a_after if abs(a) > a_max else a  # the pre-phase ends exactly at the limit
        step = min(lengths[phase] - used, left)
        if step > 0.0:
            x, v, a, low, high = _phase(x, v, a, jerks[phase], step, low, high)
        used += step
        left -= step
        if used >= lengths[phase]:
            phase += 1
            used = 0.0
    return x, v, a, phase, used, low, high


@njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)
def segments_kernel(
    stop, begin, end, v0, a0, a_max, j_max, out_position, out_velocity, out_accel, out_low, out_high
):  # fmt: skip
    """windows_kernel at given times: per segment w of stop ``stop[w]`` (initial states v0, a0
    (N, 6)), from ``begin[w]`` to ``end[w]`` [s], the displacement, velocity and acceleration at
    ``end[w]`` (out_position, out_velocity, out_accel (W, 6)) [rad, rad/s, rad/s^2] and the lowest /
    highest displacement within the segment (out_low, out_high (W, 6)) [rad]."""
    for w in range(stop.shape[0]):
        n = stop[w]
        for i in range(v0.shape[1]):
            jb, tb, j1, t1, j2, t2, j3, t3, a_after = _phases(v0[n, i], a0[n, i], a_max[i], j_max[i])
            jerks = (jb, j1, j2, j3)
            lengths = (tb, t1, t2, t3)
            x, v, a, phase, used, _, _ = _advance(
                0.0, v0[n, i], a0[n, i], 0, 0.0, begin[w], jerks, lengths, tb, a_after, a_max[i], 0.0, 0.0
            )
            x, v, a, phase, used, low, high = _advance(
                x, v, a, phase, used, end[w] - begin[w], jerks, lengths, tb, a_after, a_max[i], x, x
            )
            out_position[w, i] = x
            out_velocity[w, i] = v
            out_accel[w, i] = a
            out_low[w, i] = low
            out_high[w, i] = high


def stop_segments(
    velocity: FloatArray,
    acceleration: FloatArray,
    a_max: FloatArray,
    j_max: FloatArray,
    stop: NDArray[np.intp],
    begin: FloatArray,
    end: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """Segments of the stops from joint ``velocity``, ``acceleration`` (N, 6) [rad/s, rad/s^2]:
    segment w of stop ``stop[w]`` from ``begin[w]`` to ``end[w]`` [s] (W,). Returns the
    displacement, velocity and acceleration at its end and its lowest / highest displacement,
    (W, 6) each [rad, rad/s, rad/s^2, rad, rad]."""
    w = stop.shape[0]
    position, velocity_end, accel_end, low, high = (np.empty((w, 6)) for _ in range(5))
    outs = (position, velocity_end, accel_end, low, high)
    rows = (
        np.ascontiguousarray(stop, dtype=np.intp),
        np.ascontiguousarray(begin, dtype=np.float64),
        np.ascontiguousarray(end, dtype=np.float64),
    )
    args = (
        np.ascontiguousarray(velocity, dtype=np.float64),
        np.ascontiguousarray(acceleration, dtype=np.float64),
        np.ascontiguousarray(a_max, dtype=np.float64),
        np.ascontiguousarray(j_max, dtype=np.float64),
    )
    run_rows(segments_kernel, rows, args, outs, min_rows=8192)  # (about 0.3 us a row, independent rows)
    return position, velocity_end, accel_end, low, high


def boundary_times(duration: FloatArray, windows: int) -> FloatArray:
    """The window boundaries (N, K+1) [s] that ``windows_kernel`` uses."""
    fraction = 1.0 - np.sqrt(1.0 - np.arange(windows + 1) / windows)
    fraction[-1] = 1.0
    return np.asarray(duration[:, None] * fraction[None, :])


def stop_windows(
    velocity: FloatArray,
    acceleration: FloatArray,
    a_max: FloatArray,
    j_max: FloatArray,
    duration: FloatArray,
    windows: int,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """(boundary displacements (N, K+1, 6), window lows (N, K, 6), window highs (N, K, 6)) [rad]."""
    position, _, _, low, high = stop_window_states(velocity, acceleration, a_max, j_max, duration, windows)
    return position, low, high


def stop_window_states(
    velocity: FloatArray,
    acceleration: FloatArray,
    a_max: FloatArray,
    j_max: FloatArray,
    duration: FloatArray,
    windows: int,
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """(boundary displacements (N, K+1, 6) [rad], boundary velocities and accelerations
    (N, K+1, 6) [rad/s, rad/s^2], window lows (N, K, 6), window highs (N, K, 6) [rad])."""
    n = velocity.shape[0]
    position, rates = np.empty((n, windows + 1, 6)), np.empty((n, windows + 1, 6))
    accels = np.empty((n, windows + 1, 6))
    low, high = np.empty((n, windows, 6)), np.empty((n, windows, 6))
    windows_kernel(
        np.ascontiguousarray(velocity),
        np.ascontiguousarray(acceleration),
        np.ascontiguousarray(a_max, dtype=np.float64),
        np.ascontiguousarray(j_max, dtype=np.float64),
        np.ascontiguousarray(duration, dtype=np.float64),
        windows,
        position,
        rates,
        accels,
        low,
        high,
    )
    return position, rates, accels, low, high


def stop_acceleration_bound(acceleration: FloatArray, a_max: FloatArray) -> FloatArray:
    """Largest |joint acceleration| along each closed-form stop, (N, 6) [rad/s^2]: the initial
    one when it exceeds the limit (the brake pre-phase brings it down monotonically), else the
    limit (docs/certified_bounds.md, section 7)."""
    return np.maximum(np.abs(acceleration), np.asarray(a_max, dtype=np.float64)[None, :])
