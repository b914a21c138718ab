"""What the braking check returns: a stop from every sample, and why each is unsafe (STOP_*).

Shared by every stop model's check (:mod:`hexa_check.braking.check`,
:mod:`hexa_check.braking.path_check`) and by what reads them (findings, reaction, combine).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

FOLLOW_ROWS = 2_048  #: stops followed cycle by cycle at once (every stop model)

STOP_CLEAR = 0
STOP_INDEX = 1  #: the index falls below the stop threshold during the stop
STOP_JOINT_LIMIT = 2  #: a joint leaves its range (or a passive joint its cone) during the stop
STOP_UNREACHABLE = 3  #: direct kinematics fails or jumps branch during the stop
STOP_UNCERTIFIED = 4  #: every cycle clears, but no proven bound between the cycles does
STOP_NO_STOP = 5  #: no stop of the model keeps the braking limits from this state (path stops)

STOP_REASON_TEXT = {
    STOP_CLEAR: "clear",
    STOP_INDEX: "index below the stop threshold during the stop",
    STOP_JOINT_LIMIT: "a joint leaves its limits during the stop",
    STOP_UNREACHABLE: "the platform pose during the stop cannot be resolved",
    STOP_UNCERTIFIED: "the stop clears at every cycle but is not proven clear between them",
    STOP_NO_STOP: "no stop along the path keeps the braking limits from this state",
}


@dataclass(frozen=True)
class BrakingResult:
    """A stop from every sample. Arrays have one row per sample of the sampled trajectory."""

    model: str  #: "independent", "phase" or "path"
    duration_s: FloatArray  #: (N,) stop duration [s]
    #: (N, 6) [rad] at standstill; None once the reaction time is applied (check.check_samples):
    #: only the travel from the trip pose reads it
    end_joints: FloatArray | None
    end_poses: FloatArray  #: (N, 6) [m, rad] at standstill
    end_index: FloatArray  #: (N,) [m], I at ``end_poses``
    index_min: FloatArray  #: (N,) lowest I during the stop [m]: exact where ``evaluated``
    index_min_time_s: FloatArray  #: (N,) time into the stop of that minimum [s] (evaluated rows)
    evaluated: NDArray[np.bool_]  #: (N,) the stop was followed cycle by cycle
    reason: NDArray[np.int8]  #: (N,) STOP_* per sample
    distance_m: FloatArray  #: (N,) straight-line platform travel from trip to standstill [m]
    joint_travel_rad: FloatArray  #: (N,) largest joint travel during the stop [rad]
    index_bound: FloatArray  #: (N,) proven lower bound of I over the whole stop [m] (-inf: none)
    #: (N,) the sample each row's stop begins at (None: its own sample; a reaction time shifts it)
    stop_start: NDArray[np.intp] | None = None

    @property
    def safe(self) -> NDArray[np.bool_]:
        """Samples from which a stop stays clear, (N,)."""
        return self.reason == STOP_CLEAR


def empty_result(model: str, n: int) -> BrakingResult:
    """A result with its (N,) and (N, 6) arrays allocated, to be filled chunk by chunk."""
    return BrakingResult(
        model=model,
        duration_s=np.empty(n),
        end_joints=np.empty((n, 6)),
        end_poses=np.empty((n, 6)),
        end_index=np.empty(n),
        index_min=np.empty(n),
        index_min_time_s=np.zeros(n),
        evaluated=np.empty(n, dtype=np.bool_),
        reason=np.full(n, STOP_CLEAR, dtype=np.int8),
        distance_m=np.empty(n),
        joint_travel_rad=np.empty(n),
        index_bound=np.empty(n),
    )
