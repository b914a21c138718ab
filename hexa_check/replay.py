"""``replay``: audit a joint log recorded on the robot like a programme, under the same policy.

Joint angles at every logged cycle -> direct kinematics (warm-started, one assembly mode) ->
I at every sample -> :func:`hexa_check.check.check_samples`, the check ``validate`` runs: every
stop model the robot declares (the ``path`` stop brakes along the log's own path) and any the
configuration adds, ``--stop-model`` restricting with a warning, the reaction time, the
policy's threshold, and the certificate between rows (:mod:`hexa_check.log_certificate`, under
its stated motion assumption). Velocities and accelerations come from second-order central
differences of the logged angles. Samples whose direct kinematics fails or jumps branch cannot
be evaluated: they are findings.

The log's rows must come at the controller's rate: a stop can be tripped at every controller
cycle and only logged cycles can be checked, so a log coarser than the robot's
``controller.rate_hz`` throughout is refused (exit 2, as ``validate`` refuses a rate below it);
a few cycles missing from a log at the controller's rate (rows GAP_PERIODS periods apart or
more) are an ``uncertified`` finding at those rows.
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from hexa_check.index.measure import index_with_status
from hexa_check.joint_log import JointLog, read_joint_log
from hexa_check.kinematics.direct import DK_OK, direct_kinematics
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.motion_limits import motion_excess
from hexa_check.options import ValidationOptions
from hexa_check.results import Status, TrajectoryResult
from hexa_check.robot.model import Robot
from hexa_check.sampling import Piece, SampledTrajectory
from hexa_check.timing.path import SplinePath
from hexa_check.trajectory.model import Step, Trajectory, frozen_array
from hexa_check.units import SI

if TYPE_CHECKING:
    from hexa_check.policy import Policy
    from hexa_check.results import Finding

LOG_RATE_TOLERANCE = 1e-3  #: relative: a median row period this far over the controller's counts as its (timestamps)


def samples_from_log(
    robot: Robot, log: JointLog, start_pose: np.ndarray | None = None
) -> tuple[SampledTrajectory, np.ndarray]:
    """The log as a sampled trajectory, and the mask of samples whose direct kinematics failed.

    Its trajectory's ``rate_hz`` is the log's row rate (the median), or the robot's controller
    rate when the log's is within LOG_RATE_TOLERANCE of it: what the policy checks and counts
    the reaction time in."""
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
    rate = 1.0 / float(np.median(np.diff(log.times)))
    trajectory = Trajectory(
        file=log.file, name="joint log", robot_ref=robot.name, robot_path=robot.file, robot_line=0, units=SI,
        rate_hz=max(rate, robot.rate_hz) if rate >= robot.rate_hz * (1 - LOG_RATE_TOLERANCE) else rate,
        start=frozen_array(np.nan_to_num(poses[0])), start_line=int(log.lines[0]), steps=(step,),
    )  # fmt: skip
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
        # the rows' rates against the limits; no jerk: a third difference of logged positions is their noise
        motion=motion_excess(
            robot.motion_limits, log.times - log.times[0], qd, qdd, np.zeros(log.times.size, dtype=np.bool_), jerk=False
        ),
        sample_lines=log.lines,
    )
    return samples, failed


def check_log_rate(robot: Robot, log: JointLog) -> None:
    """Refuse a log whose rows come less often than the robot's controller cycles (InputError at
    the first row that ends a longer period): stops are checked from logged rows only."""
    from hexa_check.errors import InputError

    period = 1.0 / robot.rate_hz
    steps = np.diff(log.times)
    median = float(np.median(steps))
    if median <= period * (1.0 + LOG_RATE_TOLERANCE):
        return
    first = int(np.argmax(steps > period * (1.0 + LOG_RATE_TOLERANCE)))
    raise InputError(
        f"the log's rows are {median * 1e3:.4g} ms apart ({1.0 / median:.4g} Hz), below the controller rate of "
        f"robot {robot.file} ({robot.rate_hz:g} Hz): a stop can be tripped at every controller cycle and replay "
        f"checks stops from logged rows only; expected a row every {period * 1e3:g} ms or less (log every cycle, "
        "or replay with the robot file of the controller that wrote it)",
        log.file,
        int(log.lines[first + 1]),
    )


def log_findings(samples: SampledTrajectory, policy: Policy) -> list[Finding]:
    """The log's own checks against what its certificate assumes: rows whose second differences
    prove a joint above its acceleration limit (``limits``, where the per-row rates do not already
    say so), rows that leave controller cycles out and, in a log that ends in motion, the rows
    whose stops run past its end (``uncertified``)."""
    from hexa_check.findings import plain_finding
    from hexa_check.log_certificate import GAP_PERIODS, broken_rows, row_gaps, second_differences
    from hexa_check.runs import true_runs

    assert samples.sample_lines is not None  # (a joint log's samples)
    threshold_m = policy.threshold_m
    lines, times, robot = samples.sample_lines, samples.times, samples.robot
    lim = robot.motion_limits
    # rows over the motion limits per row are a ``limits`` finding of the check already
    rows = broken_rows(samples) & ~samples.over_motion_limits
    out = []
    ratio = np.abs(second_differences(times, samples.joints)) / lim.acceleration
    for a, b in true_runs(rows):
        # the difference that breaks the assumption may sit at a row next to the run (its own row
        # already a per-row ``limits`` finding): its neighbours are in the run for it
        first, last = max(a - 1, 0), min(b + 1, times.size)
        window = ratio[first:last]
        row, leg = np.unravel_index(int(np.nanargmax(np.where(np.isnan(window), np.inf, window))), window.shape)
        k = first + int(row)
        value = abs(ratio[k, leg] * lim.acceleration[leg]) * lim.scale
        message = (
            f"rows at lines {lines[max(k - 1, 0)]}-{lines[min(k + 1, times.size - 1)]} imply leg {leg + 1} accelerates "
            f"at {value:.0f} {lim.unit}/s^2 or more between t = {times[max(k - 1, 0)]:.3f} and "
            f"{times[min(k + 1, times.size - 1)]:.3f} s (second difference; limit "
            f"{lim.acceleration[leg] * lim.scale:.0f} {lim.unit}/s^2): the log breaks the assumption the "
            "certificate between its rows rests on, so these periods are not proven"
        )
        finding = plain_finding(
            "limits", times, samples.poses, a, b - 1, int(lines[a]), 0, threshold_m, message, samples.index,
            step_name="joint log",
        )  # fmt: skip
        out.append(replace(finding, lines=(int(lines[a]), int(lines[b - 1]))))
    period = 1.0 / robot.rate_hz
    for k in row_gaps(samples):
        gap = float(times[k + 1] - times[k])
        message = (
            f"rows at lines {lines[k]} and {lines[k + 1]} are {gap * 1e3:.4g} ms apart, {gap / period:.3g} controller "
            f"periods of {period * 1e3:g} ms (>= {GAP_PERIODS:g}): the stops tripped at the cycles between them are "
            "not in the log, so they are not checked"
        )
        finding = plain_finding(
            "uncertified", times, samples.poses, int(k), int(k) + 1, int(lines[k]), 0, threshold_m, message,
            samples.index, step_name="joint log",
        )  # fmt: skip
        out.append(replace(finding, lines=(int(lines[k]), int(lines[k + 1]))))
    past = _past_the_end(samples, policy)
    if past is not None:
        first = past
        last = times.size - 1
        speed = np.abs(samples.joint_velocity[last]) / lim.velocity
        fastest = int(np.argmax(speed))
        message = (
            f"the log ends in motion (leg {fastest + 1} at "
            f"{abs(samples.joint_velocity[last, fastest]) * lim.scale:.3g} "
            f"{lim.unit}/s at line {lines[last]}): the stops tripped from t = {times[first]:.3f} s on run past its "
            "end, where the log does not say the path or the state, so they are not checked"
        )
        finding = plain_finding(
            "uncertified", times, samples.poses, first, last, int(lines[first]), 0, threshold_m, message,
            samples.index, step_name="joint log",
        )  # fmt: skip
        out.append(replace(finding, lines=(int(lines[first]), int(lines[last]))))
    return out


END_REST_SHARE = 1e-3  #: a log whose last row moves slower than this share of every velocity limit ends at rest


def _past_the_end(samples: SampledTrajectory, policy: Policy) -> int | None:
    """In a log that ends in motion, the first row whose tripped stop runs past the last row:
    within the reaction time of the end, or whose path stop's advance reaches the end (the path
    stop takes the log's end as a rest point, as a programme's); None when the log ends at rest."""
    lim = samples.robot.motion_limits
    times = samples.times
    n = times.size
    if not (np.abs(samples.joint_velocity[n - 1]) > END_REST_SHARE * lim.velocity).any():
        return None
    first = max(n - 1 - policy.reaction_samples, 0)
    if "path" in policy.stop_models:
        from hexa_check.braking.path_stop import path_stops

        stops = path_stops(samples)
        duration, advance = stops.duration, stops.advance
        with np.errstate(invalid="ignore"):  # (a stop with no duration is a ``braking`` finding already)
            reaching = np.flatnonzero(np.isfinite(duration) & (times + advance >= times[n - 1] - 1e-9))
        if reaching.size:
            first = min(first, int(reaching[0]))
    return first


def replay_file(path: str, options: ValidationOptions | None = None, angle_unit: str | None = None) -> TrajectoryResult:
    """Replay the joint log ``path``; input problems (and our own bugs) give an ``error`` result."""
    try:
        return _replay_file(path, options, angle_unit)
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status=Status.ERROR, error=internal_error_line(exc, path), kind="replay")


def _replay_file(path: str, options: ValidationOptions | None, angle_unit: str | None) -> TrajectoryResult:
    from hexa_check.check import check_samples
    from hexa_check.errors import HexaCheckError
    from hexa_check.log_certificate import assumption_text
    from hexa_check.policy import policy_robot, resolve_policy
    from hexa_check.robot.loader import load_robot

    options = options or ValidationOptions()
    try:
        start = time.perf_counter()
        robot = load_robot(options.robot or "hexa")
        log = read_joint_log(path, angle_unit, prismatic=robot.prismatic)
        check_log_rate(robot, log)
        physics = None
        if (options.backend or "kinematic") == "mujoco":
            from hexa_check.physics.replay import simulate_log

            log, physics = simulate_log(robot, log)
        samples, failed = samples_from_log(robot, log)
        # (a log's poses are the platform's, from its joints: no TCP frame to report)
        policy = replace(resolve_policy(robot, samples.trajectory, options), tool=None)
        robot = policy_robot(robot, policy)
        samples = replace(samples, robot=robot)  # the policy's thresholds (the path stop reads them)
        threshold = policy.threshold_m
        more = log_findings(samples, policy)
        if physics is None:
            from hexa_check.simulation import kinematic_physics
            from hexa_check.torque_check import torque_findings

            torques, torque_list = torque_findings(robot, samples.times, samples.poses, log.lines, threshold)
            more.extend(torque_list)
            physics_json = kinematic_physics(torques)
        else:  # the simulated robot: MuJoCo's torques, tracking against the log
            from hexa_check.physics.analysis import physics_findings

            torques = None
            more.extend(physics_findings(robot, physics, samples.times, samples.poses, log.lines, threshold))
            physics_json = physics.as_json()

        def named(finding: Finding) -> Finding:  # a run over rows direct kinematics could not resolve
            window = failed[finding.start_sample : finding.end_sample + 1]
            if not window.any():
                return finding
            first = finding.start_sample + int(np.argmax(window))
            return replace(
                finding,
                message="direct kinematics failed or jumped to another assembly mode at "
                f"t = {samples.times[first]:.3f} s (log line {log.lines[first]})",
            )

        return check_samples(
            samples,
            policy,
            seconds={"sample": time.perf_counter() - start},
            more_findings=more,
            adjust=named,
            kind="replay",
            torques=torques,
            backend=options.backend or "kinematic",
            physics=physics_json,
            certificate_assumption=assumption_text(robot),
        )
    except HexaCheckError as exc:
        from hexa_check.results import error_result

        return error_result(exc, path, "replay")
