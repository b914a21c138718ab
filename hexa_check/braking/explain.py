"""Why a stop fails by a joint limit: which joint, by how much (for the finding's message).

The stop from one sample is computed again exactly as the braking check follows it (Ruckig,
direct kinematics every controller cycle, leg limits at each pose), and its largest excursion
beyond an active range or a passive cone is reported.
"""

from __future__ import annotations

import numpy as np

from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.errors import SolverError
from hexa_check.kinematics.direct import direct_sequences
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.limit_text import LimitExcess, worst_excess
from hexa_check.sampling import SampledTrajectory


def stop_excess(samples: SampledTrajectory, model: str, sample: int) -> tuple[LimitExcess, float] | None:
    """The worst joint-limit excursion of the stop from ``sample`` and its time into the stop [s];
    None when the stop stays within every limit (or cannot be computed)."""
    robot = samples.robot
    stopper = RuckigStopper(robot.braking_limits, model)
    try:
        path = stopper.stop(
            samples.joints[sample], samples.joint_velocity[sample], samples.joint_acceleration[sample], samples.period_s
        )
    except SolverError:
        return None
    restart = np.zeros(path.times.size, dtype=np.bool_)
    restart[0] = True
    guesses = np.repeat(samples.poses[sample][None, :], path.times.size, axis=0)
    solution = direct_sequences(robot, path.joints, guesses, restart, jump_m=0.05)
    found = worst_excess(robot, leg_limits(robot, solution.poses))
    if found is None:
        return None
    return found, float(path.times[found.row])
