"""What a check returns: the verdict on a trajectory file and its findings (typed, SI units).

Plain data: computed by :mod:`hexa_check.check` (and simulate, replay), completed by
:mod:`hexa_check.pipeline` (escapes, proposals), read by :mod:`hexa_check.report`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.vocabulary import CAUSES as CAUSES
from hexa_check.vocabulary import STATUSES as STATUSES
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS
from hexa_check.vocabulary import Cause as Cause
from hexa_check.vocabulary import Status as Status
from hexa_check.vocabulary import StopModel as StopModel

if TYPE_CHECKING:
    from hexa_check.braking.result import BrakingResult
    from hexa_check.escape import EscapeResult
    from hexa_check.policy import Policy
    from hexa_check.proposals.propose import Proposal
    from hexa_check.robot.model import Robot
    from hexa_check.sampling import SampledTrajectory
    from hexa_check.supervisor import Event

FloatArray = NDArray[np.float64]

CAUSE_TEXT = {
    Cause.UNREACHABLE: "pose not reachable (or a leg singularity)",
    Cause.JOINT_LIMIT: "joint outside its limits",
    Cause.INDEX: "index below the stop threshold on the path",
    Cause.LIMITS: "joint velocity, acceleration or jerk beyond the motion limits",
    Cause.BRAKING: "a stop started here would not end clear",
    Cause.UNCERTIFIED: "clear at the samples, but not proven clear between them",
    Cause.TORQUE: "actuator torque beyond the motor limit",
    Cause.TRACKING: "the simulated robot does not follow the commanded motion within tolerance",
}


@dataclass(frozen=True)
class SafeTrip:
    """The last sample before a finding whose stop stays clear, and that stop (SI units)."""

    trip_s: float  #: when the stop is tripped [s]
    stop_time_s: float  #: its stopping time [s]
    stop_distance_m: float  #: its platform travel, trip to standstill [m]
    stop_pose: FloatArray  #: its standstill pose (6,) [m, rad]


@dataclass(frozen=True)
class Finding:
    """One unsafe segment of a trajectory (SI units)."""

    cause: Cause  #: why (a plain word is accepted and checked: an unknown one raises ValueError)
    start_s: float  #: first unsafe sample [s]
    end_s: float  #: last unsafe sample [s]
    start_sample: int
    end_sample: int
    start_pose: FloatArray  #: (6,) [m, rad]
    line: int  #: trajectory-file line of the step involved
    step_index: int
    lines: tuple[int, ...]  #: lines of every step the segment touches
    threshold_m: float  #: stop threshold (plus the file's margin) [m]
    index_min: float | None  #: lowest I on the path in the segment [m] (None: not evaluable)
    index_min_s: float | None  #: where [s]
    stop_index_min: float | None  #: lowest I reached by a stop started in the segment [m]
    stop_index_min_from_s: float | None  #: the trip time of that stop [s]
    safe_trip: SafeTrip | None  #: the latest safe trip before the segment (None: there is none)
    message: str
    stop_models: tuple[str, ...] = ()  #: the stop models whose stops fail in the segment (braking findings)
    file: str | None = None  #: the file of ``line`` when not the trajectory's (a samples CSV)
    step_name: str | None = None  #: the ``name:`` of the step at ``line``, if it has one

    def __post_init__(self) -> None:
        object.__setattr__(self, "cause", Cause(self.cause))

    @property
    def label(self) -> str:
        """`` (name)`` after a ``file:line`` when the step has a name, else ""."""
        return f" ({self.step_name})" if self.step_name else ""

    @property
    def models_text(self) -> str:
        """`` [path+independent stops]`` after a stop finding's message: the models that fail, else ""."""
        return f" [{'+'.join(self.stop_models)} stops]" if self.stop_models else ""

    @property
    def worst_pose_sample(self) -> int:
        """Sample to start an escape from when there is no safe trip before the segment."""
        return self.start_sample

    @property
    def latest_safe_trip_s(self) -> float | None:
        """Last sample before the segment whose stop stays clear [s] (None: none)."""
        return None if self.safe_trip is None else self.safe_trip.trip_s

    @property
    def latest_safe_stop_time_s(self) -> float | None:
        """The stopping time of that stop [s]."""
        return None if self.safe_trip is None else self.safe_trip.stop_time_s

    @property
    def latest_safe_stop_distance_m(self) -> float | None:
        """The platform travel of that stop, trip to standstill [m]."""
        return None if self.safe_trip is None else self.safe_trip.stop_distance_m

    @property
    def latest_safe_stop_pose(self) -> FloatArray | None:
        """The standstill pose of that stop (6,) [m, rad]."""
        return None if self.safe_trip is None else self.safe_trip.stop_pose


@dataclass(frozen=True)
class TrajectoryResult:
    """The verdict on one trajectory file."""

    file: str
    status: Status  #: a plain word is accepted and checked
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
    #: what the certificate assumes beyond the robot file (replay: the joints' motion between logged rows)
    certificate_assumption: str | None = None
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
    error_line: int | None = None  #: the error's line, in ``error_file`` if set, else in ``file``
    error_file: str | None = None  #: the file the error is in when not ``file`` (a samples CSV, a robot file)
    seconds: dict[str, float] = field(default_factory=dict)  #: wall time per stage [s]
    sampled: SampledTrajectory | None = field(default=None, repr=False, compare=False)
    braking: BrakingResult | None = field(default=None, repr=False, compare=False)
    policy: Policy | None = None  #: what was checked, and where each setting came from (validate)
    stop_models: tuple[str, ...] = ()  #: every stop model checked
    #: what the HTML page draws (:func:`hexa_check.report.html.page_data.with_page_data`), computed
    #: before reporting so that a worker process returns data and the page only reads it
    html_data: dict[str, Any] | None = field(default=None, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "status", Status(self.status))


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
        status=Status.UNSAFE if findings else Status.SAFE,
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


def error_result(exc: BaseException, path: str, kind: str = "validate") -> TrajectoryResult:
    """The ``error`` result of ``path`` for an input error ``exc``: its one line, and where it is
    (``error_file``: the file the line is in when not ``path``, a samples CSV or a robot file)."""
    from hexa_check.input_files import same_file

    file = getattr(exc, "file", None)
    other = None if file is None or same_file(file, path) else str(file)
    line = getattr(exc, "line", None)
    return TrajectoryResult(
        file=path, status=Status.ERROR, error=str(exc), error_line=line, error_file=other, kind=kind
    )
