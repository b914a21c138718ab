"""Piecewise constant-jerk motion (what Ruckig computes), evaluated at many times at once."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.timing.compiled import constant_jerk_kernel

FloatArray = NDArray[np.float64]


def evaluate(
    times: FloatArray, p: float, v: float, a: float, durations: FloatArray, jerks: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Position, velocity and acceleration at ``times`` [s] of a motion starting at (p, v, a).

    Phase k lasts ``durations[k]`` [s] with jerk ``jerks[k]``; after the last phase the motion
    goes on with zero jerk from its final state (at rest for a stop or a rest-to-rest move).
    """
    durations = np.asarray(durations, dtype=float)
    jerks = np.asarray(jerks, dtype=float)
    starts = np.concatenate([[0.0], np.cumsum(durations)])
    state = np.empty((durations.size + 1, 3))
    state[0] = p, v, a
    for k, (t, j) in enumerate(zip(durations, jerks, strict=False)):
        p, v, a = p + v * t + a * t * t / 2 + j * t**3 / 6, v + a * t + j * t * t / 2, a + j * t
        state[k + 1] = p, v, a
    shape = np.shape(times)
    flat = np.ascontiguousarray(times, dtype=np.float64).ravel()
    out = np.empty((3, flat.size))
    constant_jerk_kernel(flat, starts, state, jerks, out[0], out[1], out[2])
    return out[0].reshape(shape), out[1].reshape(shape), out[2].reshape(shape)


def ruckig_phases(profile: Any) -> tuple[float, float, float, FloatArray, FloatArray]:
    """(p0, v0, a0, durations, jerks) of one axis of a Ruckig profile, brake pre-phase included."""
    brake = profile.brake
    pre = [(t, j) for t, j in zip(brake.t, brake.j, strict=False) if t > 0.0]
    durations = np.array([t for t, _ in pre] + list(profile.t))
    jerks = np.array([j for _, j in pre] + list(profile.j))
    if brake.duration > 0.0:
        return brake.p[0], brake.v[0], brake.a[0], durations, jerks
    return profile.p[0], profile.v[0], profile.a[0], durations, jerks
