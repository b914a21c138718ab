"""Timing of one linear move within the programmed speed or duration and the joint limits.

The path parameter s follows a jerk-limited rest-to-rest profile (Ruckig). Its caps come from
the programme (speed / length, angular speed / angle) and from the joints: with q' = dq/ds,
q'' and q''' sampled along the path, |q_dot| = |q'| s_dot, |q_ddot| <= |q''| s_dot^2 + |q'| s_ddot
and |q_dddot| <= |q'''| s_dot^3 + 3 |q''| s_dot s_ddot + |q'| s_dddot must stay inside the motion
limits; a fifth of the acceleration and jerk budgets is kept for the path's own rate changes. A
programmed speed or duration the joints cannot honour is reported, and the move is timed at
what the robot can do.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hexa_check.errors import InputError, SolverError
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.model import AxisLimits, Robot
from hexa_check.timing.path import LinearPath
from hexa_check.timing.profile import PathProfile, rest_to_rest
from hexa_check.trajectory.model import FloatArray, Step

GRID_STEP_M = 1e-3  #: path grid for the joint-derivative bounds: 1 mm ...
GRID_STEP_RAD = np.radians(0.5)  #: ... or 0.5 deg, whichever is finer
RESERVE = 0.8  #: share of the acceleration / jerk budget the cruise may use
MAX_MOVE_S = 86_400.0  #: a move timed by its speed may last at most a day, as an explicit duration [s]


@dataclass(frozen=True)
class MoveTiming:
    """A timed linear move: its profile and what kept it from the programmed timing."""

    profile: PathProfile
    programmed_duration_s: float | None  #: the duration the programme asks for, if it fixes one
    limit_messages: tuple[str, ...]  #: why the programme cannot be followed as written (empty: it can)


def time_linear_move(
    robot: Robot, path: LinearPath, step: Step, step_file: str | None = None, tool: FloatArray | None = None
) -> MoveTiming:
    """Time ``step`` (a linear move along ``path``) for ``robot``; ``step_file`` names it in errors;
    ``tool``: the TCP in the platform frame [m, rad] (6,) when ``path`` is the TCP's (the joints
    are then those of the platform poses it implies)."""
    length, angle = path.length_m, path.angle_rad
    programmed = np.inf
    if step.speed_mps is not None and length > 0:
        programmed = min(programmed, step.speed_mps / length)
    if step.angular_speed_rps is not None and angle > 0:
        programmed = min(programmed, step.angular_speed_rps / angle)
    duration = step.duration_s if step.speed_mps is None and step.angular_speed_rps is None else None
    if duration is not None and length == 0 and angle == 0:
        return MoveTiming(rest_to_rest(2.0 / duration, 8.0 / duration**2, 64.0 / duration**3, duration), duration, ())
    n = int(np.clip(np.ceil(max(length / GRID_STEP_M, angle / GRID_STEP_RAD)), 50, 4000)) + 1
    s = np.linspace(0.0, 1.0, n)
    poses = path.poses(s)
    if tool is not None:
        from hexa_check.kinematics.tool import tcp_to_platform

        poses = tcp_to_platform(poses, tool)
    q = leg_limits(robot, poses).joints
    messages: list[str] = []
    if not np.all(np.isfinite(q)):
        # unreachable on the way: time by the programme alone; sampling reports the poses
        nominal = duration if duration is not None else 1.0 / programmed
        return MoveTiming(rest_to_rest(2.0 / nominal, 8.0 / nominal**2, 64.0 / nominal**3, nominal), duration, ())
    q = np.unwrap(q, axis=0)
    d1 = np.abs(np.gradient(q, s, axis=0)).max(axis=0) * 1.02 + 1e-12
    d2 = np.abs(np.gradient(np.gradient(q, s, axis=0), s, axis=0)).max(axis=0) * 1.05 + 1e-12
    d3 = np.abs(np.gradient(np.gradient(np.gradient(q, s, axis=0), s, axis=0), s, axis=0)).max(axis=0) * 1.1 + 1e-12
    lim = robot.motion_limits
    s_dot = min(
        programmed, float(np.min(lim.velocity / d1)) * 0.999, float(np.min(np.sqrt(RESERVE * lim.acceleration / d2)))
    )
    for _ in range(200):
        s_ddot = float(np.min((lim.acceleration - d2 * s_dot**2) / d1))
        s_dddot = float(np.min((lim.jerk - d3 * s_dot**3 - 3.0 * d2 * s_dot * s_ddot) / d1))
        if s_ddot > 0 and s_dddot > (1.0 - RESERVE) * float(np.min(lim.jerk / d1)):
            break
        s_dot *= 0.95
    if programmed < np.inf and s_dot < programmed * (1.0 - 1e-9):
        messages.append(
            f"programmed speed needs {_binding_text(lim, d1, d2, d3, programmed)}; "
            f"the robot can follow this path at {s_dot / programmed * 100:.0f}% of that speed"
        )
    if 1.0 / s_dot > MAX_MOVE_S:
        raise InputError(
            f"this move would take {1.0 / s_dot:.3g} s at the programmed speed, expected at most {MAX_MOVE_S:.0f} s "
            "(a speed in the wrong units?)",
            step_file,
            step.line,
        )
    try:
        profile = rest_to_rest(s_dot, s_ddot, s_dddot, duration)
    except SolverError as exc:
        raise InputError(f"this move cannot be timed: {exc}", step_file, step.line) from None
    if duration is not None and profile.duration_s > duration * (1.0 + 1e-9) + 1e-9:
        messages.append(
            f"duration {duration:g} s is too short: within the joint limits this move takes {profile.duration_s:.3f} s"
        )
    return MoveTiming(profile, duration, tuple(messages))


def _binding_text(lim: AxisLimits, d1: FloatArray, d2: FloatArray, d3: FloatArray, s_dot: float) -> str:
    """Which joint limit the path rate ``s_dot`` [1/s] breaks: the leg, the quantity, its value and limit.

    Velocity |q'| s_dot; else acceleration |q''| s_dot^2 from the path's curvature alone, against
    the share RESERVE of the limit a path at speed may use; else the jerk
    |q'''| s_dot^3 + 3 |q''| s_dot s_ddot (s_ddot: what the acceleration limit leaves).
    """
    velocity = d1 * s_dot
    if (velocity > lim.velocity * 0.999).any():
        j = int(np.argmax(velocity / lim.velocity))
        return (
            f"leg {j + 1} at {velocity[j] * lim.scale:.0f} {lim.unit}/s "
            f"(limit {lim.velocity[j] * lim.scale:.0f} {lim.unit}/s)"
        )
    curvature = d2 * s_dot**2
    if (curvature > RESERVE * lim.acceleration).any():
        j = int(np.argmax(curvature / lim.acceleration))
        budget = RESERVE * lim.acceleration[j]
        return (
            f"leg {j + 1} at {curvature[j] * lim.scale:.0f} {lim.unit}/s^2 acceleration "
            "from the path's curvature alone "
            f"(limit {budget * lim.scale:.0f} {lim.unit}/s^2 at speed: {RESERVE * 100:.0f}% of "
            f"{lim.acceleration[j] * lim.scale:.0f} {lim.unit}/s^2, the rest kept for speed changes)"
        )
    s_ddot = max(0.0, float(np.min((lim.acceleration - curvature) / d1)))
    jerk = d3 * s_dot**3 + 3.0 * d2 * s_dot * s_ddot
    j = int(np.argmax(jerk / lim.jerk))
    budget = RESERVE * lim.jerk[j]
    return (
        f"leg {j + 1} at {jerk[j] * lim.scale:.0f} {lim.unit}/s^3 jerk from the path's shape at that speed "
        f"(limit {budget * lim.scale:.0f} {lim.unit}/s^3 at speed: {RESERVE * 100:.0f}% of "
        f"{lim.jerk[j] * lim.scale:.0f} {lim.unit}/s^3, the rest kept for speed changes)"
    )
