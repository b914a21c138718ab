"""``simulate``: replay a programme at the controller rate through a backend under supervision."""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING, Any

import numpy as np

from hexa_check.backends.base import Backend
from hexa_check.backends.sim import SimBackend
from hexa_check.errors import HexaCheckError
from hexa_check.options import ValidationOptions
from hexa_check.results import Cause, Finding, Status, TrajectoryResult, checked_result
from hexa_check.robot.model import Robot
from hexa_check.supervisor import SupervisedRun, Supervisor
from hexa_check.trajectory.model import Trajectory

if TYPE_CHECKING:
    from hexa_check.sampling import SampledTrajectory

#: ``--backend`` choices: ideal tracking (the default), or MuJoCo physics.
BACKENDS = ("kinematic", "mujoco")


def simulate_trajectory(
    robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None, model_options: Any = None
) -> TrajectoryResult:
    """Run ``trajectory`` on the simulated Hexa under the paper's supervisor.

    ``model_options`` (a :class:`hexa_check.physics.mjcf.ModelOptions`) overrides the MuJoCo model's
    time step, servo gains or torque clamp; unused by the kinematic backend.
    """
    from hexa_check.policy import policy_robot, resolve_policy, stop_threshold
    from hexa_check.sampling import sample_trajectory

    options = options or ValidationOptions()
    # the gate's policy: never below the robot's controller rate (an InputError, exit 2, as in
    # validate), the robot's reaction time between the trip and the start of the stop, and the
    # thresholds a configuration raised (the supervisor trips and releases at those, as validate)
    policy = resolve_policy(robot, trajectory, options)
    robot = policy_robot(robot, policy)
    samples = sample_trajectory(robot, trajectory, policy.rate_hz)
    from hexa_check.locks import escape_locks

    locks = escape_locks(options.locks, trajectory.locks, robot.escape_locks)  # extra ones add, never replace
    backend_name = options.backend or "kinematic"
    backend = make_backend(robot, backend_name, samples.period_s, model_options)
    threshold = stop_threshold(robot, trajectory)
    stop_model = trip_stop_model(robot, options)
    supervisor = Supervisor(robot, backend, tuple(locks), threshold, stop_model, samples, policy.reaction_samples)
    run = supervisor.run(
        samples.times, samples.joints, samples.joint_velocity, samples.joint_acceleration, samples.poses[0]
    )
    log = run.log
    lines = _lines_of_cycles(samples, log["t"], run.stop_sample)
    physics, physics_list = _physics(robot, backend, samples, run, lines, threshold, stop_model)
    findings: tuple[Finding, ...] = ()
    if run.tripped and run.trip_sample is not None:
        k = run.trip_sample
        stop_event = next(e for e in run.events if e.state == "stop")
        hold = run.events[-1]
        findings = (
            Finding(
                cause=Cause.INDEX if np.isfinite(stop_event.index) else Cause.UNREACHABLE,
                start_s=float(samples.times[k]),
                end_s=hold.t_s,
                start_pose=samples.poses[k].copy(),
                start_sample=k,
                end_sample=k,
                line=samples.trajectory.steps[int(samples.step_of_sample[k])].line,
                step_index=int(samples.step_of_sample[k]),
                lines=(samples.trajectory.steps[int(samples.step_of_sample[k])].line,),
                threshold_m=threshold,
                index_min=_lowest(log["index"]),
                index_min_s=float(log["t"][int(np.nanargmin(log["index"]))])
                if np.isfinite(log["index"]).any()
                else None,
                stop_index_min=_lowest(log["index"][log["state"] == 1]),
                stop_index_min_from_s=float(samples.times[k]),
                safe_trip=None,
                message=f"supervisor tripped at t = {samples.times[k]:.3f} s ({stop_event.note}); " + hold.note,
            ),
        )
    from hexa_check.torque_check import torque_findings

    if physics is None:  # ideal tracking: torques from Pinocchio's inverse dynamics of the logged motion
        torques, torque_list = torque_findings(robot, log["t"], log["pose"], lines, threshold)
        physics = kinematic_physics(torques)
    else:  # MuJoCo's own torques and saturation replace the Pinocchio estimate
        torques, torque_list = None, []
    findings = findings + tuple(torque_list) + tuple(physics_list)
    result = checked_result(
        trajectory.file,
        trajectory.name,
        robot,
        log["t"],
        log["index"],
        samples.rate_hz,
        threshold,
        findings,
        stop_model=stop_model,
        escapes=(run.escape,) if findings else (),
        sampled=samples,
        events=run.events,
        log=log,
        kind="simulate",
        torques=torques,
        backend=backend_name,
        physics=physics,
    )
    return result


