"""Why a stop fails by a joint limit: which joint, by how much (for the finding's message).

The stop from one sample is computed again exactly as the braking check follows it (Ruckig,
direct kinematics every controller cycle, leg limits at each pose), and its largest excursion
beyond an active range or a passive cone is reported.
"""

from __future__ import annotations

from hexa_check.braking.worst_pose import follow_stop
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.limit_text import LimitExcess, worst_excess
from hexa_check.sampling import SampledTrajectory


def stop_excess(samples: SampledTrajectory, model: str, sample: int) -> tuple[LimitExcess, float] | None:
    """The worst joint-limit excursion of the stop from ``sample`` and its time into the stop [s];
    None when the stop stays within every limit (or cannot be computed)."""
    followed = follow_stop(samples, model, sample)
    if followed is None:
        return None
    times, poses = followed
    robot = samples.robot
    found = worst_excess(robot, leg_limits(robot, poses))
    if found is None:
        return None
    return found, float(times[found.row])
