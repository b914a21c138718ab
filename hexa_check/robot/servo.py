"""Position-servo parameters of the arm drives (``actuators.servo`` in the robot file), for physics backends.

The servo law on each active joint is a PD on the interpolated setpoint plus a model-based torque
feed-forward (the closed-loop inverse dynamics of the reference acceleration, gravity included,
as controllers of parallel robots use): tau = clamp(tau_ff + kp (q_ref - q) + kd (qd_ref - qd),
-tau_max, tau_max), with tau_max from ``actuators.torque``; ``feedforward: false`` drops tau_ff.
The defaults are our choice for the built-in robot (0.3 m arms, 30 N m):
kp = 3000 N m/rad holds the static gravity load (about 2 N m) within 0.7 mrad (0.2 mm at the
elbow); kd = 30 N m s/rad damps the arm (about 0.02 kg m^2 about its drive axis with its share
of rod and platform) at about critical damping, sqrt(kp / J) = 390 rad/s.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from hexa_check.errors import InputError

DEFAULT_STIFFNESS_NM_PER_RAD = 3000.0
DEFAULT_DAMPING_NMS_PER_RAD = 30.0
#: Prismatic drives (6-UPS, 6-PUS): kp [N/m] and kd [N s/m], our choice for the built-in hexapods
#: (see :func:`prismatic_servo`).
DEFAULT_STIFFNESS_N_PER_M = 2.0e5
DEFAULT_DAMPING_NS_PER_M = 2.0e3
#: Platform tracking error [m] beyond which a physics run reports a ``tracking`` finding.
DEFAULT_TRACKING_TOLERANCE_M = 0.001


@dataclass(frozen=True)
class Servo:
    """PD position servo of every arm drive (SI)."""

    stiffness: float = DEFAULT_STIFFNESS_NM_PER_RAD  #: kp [N m/rad]
    damping: float = DEFAULT_DAMPING_NMS_PER_RAD  #: kd [N m s/rad], on the velocity error
    tracking_tolerance_m: float = DEFAULT_TRACKING_TOLERANCE_M  #: platform position error allowed [m]
    feedforward: bool = True  #: add the model's torque feed-forward to the PD


def prismatic_servo() -> Servo:
    """The default servo of a prismatic drive: kp 2e5 N/m holds a 100 N leg load within 0.5 mm
    without the feed-forward (with it, within the model's error); kd 2e3 N s/m damps a leg carrying
    about 5 kg of its share of platform and payload at about critical damping (2 sqrt(kp m) = 2e3).
    Stable with the 0.25 ms physics step: sqrt(kp / m) dt = 0.05, far below 2."""
    return Servo(DEFAULT_STIFFNESS_N_PER_M, DEFAULT_DAMPING_NS_PER_M)


def parse_servo(actuators: Any, length_to_m: float, file: str, prismatic: bool = False) -> Servo:
    """``actuators.servo`` of a robot file: {stiffness [N m/rad; N/m when ``prismatic``], damping
    [N m s/rad; N s/m], tracking_tolerance [file length unit], feedforward [bool]}, each optional;
    defaults when the block is absent (:class:`Servo`'s, or :func:`prismatic_servo`'s)."""
    from hexa_check.yaml_source import check_keys, get_number, line_of, require_mapping

    default = prismatic_servo() if prismatic else Servo()
    if "servo" not in actuators:
        return default
    block = require_mapping(actuators["servo"], "actuators.servo", file, line_of(actuators, "servo"))
    keys = ["stiffness", "damping", "tracking_tolerance", "feedforward"]
    check_keys(block, "actuators.servo", required=[], optional=keys)
    stiffness = get_number(block, "stiffness", "actuators.servo", minimum=0, strict_min=True,
                           default=default.stiffness)  # fmt: skip
    damping = get_number(block, "damping", "actuators.servo", minimum=0, default=default.damping)
    tolerance = get_number(block, "tracking_tolerance", "actuators.servo", minimum=0, strict_min=True,
                           default=DEFAULT_TRACKING_TOLERANCE_M / length_to_m)  # fmt: skip
    feedforward = block.get("feedforward", True)
    if not isinstance(feedforward, bool):
        raise InputError(
            f"actuators.servo.feedforward: expected true or false, got {feedforward!r}",
            file,
            line_of(block, "feedforward"),
        )
    return Servo(float(stiffness), float(damping), float(tolerance) * length_to_m, feedforward)
