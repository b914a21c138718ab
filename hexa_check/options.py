"""The options of a run (the CLI's flags and the project configuration), read by the policy."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

if TYPE_CHECKING:
    from hexa_check.config import Config
    from hexa_check.results import TrajectoryResult
    from hexa_check.robot.model import Robot
    from hexa_check.trajectory.model import Trajectory


@dataclass(frozen=True)
class ValidationOptions:
    """What to check and how; None means "from the trajectory file, else the robot"."""

    robot: str | None = None  #: robot name or path overriding the file's
    rate_hz: float | None = None  #: ``--rate`` [Hz]; a whole multiple of the robot's controller rate
    stop_model: str | None = None  #: ``--stop-model``: check only these ("a+b"); dropping one is a warning
    exhaustive: bool = False  #: follow every stop cycle by cycle (no screen)
    escapes: bool = True  #: compute the escape of every finding
    propose_dir: str | None = None  #: write an adjusted trajectory per unsafe input here
    locks: tuple[str, ...] | None = None  #: escape locks overriding the file's and the robot's
    inputs: tuple[str, ...] = ()  #: every input of the run (a proposal never overwrites one)
    config: Config | None = None  #: project configuration (may raise thresholds, add stop models)
    stop_threshold_m: float | None = None  #: ``--stop-threshold`` [m] (below the robot's: a policy warning)
    release_threshold_m: float | None = None  #: ``--release-threshold`` [m]
    backend: str | None = None  #: simulate/replay: "kinematic" (default) or "mujoco" (physics)


class Validator(Protocol):
    """The check a proposal re-runs on its candidates (:func:`hexa_check.check.validate_trajectory`)."""

    def __call__(
        self, robot: Robot, trajectory: Trajectory, options: ValidationOptions | None = None
    ) -> TrajectoryResult: ...
