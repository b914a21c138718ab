"""The paper's escape (section 5, eq. 19): drive the platform out along the gradient of I.

Each controller cycle the commanded pose rate points along grad I with the locked components
zeroed (paper: lock z when objects lie under the tool), scaled so that neither the linear
speed [m/s] nor the angular rate [rad/s] exceeds its cap. The commanded rate is followed
jerk-limited by Ruckig (velocity interface, one update per cycle). The escape ends at rest
once I reaches the release threshold. Every pose on the way must be reachable and inside
the joint limits; a gradient that vanishes below release, a limit in the way, or no success
within ``MAX_ESCAPE_S`` ends it with a message that names the lock to lift.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.index.measure import index_detail
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.model import POSE_AXES, Robot

FloatArray = NDArray[np.float64]

MAX_ESCAPE_S = 60.0  #: give up after this long [s]
LINEAR_ACCELERATION = 0.1  #: escape acceleration cap for x, y, z [m/s^2]
LINEAR_JERK = 2.0  #: [m/s^3]
ANGULAR_ACCELERATION = 1.0  #: escape acceleration cap for roll, pitch, yaw [rad/s^2]
ANGULAR_JERK = 20.0  #: [rad/s^3]
STAGNATION_S = 0.5  #: I must rise by STAGNATION_RISE_M within this time [s] ...
STAGNATION_RISE_M = 1e-6  #: ... or the escape is stuck [m]
CAP_RESERVE = 0.999  #: commanded speed as a share of the cap
VANISHING_GRADIENT = 1e-6  #: |masked dI/dp| below this cannot lead anywhere [m/m, m/rad]


@dataclass(frozen=True)
class EscapeResult:
    """An escape path, sampled at the controller rate (SI)."""

    ok: bool  #: reached I >= release and came to rest inside every limit
    message: str
    locks: tuple[str, ...]
    times: FloatArray  #: (M,) [s] from the start of the escape
    poses: FloatArray  #: (M, 6) [m, rad]
    index: FloatArray  #: (M,) [m]
    release_threshold_m: float

    @property
    def needed(self) -> bool:
        """Whether the start pose is below the release threshold (else there is nothing to escape)."""
        return not (self.index.size and self.index[0] >= self.release_threshold_m)

    @property
    def duration_s(self) -> float:
        """Escape duration, start to rest [s]."""
        return float(self.times[-1]) if self.times.size else 0.0

    @property
    def final_pose(self) -> FloatArray:
        """Pose at the end [m, rad]."""
        return self.poses[-1]

    @property
    def final_index(self) -> float:
        """I at the end [m]."""
        return float(self.index[-1])

    @property
    def displacement(self) -> FloatArray:
        """Final minus start pose per axis [m, rad] (as the paper's Fig. 3)."""
        return self.poses[-1] - self.poses[0]

    def as_json(self, path_stride: int = 10) -> dict[str, object]:
        """JSON form: summary plus the path every ``path_stride`` cycles (and its last sample)."""
        keep = np.unique(np.append(np.arange(0, self.times.size, path_stride), self.times.size - 1))
        return {
            "ok": self.ok,
            "message": self.message,
            "locks": list(self.locks),
            "duration_s": self.duration_s,
            "final_pose": self.final_pose.tolist(),
            "final_index": self.final_index,
            "displacement": self.displacement.tolist(),
            "release_threshold": self.release_threshold_m,
            "path": {
                "t_s": self.times[keep].tolist(),
                "poses": self.poses[keep].tolist(),
                "index": self.index[keep].tolist(),
            },
        }


def escape(
    robot: Robot, start_pose: FloatArray, locks: tuple[str, ...] = (), rate_hz: float | None = None
) -> EscapeResult:
    """Escape from ``start_pose`` (at rest) until I >= the release threshold, then stop."""
    from ruckig import ControlInterface, InputParameter, OutputParameter, Result, Ruckig, RuckigError

    period = 1.0 / (rate_hz or robot.rate_hz)
    locked = np.array([axis in locks for axis in POSE_AXES])
    otg = Ruckig(6, period)
    inp, out = InputParameter(6), OutputParameter(6)
    inp.control_interface = ControlInterface.Velocity
    pose = np.asarray(start_pose, dtype=float).copy()
    inp.current_position = pose.tolist()
    inp.current_velocity = [0.0] * 6
    inp.current_acceleration = [0.0] * 6
    inp.target_acceleration = [0.0] * 6
    lin, ang = robot.escape_linear_speed, robot.escape_angular_speed
    inp.max_velocity = [lin] * 3 + [ang] * 3
    inp.max_acceleration = [LINEAR_ACCELERATION] * 3 + [ANGULAR_ACCELERATION] * 3
    inp.max_jerk = [LINEAR_JERK] * 3 + [ANGULAR_JERK] * 3
    release = robot.release_threshold_m
    times, poses, values = [0.0], [pose.copy()], []
    detail = index_detail(robot, pose[None, :])
    if not detail.evaluable[0]:
        return _result(
            False,
            "the start pose cannot be evaluated (unreachable or a leg singularity)",
            locks,
            times,
            poses,
            [np.nan],
            release,
        )
    values.append(float(detail.index[0]))
    braking = values[0] >= release  # already clear: nothing to do but report
    message = f"already at I = {values[0]:.4f} m >= release {release:.3f} m" if braking else ""
    ok = braking
    steps = int(MAX_ESCAPE_S / period)
    for step in range(1, steps + 1):
        if not braking:
            gradient = detail.gradient[0]
            masked = np.where(locked, 0.0, gradient)
            norm = float(np.linalg.norm(masked))
            if not np.isfinite(norm) or norm < VANISHING_GRADIENT:
                message = _blocked_message("the gradient of I vanishes", gradient, locked, values[-1], release)
                braking = True
            else:
                direction = masked / norm  # paper eq. 19: v_hat = grad I / |grad I|
                # 0.1 % below the caps: room for the smoothing's lag when the direction turns
                scale = CAP_RESERVE * min(_cap(lin, direction[:3]), _cap(ang, direction[3:]))
                inp.target_velocity = (direction * scale).tolist()
        if braking:
            inp.target_velocity = [0.0] * 6
        try:
            result = otg.update(inp, out)
        except (ValueError, RuckigError) as exc:
            return _result(False, f"Ruckig failed during the escape ({exc})", locks, times, poses, values, release)
        stopping = braking  # this update already aims at rest
        if result not in (Result.Working, Result.Finished):
            return _result(
                False, f"Ruckig failed during the escape ({result.name})", locks, times, poses, values, release
            )
        new_pose = np.array(out.new_position)
        limits = leg_limits(robot, new_pose[None, :])
        detail = index_detail(robot, new_pose[None, :])
        if not (limits.within_limits[0] and detail.evaluable[0]):
            leg = int(np.nanargmin(limits.joint_margin[0])) + 1 if np.isfinite(limits.joint_margin[0]).any() else 0
            what = f"the limits of leg {leg}" if leg else "the workspace boundary"
            message = _blocked_message(
                f"{what} block the escape",
                detail.gradient[0] if detail.evaluable[0] else np.zeros(6),
                locked,
                values[-1],
                release,
            )
            return _result(False, message, locks, times, poses, values, release)
        out.pass_to_input(inp)
        times.append(step * period)
        poses.append(new_pose)
        values.append(float(detail.index[0]))
        window = int(STAGNATION_S / period)
        if not braking and step > window and values[-1] - values[-1 - window] < STAGNATION_RISE_M:
            message = _blocked_message(
                f"I stops rising (a local maximum along the free axes) after {times[-1]:.2f} s",
                detail.gradient[0],
                locked,
                values[-1],
                release,
            )
            braking = True
        if not braking and values[-1] >= release:
            braking = True
            ok = True
            message = f"I reached {values[-1]:.4f} m (release {release:.3f} m) after {times[-1]:.2f} s"
        if stopping and result == Result.Finished:  # at rest
            break
    else:
        message = message or f"no escape within {MAX_ESCAPE_S:.0f} s"
        ok = False
    if ok and values[-1] < release:
        ok = False
        message = f"I fell back to {values[-1]:.4f} m while coming to rest"
    return _result(ok, message, locks, times, poses, values, release)


def _cap(limit: float, part: FloatArray) -> float:
    norm = float(np.linalg.norm(part))
    return limit / norm if norm > 0 else np.inf


def _blocked_message(reason: str, gradient: FloatArray, locked: NDArray[np.bool_], index: float, release: float) -> str:
    text = f"no escape: {reason} at I = {index:.4f} m (release {release:.3f} m)"
    if locked.any() and np.all(np.isfinite(gradient)):
        weights = np.where(locked, np.abs(gradient), 0.0)
        best = int(np.argmax(weights))
        text += f"; lift the lock on {POSE_AXES[best]} (dI/d{POSE_AXES[best]} = {gradient[best]:+.4f})"
    elif not locked.any():
        text += "; no lock to lift: adjust the task instead"
    return text


def _result(
    ok: bool,
    message: str,
    locks: tuple[str, ...],
    times: list[float],
    poses: list[FloatArray],
    values: list[float],
    release: float,
) -> EscapeResult:
    return EscapeResult(ok, message, tuple(locks), np.array(times), np.array(poses), np.array(values), release)
