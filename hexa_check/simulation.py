"""``simulate``: replay a programme at the controller rate through a backend under supervision."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from hexa_check.backends.sim import SimBackend
from hexa_check.findings import Finding
from hexa_check.robot.model import Robot
from hexa_check.supervisor import Supervisor
from hexa_check.trajectory.model import Trajectory
from hexa_check.validation import TrajectoryResult, ValidationOptions, checked_result


def simulate_trajectory(
    robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None
) -> TrajectoryResult:
    """Run ``trajectory`` on the simulated Hexa under the paper's supervisor."""
    from hexa_check.sampling import sample_trajectory

    options = options or ValidationOptions()
    samples = sample_trajectory(robot, trajectory, options.rate_hz)
    locks = options.locks if options.locks is not None else (trajectory.locks or robot.escape_locks)
    backend = SimBackend(samples.period_s)
    threshold = robot.stop_threshold_m + (trajectory.margin_m or 0.0)
    run = Supervisor(robot, backend, tuple(locks), threshold).run(
        samples.times, samples.joints, samples.joint_velocity, samples.joint_acceleration, samples.poses[0]
    )
    log = run.log
    findings: tuple[Finding, ...] = ()
    if run.tripped and run.trip_sample is not None:
        k = run.trip_sample
        stop_event = next(e for e in run.events if e.state == "stop")
        hold = run.events[-1]
        findings = (
            Finding(
                cause="index" if np.isfinite(stop_event.index) else "unreachable",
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
                latest_safe_trip_s=None,
                latest_safe_stop_time_s=None,
                latest_safe_stop_distance_m=None,
                latest_safe_stop_pose=None,
                message=f"supervisor tripped at t = {samples.times[k]:.3f} s ({stop_event.note}); " + hold.note,
            ),
        )
    from hexa_check.torque_check import torque_findings

    lines = _lines_of_cycles(samples, log["t"], run.trip_sample)
    torques, torque_list = torque_findings(robot, log["t"], log["pose"], lines, threshold)
    findings = findings + tuple(torque_list)
    result = checked_result(
        trajectory.file,
        trajectory.name,
        robot,
        log["t"],
        log["index"],
        samples.rate_hz,
        threshold,
        findings,
        stop_model="independent",
        escapes=(run.escape,) if findings else (),
        sampled=samples,
        events=run.events,
        log=log,
        kind="simulate",
        torques=torques,
    )
    return result


def _lines_of_cycles(samples: object, times: np.ndarray, trip: int | None) -> np.ndarray:
    """File line of the step each logged cycle belongs to (stop and escape: the tripped step)."""
    steps = samples.trajectory.steps  # type: ignore[attr-defined]
    which = samples.step_of_sample  # type: ignore[attr-defined]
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
        return TrajectoryResult(
            file=path, status="error", error=str(exc), error_line=getattr(exc, "line", None), kind="simulate"
        )
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status="error", error=internal_error_line(exc, path), kind="simulate")


def _lowest(values: np.ndarray) -> float | None:
    finite = values[np.isfinite(values)]
    return float(finite.min()) if finite.size else None