def trip_stop_model(robot: Robot, options: ValidationOptions) -> str:
    """The stop the supervisor commands when it trips: ``--stop-model`` (one model), else the
    robot's first declared stop (``controller.stops[0]``: ``path`` for the built-in hexa, whose
    supervisor stops along the path; its second, ``independent``, is the emergency stop)."""
    if options.stop_model:
        return options.stop_model.split("+")[0]
    return robot.stop_models[0]


def make_backend(robot: Robot, name: str, period_s: float, model_options: Any = None) -> Backend:
    """The backend called ``name``: "kinematic" (ideal tracking) or "mujoco" (physics, ``model_options``)."""
    if name == "kinematic":
        return SimBackend(period_s)
    if name == "mujoco":
        from hexa_check.backends.mujoco_backend import MujocoBackend, compiled_model

        return MujocoBackend(robot, period_s, compiled_model(robot, model_options))
    raise HexaCheckError(f"backend {name!r}: expected one of {', '.join(BACKENDS)}")


def kinematic_physics(torques: dict[str, object] | None) -> dict[str, object]:
    """The physics fields of an ideal (kinematic) run: no tracking or closure error; Pinocchio's torques."""
    peaks = None if torques is None else torques["max_abs"]
    return {"tracking_error_max_m": 0.0, "loop_closure_error_max_m": 0.0, "torque_max_nm": peaks}


def _physics(
    robot: Robot,
    backend: Backend,
    samples: SampledTrajectory,
    run: SupervisedRun,
    lines: np.ndarray,
    threshold: float,
    stop_model: str,
) -> tuple[dict[str, object] | None, list[Finding]]:
    """Physics digest and findings of a MuJoCo run (None, [] for the kinematic backend); the
    realised stop is compared with the ideal one of the model the supervisor commanded."""
    from hexa_check.backends.mujoco_backend import MujocoBackend

    if not isinstance(backend, MujocoBackend):
        return None, []
    from hexa_check.braking.ruckig_stop import RuckigStopper
    from hexa_check.physics.analysis import analyse, physics_findings

    kinematic_stop = None
    if run.stop_sample is not None:
        k = run.stop_sample
        if stop_model == "path":  # the controlled stop along the programmed path (as the supervisor's)
            from hexa_check.braking.path_stop import path_stop_at

            stop = path_stop_at(samples, k, samples.period_s)
        else:
            stop = RuckigStopper(robot.braking_limits, stop_model).stop(
                samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k], samples.period_s
            )
        kinematic_stop = (stop.times, stop.joints)
    arrays = backend.log.arrays()
    compiled = backend.compiled
    result = analyse(robot, run.log, arrays, compiled.torque_limits, compiled.timestep_s, kinematic_stop)
    run.log.update(
        tracking_error_m=result.tracking_error_m,
        closure_error_m=result.closure_error_m,
        torque_nm=result.torques,
        setpoints=arrays["setpoints"],
        platform_positions=arrays["platform_positions"],
    )
    findings = physics_findings(robot, result, run.log["t"], run.log["pose"], lines, threshold)
    return result.as_json(), findings


def _lines_of_cycles(samples: SampledTrajectory, times: np.ndarray, trip: int | None) -> np.ndarray:
    """File line of the step each logged cycle belongs to (stop and escape: the tripped step)."""
    steps = samples.trajectory.steps
    which = samples.step_of_sample
    count = times.size if trip is None else trip + 1
    lines = np.array([steps[int(k)].line for k in which[: min(count, which.size)]], dtype=np.int64)
    if lines.size < times.size:
        lines = np.concatenate([lines, np.full(times.size - lines.size, lines[-1] if lines.size else 0)])
    return lines


def simulate_file(path: str, options: ValidationOptions | None = None) -> TrajectoryResult:
    """Simulate the trajectory file ``path``; input problems give an ``error`` result."""
    from hexa_check.errors import HexaCheckError
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import load_trajectory

    options = options or ValidationOptions()
    try:
        trajectory = load_trajectory(path)
        robot = load_robot(options.robot or trajectory.robot_path)
        return replace(simulate_trajectory(robot, trajectory, options), file=path)
    except HexaCheckError as exc:
        from hexa_check.results import error_result

        return error_result(exc, path, "simulate")
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status=Status.ERROR, error=internal_error_line(exc, path), kind="simulate")


def _lowest(values: np.ndarray) -> float | None:
    finite = values[np.isfinite(values)]
    return float(finite.min()) if finite.size else None
