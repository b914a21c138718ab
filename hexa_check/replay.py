"""``replay``: audit a joint log recorded on the robot like a programme.

Joint angles at every logged cycle -> direct kinematics (warm-started, one assembly mode) ->
I at every sample -> the same braking check and findings as ``validate``. Velocities and
accelerations come from second-order central differences of the logged angles. Samples
whose direct kinematics fails or jumps branch cannot be evaluated: they are findings.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from hexa_check.index.measure import index_with_status
from hexa_check.joint_log import JointLog, read_joint_log
from hexa_check.kinematics.direct import DK_OK, direct_kinematics
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.options import ValidationOptions
from hexa_check.results import Status, TrajectoryResult, checked_result
from hexa_check.robot.model import Robot
from hexa_check.sampling import Piece, SampledTrajectory
from hexa_check.timing.path import SplinePath
from hexa_check.trajectory.model import Step, Trajectory, frozen_array
from hexa_check.units import SI


def samples_from_log(
    robot: Robot, log: JointLog, start_pose: np.ndarray | None = None
) -> tuple[SampledTrajectory, np.ndarray]:
    """The log as a sampled trajectory, and the mask of samples whose direct kinematics failed."""
    from hexa_check.memory_budget import check_sample_count

    check_sample_count(log.times.size, 1.0 / float(np.median(np.diff(log.times))), log.file, int(log.lines[0]))
    solution = direct_kinematics(robot, log.joints, guess=start_pose)
    failed = solution.status != DK_OK
    poses = np.where(failed[:, None], np.nan, solution.poses)
    index, status = index_with_status(robot, poses)
    limits = leg_limits(robot, poses)
    qd = np.gradient(log.joints, log.times, axis=0)
    qdd = np.gradient(qd, log.times, axis=0)
    step = Step(
        kind="samples",
        index=0,
        line=int(log.lines[0]),
        name="joint log",
        times_s=frozen_array(log.times - log.times[0]),
        poses=frozen_array(np.nan_to_num(poses)),
        duration_s=float(log.times[-1] - log.times[0]),
    )
    trajectory = Trajectory(
        file=log.file, name="joint log", robot_ref=robot.name, robot_path=robot.file, robot_line=0, units=SI,
        rate_hz=None, start=frozen_array(np.nan_to_num(poses[0])), start_line=int(log.lines[0]), steps=(step,),
    )  # fmt: skip
    rate = 1.0 / float(np.median(np.diff(log.times)))
    piece = Piece(
        step,
        0.0,
        step.duration_s or 0.0,
        SplinePath(log.times, np.nan_to_num(poses), float(log.times[0]), "not-a-knot"),
        None,
    )
    samples = SampledTrajectory(
        trajectory=trajectory,
        robot=robot,
        rate_hz=rate,
        times=log.times - log.times[0],
        step_of_sample=np.zeros(log.times.size, dtype=np.int32),
        poses=poses,
        joints=log.joints,
        joint_velocity=qd,
        joint_acceleration=qdd,
        index=index,
        index_status=status,
        limits=limits,
        pieces=(piece,),
        sample_lines=log.lines,
    )
    return samples, failed


def replay_file(path: str, options: ValidationOptions | None = None, angle_unit: str | None = None) -> TrajectoryResult:
    """Replay the joint log ``path``; input problems (and our own bugs) give an ``error`` result."""
    try:
        return _replay_file(path, options, angle_unit)
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status=Status.ERROR, error=internal_error_line(exc, path), kind="replay")


def _replay_file(path: str, options: ValidationOptions | None, angle_unit: str | None) -> TrajectoryResult:
    from hexa_check.braking.check import check_braking
    from hexa_check.errors import HexaCheckError
    from hexa_check.findings import find_segments
    from hexa_check.robot.loader import load_robot

    options = options or ValidationOptions()
    try:
        start = time.perf_counter()
        robot = load_robot(options.robot or "hexa")
        log = read_joint_log(path, angle_unit, prismatic=robot.prismatic)
        physics = None
        if (options.backend or "kinematic") == "mujoco":
            from hexa_check.physics.replay import simulate_log

            log, physics = simulate_log(robot, log)
        samples, failed = samples_from_log(robot, log)
        sampled_at = time.perf_counter()
        braking = check_braking(samples, options.stop_model or "independent", exhaustive=options.exhaustive)
        braked_at = time.perf_counter()
    except HexaCheckError as exc:
        return TrajectoryResult(
            file=path, status=Status.ERROR, error=str(exc), error_line=getattr(exc, "line", None), kind="replay"
        )
    threshold = robot.stop_threshold_m
    findings = []
    for finding in find_segments(samples, braking, threshold):
        window = failed[finding.start_sample : finding.end_sample + 1]
        if window.any():
            first = finding.start_sample + int(np.argmax(window))
            finding = replace(
                finding,
                message="direct kinematics failed or jumped to another assembly mode at "
                f"t = {samples.times[first]:.3f} s "
                f"(log line {log.lines[first]})",
            )
        findings.append(finding)
    if physics is None:
        from hexa_check.simulation import kinematic_physics
        from hexa_check.torque_check import torque_findings

        torques, torque_list = torque_findings(robot, samples.times, samples.poses, log.lines, threshold)
        findings.extend(torque_list)
        physics_json = kinematic_physics(torques)
    else:  # the simulated robot: MuJoCo's torques, tracking against the log
        from hexa_check.physics.analysis import physics_findings

        torques = None
        findings.extend(physics_findings(robot, physics, samples.times, samples.poses, log.lines, threshold))
        findings.sort(key=lambda f: f.start_s)
        physics_json = physics.as_json()
    return checked_result(
        path,
        "joint log",
        robot,
        samples.times,
        samples.index,
        samples.rate_hz,
        threshold,
        tuple(findings),
        stop_model=options.stop_model or "independent",
        seconds={"sample": sampled_at - start, "braking": braked_at - sampled_at},
        sampled=samples,
        braking=braking,
        kind="replay",
        torques=torques,
        backend=options.backend or "kinematic",
        physics=physics_json,
    )
