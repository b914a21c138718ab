"""Jerk-limited rest-to-rest profiles of a path parameter s from 0 to 1, computed by Ruckig."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import SolverError
from hexa_check.timing.constant_jerk import evaluate, ruckig_phases

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class PathProfile:
    """s(t) from 0 to 1 and back at rest: constant-jerk phases (Ruckig's profile)."""

    duration_s: float
    durations: FloatArray  #: phase durations [s]
    jerks: FloatArray  #: phase jerks [1/s^3]
    start: tuple[float, float, float]  #: (s, ds/dt, d2s/dt2) at t = 0

    def evaluate(self, t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
        """(s, ds/dt [1/s], d2s/dt2 [1/s^2]) at times t [s] from the move's start."""
        return evaluate(np.asarray(t, dtype=float), *self.start, self.durations, self.jerks)


def rest_to_rest(
    velocity: float, acceleration: float, jerk: float, minimum_duration: float | None = None
) -> PathProfile:
    """Time-optimal s: 0 -> 1 with |ds/dt| <= velocity, |d2s| <= acceleration, |d3s| <= jerk.

    With ``minimum_duration`` [s] the move is stretched to last at least that long.
    """
    from ruckig import InputParameter, Result, Ruckig, RuckigError, Trajectory

    otg, inp, traj = Ruckig(1), InputParameter(1), Trajectory(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [1.0], [0.0], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [velocity], [acceleration], [jerk]
    if minimum_duration is not None:
        inp.minimum_duration = minimum_duration
    try:
        result = otg.calculate(inp, traj)
    except (ValueError, RuckigError) as exc:  # an unnamed Result code (e.g. -101), or an invalid input
        raise SolverError(
            f"Ruckig could not time a move ({exc}; v={velocity:g}, a={acceleration:g}, j={jerk:g})"
        ) from None
    if result not in (Result.Working, Result.Finished):
        raise SolverError(
            f"Ruckig could not time a move ({result.name}; v={velocity:g}, a={acceleration:g}, j={jerk:g})"
        )
    p, v, a, durations, jerks = ruckig_phases(traj.profiles[0][0])
    return PathProfile(float(traj.duration), durations, jerks, (p, v, a))
