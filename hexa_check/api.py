"""The Python API: the same checks as the command line, returning the typed results (SI units).

Re-exported by :mod:`hexa_check` (``hexa_check.validate(...)``); see docs/api.md. Every function
loads its heavy modules on first use.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import ArrayLike

    from hexa_check.escape import EscapeResult
    from hexa_check.results import TrajectoryResult
    from hexa_check.robot.model import Robot
    from hexa_check.sampling import SampledTrajectory
    from hexa_check.trajectory.model import Trajectory


def load_trajectory(path: str | Path) -> Trajectory:
    """A trajectory file (YAML, or ``*.ros.yaml``) in SI units; a bad file raises
    :class:`hexa_check.errors.InputError` (its ``str`` is ``file:line: what is wrong, expected what``)."""
    from hexa_check.trajectory import load_trajectory as _load

    return _load(path)


def _robot(robot: str | Robot | None, trajectory: Trajectory) -> Robot:
    from hexa_check.robot.loader import load_robot

    if robot is None:
        return load_robot(trajectory.robot_path)
    return load_robot(robot) if isinstance(robot, str) else robot


def validate(
    programme: str | Path | Trajectory,
    robot: str | Robot | None = None,
    *,
    stop_model: str | None = None,
    rate_hz: float | None = None,
    exhaustive: bool = False,
    escapes: bool = True,
    propose_dir: str | Path | None = None,
) -> TrajectoryResult:
    """What ``hexa-check validate`` checks, for one programme: its :class:`TrajectoryResult`.

    ``programme`` is a file path or a loaded :class:`Trajectory`; ``robot`` a built-in name, a
    robot file path or a :class:`Robot` (default: the programme's own). A file that cannot be
    checked gives ``status == "error"`` (never raises for bad input); ``result.findings`` are the
    unsafe segments, ``result.escapes`` / ``result.proposals`` one per finding.
    """
    from hexa_check.check import validate_trajectory
    from hexa_check.options import ValidationOptions
    from hexa_check.pipeline import validate_file

    robot_name = robot if isinstance(robot, str) else None
    options = ValidationOptions(
        robot=robot_name,
        rate_hz=rate_hz,
        stop_model=stop_model,
        exhaustive=exhaustive,
        escapes=escapes,
        propose_dir=None if propose_dir is None else str(propose_dir),
        inputs=(str(programme),) if isinstance(programme, (str, Path)) else (),
    )
    if isinstance(programme, (str, Path)) and not (robot is not None and not isinstance(robot, str)):
        return validate_file(str(programme), options)
    trajectory = programme if not isinstance(programme, (str, Path)) else load_trajectory(programme)
    model = _robot(robot, trajectory)
    result = validate_trajectory(model, trajectory, options)
    if result.policy is not None:
        from hexa_check.policy import policy_robot

        model = policy_robot(model, result.policy)  # escapes and proposals use the checked thresholds
    if result.findings and (escapes or propose_dir):
        from hexa_check.proposals.attach import attach

        result = attach(result, model, trajectory, options, validate_trajectory)
    return result


def sample(
    programme: str | Path | Trajectory, robot: str | Robot | None = None, rate_hz: float | None = None
) -> SampledTrajectory:
    """The programme sampled at the controller rate: ``times`` (N,) [s], ``poses`` (N, 6) [m, rad],
    ``joints`` (N, 6) [rad] and their rates, ``index`` (N,) [m] (as :func:`validate` samples it)."""
    from hexa_check.sampling import sample_trajectory

    trajectory = programme if not isinstance(programme, (str, Path)) else load_trajectory(programme)
    return sample_trajectory(_robot(robot, trajectory), trajectory, rate_hz)


def escape_from(
    robot: str | Robot, pose: ArrayLike, locks: tuple[str, ...] = (), rate_hz: float | None = None
) -> EscapeResult:
    """The paper's escape (eq. 19) from ``pose`` [m, rad] (6,) at rest, with the axes ``locks``
    held (out of x y z roll pitch yaw), until I >= the release threshold.

    (Not ``hexa_check.escape``: that name is the module :mod:`hexa_check.escape`, whose
    ``escape(robot, pose, locks, rate_hz)`` takes a :class:`Robot` only.)"""
    import numpy as np

    from hexa_check.escape import escape as _escape
    from hexa_check.robot.loader import load_robot

    model = load_robot(robot) if isinstance(robot, str) else robot
    return _escape(model, np.asarray(pose, dtype=np.float64), tuple(locks), rate_hz)


def simulate(
    programme: str | Path, robot: str | None = None, backend: str = "kinematic", stop_model: str | None = None
) -> TrajectoryResult:
    """What ``hexa-check simulate`` does: the programme under the online supervisor (``backend``
    ``"kinematic"`` or ``"mujoco"``); ``result.events`` are the supervisor's, ``result.log`` the
    per-cycle arrays."""
    from hexa_check.options import ValidationOptions
    from hexa_check.simulation import simulate_file

    return simulate_file(str(programme), ValidationOptions(robot=robot, backend=backend, stop_model=stop_model))


def as_dict(result: TrajectoryResult) -> dict[str, Any]:
    """A result as plain data: the trajectory entry of the JSON report (SI, lists and numbers)."""
    from hexa_check.report.json_report import trajectory_json

    return trajectory_json(result)


def as_arrays(samples: SampledTrajectory) -> dict[str, np.ndarray]:
    """A sampled programme's per-sample arrays by name (copies): times, poses, joints, index."""
    import numpy as np

    return {
        "times_s": np.array(samples.times),
        "poses": np.array(samples.poses),
        "joints_rad": np.array(samples.joints),
        "index_m": np.array(samples.index),
    }
