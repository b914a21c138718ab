"""The backend interface: what the online supervisor needs from a robot, simulated or real.

A backend runs at the controller rate. Each cycle the supervisor sends joint setpoints and
reads back the measured joint angles; nothing else crosses the interface, so a real
controller can be plugged in without touching validation or the supervisor.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


class Backend(Protocol):
    """A robot that follows joint setpoints at a fixed controller period."""

    name: str
    period_s: float  #: controller period [s]
    max_settle_cycles: int  #: cycles the supervisor waits for standstill after a stop (0: none)

    def start(self, joints: FloatArray) -> FloatArray:
        """Begin at rest at ``joints`` (6,) [rad]; return the measured joints."""

    def cycle(self, setpoint: FloatArray) -> FloatArray:
        """Send one cycle's joint setpoint (6,) [rad]; return the measured joints (6,) [rad]."""

    def moving(self) -> bool:
        """Whether the robot still moves although its setpoints have come to rest (standstill monitor)."""

    def close(self) -> None:
        """Release the robot (power stays as the controller decides)."""
