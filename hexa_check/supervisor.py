"""The paper's online supervisor (sections 5 and 7): run, stop, escape, hold.

Each controller cycle it reads the measured joints from a backend, solves the direct
kinematics (warm-started from the previous cycle) and evaluates I. While I stays at or above
the stop threshold the programme runs; at the first cycle below it (or where the pose cannot
be resolved: fail closed) the robot is stopped (the configured stop model: a path stop along
the programmed path, or a Ruckig stop from its actuator state),
driven out along grad I (locked axes fixed) until I reaches the release threshold, and then
held: the rest of the programme is not executed, the operator must adjust the task.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.backends.base import Backend
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.escape import EscapeResult, escape
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_OK, direct_kinematics
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.model import Robot

if TYPE_CHECKING:
    from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

STATES = ("run", "stop", "escape", "hold")


@dataclass(frozen=True)
class Event:
    """The supervisor entered ``state`` at ``t_s`` [s], with I [m] and pose (6,) [m, rad] there."""

    t_s: float
    state: str
    index: float
    pose: FloatArray
    note: str = ""

    def as_json(self) -> dict[str, object]:
        """JSON form (SI)."""
        return {
            "t_s": self.t_s,
            "state": self.state,
            "index": self.index if np.isfinite(self.index) else None,
            "pose": [float(v) if np.isfinite(v) else None for v in self.pose],
            "note": self.note,
        }


@dataclass
class SupervisorLog:
    """What happened at every cycle."""

    times: list[float] = field(default_factory=list)
    states: list[int] = field(default_factory=list)
    index: list[float] = field(default_factory=list)
    poses: list[FloatArray] = field(default_factory=list)
    joints: list[FloatArray] = field(default_factory=list)

    def add(self, t: float, state: str, index: float, pose: FloatArray, joints: FloatArray) -> None:
        """Record one cycle."""
        self.times.append(t)
        self.states.append(STATES.index(state))
        self.index.append(index)
        self.poses.append(pose)
        self.joints.append(joints)

    def arrays(self) -> dict[str, np.ndarray]:
        """The log as arrays: t (M,), state (M,), index (M,), pose (M, 6), joints (M, 6)."""
        return {
            "t": np.array(self.times),
            "state": np.array(self.states, dtype=np.int8),
            "index": np.array(self.index),
            "pose": np.array(self.poses).reshape(-1, 6),
            "joints": np.array(self.joints).reshape(-1, 6),
        }


@dataclass(frozen=True)
class SupervisedRun:
    """Outcome of running a programme under supervision."""

    events: tuple[Event, ...]
    log: dict[str, np.ndarray]
    tripped: bool
    trip_sample: int | None  #: programme sample at which the supervisor saw I below the threshold
    escape: EscapeResult | None
    stop_sample: int | None = None  #: programme sample the stop started from (trip + reaction)


class Supervisor:
    """Runs joint setpoints through a backend under the paper's supervision."""

    def __init__(
        self,
        robot: Robot,
        backend: Backend,
        locks: tuple[str, ...] = (),
        stop_threshold_m: float | None = None,
        stop_model: str = "independent",
        samples: SampledTrajectory | None = None,
        reaction_samples: int = 0,
    ):
        """``stop_model``: the stop the supervisor commands when it trips ("path" needs ``samples``,
        the programme it follows: the stop brakes along it). ``reaction_samples``: controller
        cycles from the cycle that sees I below the threshold to the start of the stop (the gate's
        policy: the robot's reaction time in whole periods); the programme runs on meanwhile."""
        if stop_model == "path" and samples is None:
            raise ValueError("a path stop needs the sampled programme")
        self.robot = robot
        self.stop_model = stop_model
        self.samples = samples
        self.backend = backend
        self.locks = locks
        self.threshold = robot.stop_threshold_m if stop_threshold_m is None else stop_threshold_m
        self.reaction_samples = int(reaction_samples)

    def _observe(self, joints: FloatArray, guess: FloatArray) -> tuple[FloatArray, float, bool]:
        """Pose, I and whether they can be trusted, from measured joints."""
        solution = direct_kinematics(self.robot, joints[None, :], guess=guess)
        pose = solution.poses[0]
        if solution.status[0] != DK_OK:
            return pose, float("nan"), False
        index, status = index_with_status(self.robot, pose[None, :])
        inside = bool(leg_limits(self.robot, pose[None, :]).within_limits[0])
        return pose, float(index[0]), bool(status[0] == kernels.STATUS_OK) and inside

    def _commanded_pose(self, setpoint: FloatArray, measured_pose: FloatArray) -> FloatArray:
        """Pose of the last setpoint (the escape continues the command, as an interpolator does); the
        measured pose where it cannot be solved. The two coincide when the backend tracks ideally."""
        solution = direct_kinematics(self.robot, setpoint[None, :], guess=measured_pose)
        return solution.poses[0] if solution.status[0] == DK_OK else measured_pose

    def run(
        self,
        times: FloatArray,
        joints: FloatArray,
        velocities: FloatArray,
        accelerations: FloatArray,
        start_pose: FloatArray,
    ) -> SupervisedRun:
        """Run the programme given as joint setpoints (N, 6) at ``times`` (N,) [s]."""
        log = SupervisorLog()
        period = self.backend.period_s
        measured = self.backend.start(joints[0])
        pose, index, trusted = self._observe(measured, start_pose)
        events = [Event(float(times[0]), "run", index, pose.copy())]
        for k in range(times.size):
            if k > 0:
                measured = self.backend.cycle(joints[k])
                pose, index, trusted = self._observe(measured, pose if np.all(np.isfinite(pose)) else start_pose)
            log.add(float(times[k]), "run", index, pose.copy(), measured.copy())
            if trusted and index >= self.threshold:
                continue
            note = "I below the stop threshold" if trusted else "pose not resolved or outside limits: fail closed"
            seen = Event(float(times[k]), "stop", index, pose.copy(), note)
            start = k
            for _ in range(self.reaction_samples):  # the programme runs on until the stop begins
                if start + 1 >= times.size:
                    break  # past the programme's end the robot is at rest
                start += 1
                measured = self.backend.cycle(joints[start])
                pose, index, _ = self._observe(measured, pose)
                log.add(float(times[start]), "run", index, pose.copy(), measured.copy())
            if start > k:
                note += f"; the stop begins at t = {times[start]:.3f} s, after the {start - k}-cycle reaction"
            events.append(replace(seen, note=note))
            escape_result = self._stop_and_escape(
                float(times[start]),
                joints[start],
                velocities[start],
                accelerations[start],
                pose,
                period,
                log,
                events,
                start,
            )
            return SupervisedRun(tuple(events), log.arrays(), True, k, escape_result, start)
        return SupervisedRun(tuple(events), log.arrays(), False, None, None)

    def _stop_and_escape(
        self,
        t: float,
        q: FloatArray,
        qd: FloatArray,
        qdd: FloatArray,
        pose: FloatArray,
        period: float,
        log: SupervisorLog,
        events: list[Event],
        k: int = 0,
    ) -> EscapeResult | None:
        if self.stop_model == "path":  # the controlled stop along the programmed path, from sample k
            from hexa_check.braking.path_stop import path_stop_at

            assert self.samples is not None
            stop = path_stop_at(self.samples, k, period)
        else:
            stop = RuckigStopper(self.robot.braking_limits, self.stop_model).stop(q, qd, qdd, period)
        index = float("nan")
        for tau, setpoint in zip(stop.times[1:], stop.joints[1:], strict=False):
            measured = self.backend.cycle(setpoint)
            pose, index, _ = self._observe(measured, pose)
            log.add(t + float(tau), "stop", index, pose.copy(), measured.copy())
        t += stop.duration_s
        settled = 0
        while settled < self.backend.max_settle_cycles and self.backend.moving():
            settled += 1  # a physical robot lags its setpoints: hold the last one until it stands still
            measured = self.backend.cycle(stop.joints[-1])
            pose, index, _ = self._observe(measured, pose)
            log.add(t + settled * period, "stop", index, pose.copy(), measured.copy())
        t += settled * period
        note = f"at rest after a {stop.duration_s * 1e3:.0f} ms stop"
        if settled:
            note += f" (+{settled * period * 1e3:.0f} ms to standstill)"
        events.append(Event(t, "escape", index, pose.copy(), note))
        if not np.all(np.isfinite(pose)):
            events.append(Event(t, "hold", index, pose.copy(), "no escape: the standstill pose cannot be resolved"))
            return None
        result = escape(self.robot, self._commanded_pose(stop.joints[-1], pose), self.locks, 1.0 / period)
        legs_q = leg_limits(self.robot, result.poses).joints
        for tau, setpoint in zip(result.times[1:], legs_q[1:], strict=False):
            measured = self.backend.cycle(setpoint)
            pose, index, _ = self._observe(measured, pose)
            log.add(t + float(tau), "escape", index, pose.copy(), measured.copy())
        t += result.duration_s
        events.append(Event(t, "hold", index, pose.copy(), result.message))
        return result
