"""Validate one trajectory file: load, sample, check braking, find unsafe segments.

Everything that cannot be evaluated ends as a finding or an ``error`` result, never as safe.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

import numpy as np

from hexa_check.errors import HexaCheckError, InputError
from hexa_check.findings import Finding

if TYPE_CHECKING:
    from hexa_check.braking.check import BrakingResult
    from hexa_check.escape import EscapeResult
    from hexa_check.policy import Policy
    from hexa_check.proposals.propose import Proposal
    from hexa_check.robot.model import Robot
    from hexa_check.sampling import SampledTrajectory
    from hexa_check.supervisor import Event
    from hexa_check.trajectory.model import Trajectory

STATUSES = ("safe", "unsafe", "error")


@dataclass(frozen=True)
class ValidationOptions:
    """What to check and how; None means "from the trajectory file, else the robot"."""

    robot: str | None = None  #: robot name or path overriding the file's
    rate_hz: float | None = None  #: ``--rate`` [Hz]; never below the robot's controller rate
    stop_model: str | None = None  #: ``--stop-model``: check only these ("a+b"); dropping one is a warning
    exhaustive: bool = False  #: follow every stop cycle by cycle (no screen)
    escapes: bool = True  #: compute the escape of every finding
    propose_dir: str | None = None  #: write an adjusted trajectory per unsafe input here
    locks: tuple[str, ...] | None = None  #: escape locks overriding the file's and the robot's
    inputs: tuple[str, ...] = ()  #: every input of the run (a proposal never overwrites one)
    config: object | None = None  #: project configuration (may raise thresholds, add stop models)
    stop_threshold_m: float | None = None  #: ``--stop-threshold`` [m] (below the robot's: a policy warning)
    release_threshold_m: float | None = None  #: ``--release-threshold`` [m]
    backend: str | None = None  #: simulate/replay: "kinematic" (default) or "mujoco" (physics)


@dataclass(frozen=True)
class TrajectoryResult:
    """The verdict on one trajectory file."""

    file: str
    status: str  #: "safe", "unsafe" or "error"
    name: str = ""
    robot: str = ""  #: the robot file's path, or ``builtin:NAME``
    robot_sha256: str = ""  #: SHA-256 of the robot file
    samples: int = 0
    rate_hz: float = 0.0
    duration_s: float = 0.0
    index_min: float | None = None  #: lowest I on the path [m]
    index_min_s: float | None = None
    stop_threshold_m: float = 0.0
    release_threshold_m: float = 0.0
    stop_model: str = "independent"
    certified: bool | None = None  #: the proven bounds clear every criterion between samples and through every stop
    certified_margin_m: float | None = None  #: smallest proven I (path and stops) minus the stop threshold [m]
    findings: tuple[Finding, ...] = ()
    escapes: tuple[EscapeResult | None, ...] = ()  #: escape per finding (None: not computed)
    proposals: tuple[Proposal | None, ...] = ()  #: proposal per finding (empty without --propose)
    proposal_file: str | None = None  #: the adjusted trajectory written
    proposal_status: str | None = None  #: its own validation status
    events: tuple[Event, ...] = ()  #: supervisor events (simulate)
    log: dict[str, np.ndarray] | None = field(default=None, repr=False, compare=False)  #: per-cycle log (simulate)
    kind: str = "validate"  #: "validate", "simulate" or "replay"
    torques: dict[str, object] | None = None  #: torque summary (simulate, replay; robots with masses)
    backend: str = "kinematic"  #: simulate, replay: "kinematic" or "mujoco"
    physics: dict[str, object] | None = None  #: simulate, replay: tracking, closure, torque peaks, the real stop
    error: str | None = None  #: one line, for status "error"
    error_line: int | None = None
    seconds: dict[str, float] = field(default_factory=dict)  #: wall time per stage [s]
    sampled: SampledTrajectory | None = field(default=None, repr=False, compare=False)
    braking: BrakingResult | None = field(default=None, repr=False, compare=False)
    policy: Policy | None = None  #: what was checked, and where each setting came from (validate)
    stop_models: tuple[str, ...] = ()  #: every stop model checked


def checked_result(
    file: str,
    name: str,
    robot: Robot,
    times: np.ndarray,
    index: np.ndarray,
    rate_hz: float,
    threshold_m: float,
    findings: tuple[Finding, ...],
    **details: Any,
) -> TrajectoryResult:
    """The verdict on a checked trajectory: unsafe with any finding, with the summary every command reports.

    ``times`` [s] and ``index`` [m] are what was checked (samples, or the simulated cycles);
    ``details`` are the remaining :class:`TrajectoryResult` fields.
    """
    index_min, index_min_s = lowest_index(index, times)
    return TrajectoryResult(
        file=file,
        status="unsafe" if findings else "safe",
        name=name,
        robot=robot.file,
        robot_sha256=robot.sha256,
        samples=int(times.size),
        rate_hz=rate_hz,
        duration_s=float(times[-1]) if times.size else 0.0,
        index_min=index_min,
        index_min_s=index_min_s,
        stop_threshold_m=threshold_m,
        release_threshold_m=robot.release_threshold_m,
        findings=findings,
        **details,
    )


def lowest_index(index: np.ndarray, times: np.ndarray) -> tuple[float | None, float | None]:
    """The lowest finite I [m] and its time [s] (None, None when no sample is evaluable)."""
    if not np.isfinite(index).any():
        return None, None
    worst = int(np.nanargmin(index))
    return float(index[worst]), float(times[worst])


def validate_file(path: str, options: ValidationOptions | None = None) -> TrajectoryResult:
    """Validate the trajectory file ``path``; input problems give an ``error`` result."""
    options = options or ValidationOptions()
    try:
        return _validate(path, options)
    except HexaCheckError as exc:
        line = getattr(exc, "line", None)
        return TrajectoryResult(file=path, status="error", error=str(exc), error_line=line)
    except Exception as exc:  # our bug: this file is an error, the others are still checked
        from hexa_check.errors import internal_error_line

        return TrajectoryResult(file=path, status="error", error=internal_error_line(exc, path))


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

        result = attach(result, robot, trajectory, options)
    return result


def _check_start_units(robot: Robot, trajectory: Trajectory) -> None:
    """A start out of reach that other units would reach is a unit slip: an error at the start line."""
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import solve_legs
    from hexa_check.kinematics.tool import tcp_to_platform
    from hexa_check.sampling import effective_tool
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


def validate_trajectory(
    robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None
) -> TrajectoryResult:
    """Sample ``trajectory`` for ``robot``, check braking from every sample, find unsafe segments.

    The policy (:func:`hexa_check.policy.resolve_policy`) sets the rate, the thresholds, the
    stop models (each checked; a sample is unsafe if any model's stop fails) and the reaction
    time (:func:`hexa_check.braking.reaction.with_reaction`).
    """
    from hexa_check.braking.check import check_braking
    from hexa_check.braking.combine import combine_stops, failing_models
    from hexa_check.braking.reaction import with_reaction
    from hexa_check.certification import certified_margin, certify_path, is_certified
    from hexa_check.findings import find_segments
    from hexa_check.policy import policy_robot, resolve_policy
    from hexa_check.sampling import sample_trajectory

    options = options or ValidationOptions()
    policy = resolve_policy(robot, trajectory, options)
    robot = policy_robot(robot, policy)
    clock = [time.perf_counter()]
    samples = sample_trajectory(robot, trajectory, policy.rate_hz)
    clock.append(time.perf_counter())
    threshold = policy.threshold_m
    per_model = [
        with_reaction(
            check_braking(samples, model, exhaustive=policy.exhaustive), samples, threshold, policy.reaction_samples
        )
        for model in policy.stop_models
    ]
    braking, _ = combine_stops(per_model)
    clock.append(time.perf_counter())
    certificate = certify_path(samples, threshold)
    margin = certified_margin(certificate, braking.index_bound, threshold)
    clock.append(time.perf_counter())
    stop_causes = ("braking", "uncertified")  # findings of stops: name the models that fail
    findings = tuple(
        replace(f, stop_models=failing_models(per_model, f.start_sample, f.end_sample)) if f.cause in stop_causes else f
        for f in find_segments(samples, braking, threshold, certificate)
    )
    return checked_result(
        trajectory.file,
        trajectory.name,
        robot,
        samples.times,
        samples.index,
        samples.rate_hz,
        threshold,
        findings,
        stop_model="+".join(policy.stop_models),
        stop_models=policy.stop_models,
        policy=policy,
        certified=is_certified(certificate, margin) and not findings,
        certified_margin_m=margin,
        seconds={"sample": clock[1] - clock[0], "braking": clock[2] - clock[1], "certify": clock[3] - clock[2]},
        sampled=samples,
        braking=braking,
    )
