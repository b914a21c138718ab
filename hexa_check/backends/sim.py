"""The simulated Hexa: ideal position tracking, one setpoint per controller cycle.

The drives are assumed to follow the (already jerk-limited) setpoints exactly, which is what
the supervisor's decisions depend on; measurement noise and tracking lag can be added here
without changing anything else.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


class SimBackend:
    """A backend whose measured joints are the commanded ones."""

    name = "sim"
    max_settle_cycles = 0  #: the setpoints are followed exactly: at rest when they are

    def __init__(self, period_s: float):
        self.period_s = period_s
        self._joints = np.full(6, np.nan)

    def start(self, joints: FloatArray) -> FloatArray:
        """Begin at rest at ``joints`` [rad]."""
        self._joints = np.array(joints, dtype=float)
        return self._joints.copy()

    def cycle(self, setpoint: FloatArray) -> FloatArray:
        """Follow ``setpoint`` [rad] exactly."""
        self._joints = np.array(setpoint, dtype=float)
        return self._joints.copy()

    def moving(self) -> bool:
        """Never: the joints are the setpoints."""
        return False

    def close(self) -> None:
        """Nothing to release in simulation."""
