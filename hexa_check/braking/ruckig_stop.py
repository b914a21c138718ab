"""Stops computed by Ruckig (velocity interface, to rest) and sampled at the controller rate.

Ruckig's offline API only (``calculate``); ``intermediate_positions`` is never used (it needs
Ruckig's cloud API). The trajectory is evaluated from Ruckig's own per-axis profiles (brake
pre-phase plus seven constant-jerk phases), vectorised over the sample times; tests check it
against ``Trajectory.at_time``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import SolverError
from hexa_check.robot.model import AxisLimits
from hexa_check.timing.constant_jerk import evaluate, ruckig_phases

FloatArray = NDArray[np.float64]

STOP_MODELS = ("independent", "phase")
MAX_STOP_S = 10.0  #: a stop longer than this is not followed: the sample is unsafe (fail closed) [s]
#: no velocity limit binds a stop: the robot already moves and only decelerates
_STOP_VELOCITY_CAP = 1e3


@dataclass(frozen=True)
class StopPath:
    """One stop in joint space: times from the trip [s] and joint angles [rad]."""

    times: FloatArray  #: (M,) [s], 0 .. duration, controller period apart plus the end
    joints: FloatArray  #: (M, 6) [rad]
    duration_s: float
    velocities: FloatArray | None = None  #: (M, 6) [rad/s]
    acceleration_bound: FloatArray | None = None  #: (6,) largest |joint acceleration| over the stop [rad/s^2]


class RuckigStopper:
    """Computes stops with one reusable Ruckig instance (cheap: about 1 us per stop)."""

    def __init__(self, limits: AxisLimits, model: str = "independent"):
        from ruckig import ControlInterface, InputParameter, Ruckig, Synchronization, Trajectory

        if model not in STOP_MODELS:
            raise ValueError(f"stop model {model!r}: expected one of {STOP_MODELS}")
        self.model = model  #: "independent" or "phase"
        self._otg = Ruckig(6)
        self._inp = InputParameter(6)
        self._traj = Trajectory(6)
        inp = self._inp
        inp.control_interface = ControlInterface.Velocity
        inp.synchronization = Synchronization.No if model == "independent" else Synchronization.Phase
        inp.max_velocity = [_STOP_VELOCITY_CAP] * 6
        inp.max_acceleration = limits.acceleration.tolist()
        inp.max_jerk = limits.jerk.tolist()
        inp.target_velocity = [0.0] * 6
        inp.target_acceleration = [0.0] * 6
        from ruckig import Result

        self._working = (Result.Working, Result.Finished)

    def calculate(self, q: FloatArray, qd: FloatArray, qdd: FloatArray) -> Any:
        """Ruckig's stop trajectory from joint state (q, qd, qdd) [rad, rad/s, rad/s^2]."""
        from ruckig import RuckigError

        inp = self._inp
        inp.current_position = q.tolist()
        inp.current_velocity = qd.tolist()
        inp.current_acceleration = qdd.tolist()
        try:
            result = self._otg.calculate(inp, self._traj)
        except (ValueError, RuckigError) as exc:  # an unnamed Result code (e.g. -101), or an invalid input
            raise SolverError(f"Ruckig could not compute a stop ({exc}) from v={qd.round(4).tolist()}") from None
        if result not in self._working:
            raise SolverError(f"Ruckig could not compute a stop ({result.name}) from v={qd.round(4).tolist()}")
        return self._traj

    def stop(self, q: FloatArray, qd: FloatArray, qdd: FloatArray, period_s: float) -> StopPath:
        """The stop from (q, qd, qdd), sampled every ``period_s`` and at its end."""
        traj = self.calculate(q, qd, qdd)
        duration = float(traj.duration)
        if duration > MAX_STOP_S:  # an absurd actuator state: no stop to follow, fail closed
            raise SolverError(f"a stop from v={qd.round(4).tolist()} would take {duration:.3g} s")
        steps = int(np.floor(duration / period_s + 1e-9))
        times = np.arange(steps + 1, dtype=np.float64) * period_s
        if duration - times[-1] > 1e-12:
            times = np.append(times, duration).astype(np.float64)
        joints, velocities, bound = profile_states(traj, times)
        return StopPath(times, joints, duration, velocities, bound)


def evaluate_profiles(traj: Any, times: FloatArray) -> FloatArray:
    """Joint positions (M, 6) of a Ruckig trajectory at ``times`` (M,) [s]."""
    return profile_states(traj, times)[0]


def profile_states(traj: Any, times: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Joint positions and velocities (M, 6) at ``times`` (M,) [s], and each axis's largest
    |acceleration| over the whole trajectory (6,) [rad/s^2]: exact, the acceleration being
    piecewise linear (its extremes lie at phase boundaries)."""
    out = np.empty((times.size, 6))
    vel = np.empty((times.size, 6))
    bound = np.empty(6)
    for axis in range(6):
        p, v, a, durations, jerks = ruckig_phases(traj.profiles[0][axis])
        out[:, axis], vel[:, axis], _ = evaluate(times, p, v, a, durations, jerks)
        bound[axis] = np.abs(a + np.concatenate([[0.0], np.cumsum(jerks * durations)])).max()
    return out, vel, bound
