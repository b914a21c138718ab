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
    rate_hz: float | None = None
    stop_model: str | None = None  #: "independent" (default) or "phase"
    exhaustive: bool = False  #: follow every stop cycle by cycle (no screen)
    escapes: bool = True  #: compute the escape of every finding
    propose_dir: str | None = None  #: write an adjusted trajectory per unsafe input here
    locks: tuple[str, ...] | None = None  #: escape locks overriding the file's and the robot's
    inputs: tuple[str, ...] = ()  #: every input of the run (a proposal never overwrites one)
    config: object | None = None  #: project configuration (thresholds override the robot's)


@dataclass(frozen=True)
class TrajectoryResult:
    """The verdict on one trajectory file."""

    file: str
    status: str  #: "safe", "unsafe" or "error"
    name: str = ""
    robot: str = ""
    samples: int = 0
    rate_hz: float = 0.0
    duration_s: float = 0.0
    index_min: float | None = None  #: lowest I on the path [m]
    index_min_s: float | None = None
    stop_threshold_m: float = 0.0
    release_threshold_m: float = 0.0
    stop_model: str = "independent"
    findings: tuple[Finding, ...] = ()
    escapes: tuple[EscapeResult | None, ...] = ()  #: escape per finding (None: not computed)
    proposals: tuple[Proposal | None, ...] = ()  #: proposal per finding (empty without --propose)
    proposal_file: str | None = None  #: the adjusted trajectory written
    proposal_status: str | None = None  #: its own validation status
    events: tuple[Event, ...] = ()  #: supervisor events (simulate)
    log: dict[str, np.ndarray] | None = field(default=None, repr=False, compare=False)  #: per-cycle log (simulate)
    kind: str = "validate"  #: "validate", "simulate" or "replay"
    torques: dict[str, object] | None = None  #: torque summary (simulate, replay; robots with masses)
    error: str | None = None  #: one line, for status "error"
    error_line: int | None = None
    seconds: dict[str, float] = field(default_factory=dict)  #: wall time per stage [s]
    sampled: SampledTrajectory | None = field(default=None, repr=False, compare=False)
    braking: BrakingResult | None = field(default=None, repr=False, compare=False)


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
        robot=robot.name,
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
    trajectory = load_trajectory(path)
    robot = load_robot(options.robot or trajectory.robot_path)
    if options.config is not None:
        from hexa_check.config import apply_thresholds

        robot = apply_thresholds(robot, options.config)  # type: ignore[arg-type]
    result = validate_trajectory(robot, trajectory, options)
    seconds = {"load": time.perf_counter() - start - sum(result.seconds.values()), **result.seconds}
    result = replace(result, file=path, seconds=seconds)
    if result.findings and (options.escapes or options.propose_dir):
        from hexa_check.proposals.attach import attach

        result = attach(result, robot, trajectory, options)
    return result


def validate_trajectory(
    robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None
) -> TrajectoryResult:
    """Sample ``trajectory`` for ``robot``, check braking from every sample, find unsafe segments."""
    from hexa_check.braking.check import check_braking
    from hexa_check.findings import find_segments
    from hexa_check.sampling import sample_trajectory

    options = options or ValidationOptions()
    clock = [time.perf_counter()]
    samples = sample_trajectory(robot, trajectory, options.rate_hz)
    clock.append(time.perf_counter())
    model = options.stop_model or trajectory.stop_model or "independent"
    if model == "path":
        raise InputError(
            "stop model 'path' is not available yet, expected independent or phase",
            trajectory.file,
            trajectory.lines.get("stop_model"),
        )
    braking = check_braking(samples, model, exhaustive=options.exhaustive)
    clock.append(time.perf_counter())
    threshold = robot.stop_threshold_m + (trajectory.margin_m or 0.0)
    findings = tuple(find_segments(samples, braking, threshold))
    return checked_result(
        trajectory.file,
        trajectory.name,
        robot,
        samples.times,
        samples.index,
        samples.rate_hz,
        threshold,
        findings,
        stop_model=model,
        seconds={"sample": clock[1] - clock[0], "braking": clock[2] - clock[1]},
        sampled=samples,
        braking=braking,
    )
