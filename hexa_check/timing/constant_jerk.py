"""Piecewise constant-jerk motion (what Ruckig computes), evaluated at many times at once."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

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
    phase = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, durations.size)
    tau = times - starts[phase]
    jerk = np.append(jerks, 0.0)[phase]
    sp, sv, sa = state[phase, 0], state[phase, 1], state[phase, 2]
    last = phase == durations.size
    sa = np.where(last, 0.0, sa)
    return (
        sp + sv * tau + sa * tau * tau / 2 + jerk * tau**3 / 6,
        sv + sa * tau + jerk * tau * tau / 2,
        sa + jerk * tau,
    )


def ruckig_phases(profile: Any) -> tuple[float, float, float, FloatArray, FloatArray]:
    """(p0, v0, a0, durations, jerks) of one axis of a Ruckig profile, brake pre-phase included."""
    brake = profile.brake
    pre = [(t, j) for t, j in zip(brake.t, brake.j, strict=False) if t > 0.0]
    durations = np.array([t for t, _ in pre] + list(profile.t))
    jerks = np.array([j for _, j in pre] + list(profile.j))
    if brake.duration > 0.0:
        return brake.p[0], brake.v[0], brake.a[0], durations, jerks
    return profile.p[0], profile.v[0], profile.a[0], durations, jerks
