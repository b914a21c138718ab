"""One trajectory file, end to end: load -> check -> escapes -> proposals.

The layer above the pure check (:mod:`hexa_check.check`): it reads the files, runs the check,
then attaches an escape per finding and, with ``--propose``, writes the adjusted trajectory
(:mod:`hexa_check.proposals`), which it re-validates with the same check. Reports are rendered
by the caller (:mod:`hexa_check.cli`, through :mod:`hexa_check.report`).
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

from hexa_check.check import validate_trajectory
from hexa_check.errors import HexaCheckError, InputError
from hexa_check.options import ValidationOptions
from hexa_check.results import Status, TrajectoryResult

if TYPE_CHECKING:
    from hexa_check.robot.model import Robot
    from hexa_check.trajectory.model import Trajectory


def validate_file(path: str, options: ValidationOptions | None = None) -> TrajectoryResult:
    """Validate the trajectory file ``path``; input problems give an ``error`` result."""
    options = options or ValidationOptions()
    try:
        return _validate(path, options)
    except HexaCheckError as exc:
        from hexa_check.results import error_result

        return error_result(exc, path)
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status=Status.ERROR, error=internal_error_line(exc, path))


def _validate(path: str, options: ValidationOptions) -> TrajectoryResult:
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import load_trajectory

    start = time.perf_counter()
    from hexa_check.trajectory.ros import is_ros_file, load_ros_programme

    trajectory = load_ros_programme(path, options.robot) if is_ros_file(path) else load_trajectory(path)
    robot = load_robot(options.robot or trajectory.robot_path)
    _check_start_units(robot, trajectory)
    result = validate_trajectory(robot, trajectory, options)
    if result.policy is not None:
        from hexa_check.policy import policy_robot

        robot = policy_robot(robot, result.policy)  # escapes and proposals use the checked thresholds
    seconds = {"load": time.perf_counter() - start - sum(result.seconds.values()), **result.seconds}
    result = replace(result, file=path, seconds=seconds)
    if result.findings and (options.escapes or options.propose_dir):
        from hexa_check.proposals.attach import attach

        result = attach(result, robot, trajectory, options, validate_trajectory)
    return result


def _check_start_units(robot: Robot, trajectory: Trajectory) -> None:
    """A start out of reach that other units would reach is a unit slip: an error at the start line."""
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import solve_legs
    from hexa_check.kinematics.tool import tcp_to_platform
    from hexa_check.timing.plan import effective_tool
    from hexa_check.unit_hint import reachable_units

    tool = effective_tool(robot, trajectory)
    start = trajectory.start if tool is None else tcp_to_platform(trajectory.start[None, :], tool)[0]
    if solve_legs(robot, start).status[0] == kernels.STATUS_OK or tool is not None:
        return  # (with a tool the programme's poses are TCP poses: the unit hint is for platform poses)
    units = trajectory.units
    scale = [units.length_to_m] * 3 + [units.angle_to_rad] * 3
    written = [float(v) / k for v, k in zip(trajectory.start, scale, strict=True)]
    other = reachable_units(robot, written, units)
    if other is None:
        return
    shown = ", ".join(f"{v:g}" for v in written)
    raise InputError(
        f"start: [{shown}] in {units.length},{units.angle} is out of reach of robot {robot.file}, but read as "
        f"{other.length},{other.angle} it is reachable; expected units: {{length: {other.length}, angle: "
        f"{other.angle}}} (or positions in {units.length} and angles in {units.angle})",
        trajectory.file,
        trajectory.start_line,
    )
