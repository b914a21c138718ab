"""The robot's reach along each axis through home, at the home attitude (what ``robot show`` prints)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.robot.model import PusGeometry, Robot, UpsGeometry

FloatArray = NDArray[np.float64]

AXES = ("x", "y", "z")


@dataclass(frozen=True)
class WorkspaceBox:
    """Per axis, the interval through home where every leg closes inside its limits (SI).

    The other two positions and the attitude stay at home's. ``lower[k]`` / ``upper[k]`` [m] are
    the last poses inside (to ``tolerance_m``): a step of ``tolerance_m`` beyond leaves the limits.
    """

    home: FloatArray  #: home pose, shape (6,) [m, rad]
    lower: FloatArray  #: lowest x, y, z reachable on the line through home, shape (3,) [m]
    upper: FloatArray  #: highest, shape (3,) [m]
    tolerance_m: float  #: bisection tolerance [m]

    def face(self, axis: int, side: int) -> FloatArray:
        """The pose at the face of ``axis`` (0..2) on ``side`` (-1 lower, +1 upper), shape (6,)."""
        pose = self.home.copy()
        pose[axis] = self.lower[axis] if side < 0 else self.upper[axis]
        return pose

    def text(self) -> str:
        """``x -212.3..212.3 mm, y ..., z ... mm`` (millimetres, one decimal)."""
        return (
            ", ".join(
                f"{name} {lo * 1e3:.1f}..{hi * 1e3:.1f}"
                for name, lo, hi in zip(AXES, self.lower, self.upper, strict=True)
            )
            + " mm"
        )


def _inside(robot: Robot, poses: FloatArray) -> NDArray[np.bool_]:
    from hexa_check.kinematics.inverse import leg_limits

    return np.asarray(leg_limits(robot, poses).within_limits, dtype=np.bool_)


def workspace_box(
    robot: Robot, span_m: float | None = None, step_m: float = 1e-3, tolerance_m: float = 1e-6
) -> WorkspaceBox:
    """Reach of ``robot`` along x, y and z through its home pose, at the home attitude.

    Each half-line from home is scanned at ``step_m`` [m] out to ``span_m`` [m] (default: twice a
    bound on how far any reachable pose lies from the base origin, per architecture); the first
    pose outside the limits is bisected to ``tolerance_m``.
    A home pose outside the limits gives an empty interval (lower = upper = home's coordinate).
    """
    home = np.asarray(robot.home_pose, dtype=np.float64)
    if span_m is None:
        span_m = _span_m(robot)
    lower, upper = home[:3].copy(), home[:3].copy()
    if not _inside(robot, home[None, :])[0]:
        return WorkspaceBox(home, lower, upper, tolerance_m)
    offsets = np.arange(1, int(np.ceil(span_m / step_m)) + 1) * step_m
    for axis in range(3):
        for side, out in ((-1, lower), (1, upper)):
            poses = np.repeat(home[None, :], offsets.size, axis=0)
            poses[:, axis] += side * offsets
            inside = _inside(robot, poses)
            first_out = int(np.argmin(inside)) if not inside.all() else offsets.size
            if first_out == offsets.size:
                out[axis] = home[axis] + side * offsets[-1]  # still inside at the scan's end
                continue
            good = 0.0 if first_out == 0 else float(offsets[first_out - 1])
            bad = float(offsets[first_out])
            while bad - good > tolerance_m:
                middle = 0.5 * (good + bad)
                pose = home.copy()
                pose[axis] += side * middle
                if _inside(robot, pose[None, :])[0]:
                    good = middle
                else:
                    bad = middle
            out[axis] = home[axis] + side * good
    return WorkspaceBox(home, lower, upper, tolerance_m)


def _span_m(robot: Robot) -> float:
    """Twice a bound [m] on |p| over the reachable positions p: a leg's ends cannot be further apart
    than its longest reach (RUS: arm + rod; UPS: the longest stroke; PUS: the slider travel + rod)."""
    g = robot.geometry
    if isinstance(g, UpsGeometry):
        reach = float(np.max(robot.joint_limits[:, 1])) + float(np.max(np.linalg.norm(g.base_joints, axis=1)))
        return 2.0 * (reach + float(np.max(np.linalg.norm(g.platform_joints, axis=1))))
    if isinstance(g, PusGeometry):
        travel = float(np.max(np.abs(robot.joint_limits)))
        reach = float(np.max(np.linalg.norm(g.rail_points, axis=1))) + travel + float(np.max(g.rod_lengths))
        return 2.0 * (reach + float(np.max(np.linalg.norm(g.platform_joints, axis=1))))
    return 2.0 * float(np.max(g.arm_lengths + g.rod_lengths))
