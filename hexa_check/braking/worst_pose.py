"""The pose where one stop comes closest to the singular region (what a braking finding's map slices go through).

The stop is computed again as the braking check follows it (Ruckig or the path stop, direct
kinematics every controller cycle), and I is evaluated at each of its poses.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.errors import SolverError
from hexa_check.kinematics.direct import direct_sequences
from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class StopWorstPose:
    """The lowest-I pose of one stop."""

    model: str  #: the stop model that reaches it
    pose: FloatArray  #: (6,) [m, rad]
    index: float  #: I there [m]
    into_s: float  #: time into the stop [s]


def follow_stop(samples: SampledTrajectory, model: str, sample: int) -> tuple[FloatArray, FloatArray] | None:
    """Times into the stop [s] and poses (M, 6) of the ``model`` stop that begins at ``sample``, every
    controller cycle (Ruckig, or the path stop along the programme; direct kinematics warm-started
    from the trip pose); None when the stop cannot be computed."""
    robot = samples.robot
    try:
        if model == "path":
            from hexa_check.braking.path_stop import path_stop_at

            path = path_stop_at(samples, sample, samples.period_s)
        else:
            path = RuckigStopper(robot.braking_limits, model).stop(
                samples.joints[sample],
                samples.joint_velocity[sample],
                samples.joint_acceleration[sample],
                samples.period_s,
            )
    except SolverError:
        return None
    restart = np.zeros(path.times.size, dtype=np.bool_)
    restart[0] = True
    guesses = np.repeat(samples.poses[sample][None, :], path.times.size, axis=0)
    solution = direct_sequences(robot, path.joints, guesses, restart, jump_m=0.05)
    return np.asarray(path.times, dtype=np.float64), np.asarray(solution.poses, dtype=np.float64)


def stop_worst_pose(samples: SampledTrajectory, models: tuple[str, ...], sample: int) -> StopWorstPose | None:
    """The lowest-I pose over the stops of ``models`` that begin at ``sample`` (None: none resolves)."""
    from hexa_check.index.measure import singularity_index

    best: StopWorstPose | None = None
    for model in models:
        followed = follow_stop(samples, model, sample)
        if followed is None:
            continue
        times, poses = followed
        index = singularity_index(samples.robot, poses)
        if not np.isfinite(index).any():
            continue
        k = int(np.nanargmin(index))
        if best is None or index[k] < best.index:
            best = StopWorstPose(model, poses[k].copy(), float(index[k]), float(times[k]))
    return best
