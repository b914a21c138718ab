"""What a physics run shows that the kinematic check assumed away: tracking, torque saturation, the real stop.

Inputs are a supervised run's cycle log (times, states, the supervisor's poses and I from the
simulated joints) and the MuJoCo backend's :class:`~hexa_check.backends.mujoco_backend.PhysicsLog`.

- Tracking error, per cycle: |p_MuJoCo - p_cmd| [m], the platform origin in MuJoCo against the
  direct kinematics of the commanded joints; and max_i |q_i - q_i,cmd| [rad].
- Loop-closure error, per cycle: the largest |rod end - platform joint| over the six ``connect``
  equalities (the softness left by solref/solimp) [m].
- Torques: the clamped servo torque of each arm; saturated = at its ``actuators.torque`` limit.
- The stop: realised (trip cycle to standstill, MuJoCo's platform) next to the kinematic
  prediction (the same Ruckig stop followed ideally, as the ``kinematic`` backend does):
  duration [s], straight-line platform travel [m] (as :mod:`hexa_check.braking.check`), lowest I.

Findings: ``tracking`` (platform error beyond ``actuators.servo.tracking_tolerance``), ``torque``
(a drive saturated; and a stop that ends below the robot's stop threshold only because the
saturated drives could not brake as the kinematic stop assumes, with both figures).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.findings import Finding, plain_finding
from hexa_check.robot.model import Robot
from hexa_check.runs import true_runs

FloatArray = NDArray[np.float64]

STOP_STATE = 1  #: index of "stop" in hexa_check.supervisor.STATES


@dataclass(frozen=True)
class StopFigures:
    """One stop: duration [s], straight-line platform travel [m], lowest I on the way [m]."""

    duration_s: float
    distance_m: float
    index_min: float | None

    def as_json(self) -> dict[str, float | None]:
        """JSON form (SI)."""
        return {"duration_s": self.duration_s, "distance_m": self.distance_m, "index_min": self.index_min}


@dataclass(frozen=True)
class PhysicsResult:
    """Digest of a physics run (SI); arrays per logged cycle (M,)."""

    tracking_error_m: FloatArray  #: platform position error (M,) [m]
    joint_tracking_error_rad: FloatArray  #: max over the arms of |q - q_cmd| (M,) [rad]
    closure_error_m: FloatArray  #: (M,) [m]
    torques: FloatArray  #: (M, 6) [N m] ([N] on prismatic actuators, as every effort here)
    torque_max_nm: FloatArray  #: peak |tau| per arm over every physics step (6,) [N m]
    saturated: NDArray[np.bool_]  #: (M, 6)
    torque_limits: FloatArray  #: (6,) [N m], inf: no clamp
    tracking_tolerance_m: float
    stop_realised: StopFigures | None
    stop_kinematic: StopFigures | None
    timestep_s: float  #: physics step [s]
    trip_cycle: int | None = None  #: the logged cycle at which the supervisor tripped
    effort_unit: str = "N m"  #: of torques and their limits: "N m", or "N" (forces of prismatic actuators)

    def as_json(self) -> dict[str, Any]:
        """The per-trajectory JSON fields of a physics run."""
        return {
            "tracking_error_max_m": float(np.max(self.tracking_error_m, initial=0.0)),
            "joint_tracking_error_max_rad": float(np.max(self.joint_tracking_error_rad, initial=0.0)),
            "tracking_tolerance_m": self.tracking_tolerance_m,
            "loop_closure_error_max_m": float(np.max(self.closure_error_m, initial=0.0)),
            "torque_max_nm": self.torque_max_nm.tolist(),
            "torque_limits_nm": [None if np.isinf(v) else float(v) for v in self.torque_limits],
            "saturated_cycles": int(self.saturated.any(axis=1).sum()),
            "effort_unit": self.effort_unit,
            "physics_timestep_s": self.timestep_s,
            "stop": None
            if self.stop_realised is None
            else {
                "realised": self.stop_realised.as_json(),
                "kinematic": None if self.stop_kinematic is None else self.stop_kinematic.as_json(),
            },
        }


def analyse(
    robot: Robot,
    log: dict[str, np.ndarray],
    physics: dict[str, np.ndarray],
    torque_limits: FloatArray,
    timestep_s: float,
    kinematic_stop: tuple[FloatArray, FloatArray] | None = None,
) -> PhysicsResult:
    """Digest of a run: ``log`` the supervisor's arrays, ``physics`` the backend's, ``torque_limits`` (6,)
    [N m] the drives' clamps (inf: none), ``timestep_s`` the physics step [s].

    ``kinematic_stop`` is (times (K,) [s], joints (K, 6) [rad]) of the Ruckig stop the supervisor
    commanded, followed ideally; None when the run did not trip.
    """
    from hexa_check.kinematics.direct import DK_OK, direct_sequences

    # each setpoint solved on its own from the pose observed at that cycle: no warm start across a
    # setpoint step (escape start), which the branch-jump guard would take for a jump near a singularity
    guesses = np.where(np.isfinite(log["pose"]).all(axis=1)[:, None], log["pose"], robot.home_pose)
    restart = np.ones(guesses.shape[0], dtype=bool)
    commanded = direct_sequences(robot, np.ascontiguousarray(physics["setpoints"]), guesses, restart)
    cmd = np.where((commanded.status == DK_OK)[:, None], commanded.poses, np.nan)
    error = np.linalg.norm(physics["platform_positions"] - cmd[:, :3], axis=1)
    error = np.where(np.isfinite(error), error, np.inf)  # a setpoint without a pose: fail closed
    joint_error = np.max(np.abs(physics["joints"] - physics["setpoints"]), axis=1)
    realised = kinematic = None
    trip = None
    stopping = np.flatnonzero(log["state"] == STOP_STATE)
    if stopping.size:
        trip, rest = int(stopping[0]), int(stopping[-1])
        positions = physics["platform_positions"]
        realised = StopFigures(
            float(log["t"][rest] - log["t"][trip]),
            float(np.linalg.norm(positions[rest] - positions[trip])),
            _lowest(log["index"][stopping]),
        )
        if kinematic_stop is not None:
            kinematic = kinematic_figures(robot, *kinematic_stop, cmd[trip])
    return PhysicsResult(
        tracking_error_m=error,
        joint_tracking_error_rad=joint_error,
        closure_error_m=physics["closure_errors"],
        torques=physics["torques"],
        torque_max_nm=np.max(physics["torque_peaks"], axis=0, initial=0.0),
        saturated=physics["saturated"],
        torque_limits=np.asarray(torque_limits, dtype=float),
        tracking_tolerance_m=robot.servo.tracking_tolerance_m,
        stop_realised=realised,
        stop_kinematic=kinematic,
        timestep_s=timestep_s,
        trip_cycle=trip,
        effort_unit=robot.effort_unit,
    )


def kinematic_figures(robot: Robot, times: FloatArray, joints: FloatArray, start_pose: FloatArray) -> StopFigures:
    """An ideally followed stop (times (K,) [s], joints (K, 6) [rad]) from ``start_pose``: its figures."""
    from hexa_check.index.measure import singularity_index
    from hexa_check.kinematics.direct import DK_OK, direct_kinematics

    solution = direct_kinematics(robot, joints, guess=start_pose)
    poses = np.where((solution.status == DK_OK)[:, None], solution.poses, np.nan)
    index = singularity_index(robot, np.nan_to_num(poses, nan=0.0))
    index = np.where(np.isfinite(poses[:, 0]), index, np.nan)
    return StopFigures(float(times[-1] - times[0]), float(np.linalg.norm(poses[-1, :3] - poses[0, :3])), _lowest(index))


def physics_findings(
    robot: Robot,
    result: PhysicsResult,
    times: FloatArray,
    poses: FloatArray,
    lines: NDArray[np.int64],
    threshold_m: float,
) -> list[Finding]:
    """``tracking`` and ``torque`` findings of a physics run, located at the lines of their cycles."""
    out = []
    tolerance = result.tracking_tolerance_m
    for start, stop in true_runs(~(result.tracking_error_m <= tolerance)):
        worst = start + int(np.argmax(result.tracking_error_m[start:stop]))
        out.append(
            plain_finding(
                "tracking",
                times,
                poses,
                start,
                stop - 1,
                int(lines[start]),
                0,
                threshold_m,
                f"the simulated platform is {result.tracking_error_m[worst] * 1e3:.2f} mm from the commanded pose "
                f"at t = {times[worst]:.3f} s (tolerance {tolerance * 1e3:.2f} mm, actuators.servo.tracking_tolerance)",
            )
        )
    for j in range(6):
        for start, stop in true_runs(result.saturated[:, j]):
            out.append(
                plain_finding(
                    "torque",
                    times,
                    poses,
                    start,
                    stop - 1,
                    int(lines[start]),
                    0,
                    threshold_m,
                    f"actuator {j + 1} saturates at its {result.torque_limits[j]:.1f} {result.effort_unit} limit "
                    f"in the physics simulation from t = {times[start]:.3f} s to {times[stop - 1]:.3f} s",
                )
            )
    real, kin = result.stop_realised, result.stop_kinematic
    if real is not None and kin is not None and real.index_min is not None:
        clear = kin.index_min is not None and kin.index_min >= robot.stop_threshold_m
        if clear and real.index_min < robot.stop_threshold_m:
            trip = int(result.trip_cycle or 0)
            cause = "torque" if result.saturated[trip:].any() else "tracking"
            out.append(
                plain_finding(
                    cause,
                    times,
                    poses,
                    trip,
                    trip,
                    int(lines[trip]),
                    0,
                    threshold_m,
                    f"the realised stop takes {real.duration_s * 1e3:.0f} ms and {real.distance_m * 1e3:.1f} mm and "
                    f"reaches I = {real.index_min:.4f} m, below the stop threshold {robot.stop_threshold_m:.3f} m; "
                    f"the kinematic stop takes {kin.duration_s * 1e3:.0f} ms and {kin.distance_m * 1e3:.1f} mm and "
                    f"stays clear (I >= {kin.index_min:.4f} m)"
                    + (": the drives saturate, they cannot brake as assumed" if cause == "torque" else ""),
                )
            )
    return out


def _lowest(values: np.ndarray) -> float | None:
    finite = values[np.isfinite(values)]
    return float(finite.min()) if finite.size else None
