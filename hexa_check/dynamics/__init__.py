"""Dynamics of the Hexa: actuator torques from a closed-loop rigid-body model (Pinocchio).

Pinocchio is imported inside the functions that need it (STYLE.md, "Habits").
"""

from hexa_check.dynamics.torques import (
    GRAVITY_BASE,
    TorqueResult,
    actuator_torques,
    sampled_torques,
    torque_summary,
)

__all__ = ["GRAVITY_BASE", "TorqueResult", "actuator_torques", "sampled_torques", "torque_summary"]
