"""Joint moves (``joint`` and ``ptp`` steps): synchronised jerk-limited joint motion, poses by direct kinematics.

The joints move on the straight line q(s) = q0 + s (q1 - q0) of joint space, s from 0 to 1 on a
jerk-limited rest-to-rest profile. This is Ruckig's phase synchronisation of a rest-to-rest move
(every joint's profile is the same one, scaled by its travel), computed as one 1-DOF profile of s
with the caps min_i v_i/|dq_i|, min_i a_i/|dq_i|, min_i j_i/|dq_i| (``tests/test_joint_moves.py``
compares it with Ruckig's 6-DOF ``Synchronization.Phase``). Timing keys:

- ``speed: f`` (0 < f <= 1): the time-optimal move slowed by time scaling: velocity limits times f,
  acceleration f^2, jerk f^3 (same joint path, 1/f times as long);
- ``angular_speed: w``: every joint's velocity capped at w [rad/s] (and its limit), acceleration and
  jerk at the motion limits;
- ``duration: T``: the time-optimal move stretched to last T [s] (a shorter T is reported).

The platform path is whatever the joints give: the direct kinematics of q(s), warm-started along
s from the pose the move starts at. A sample where it does not converge, jumps to another assembly
mode, or lands on a pose whose inverse kinematics is not q(s) (the other elbow branch) is NaN, as
is every sample after it: such poses are reported as unreachable (fail closed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError, SolverError
from hexa_check.robot.model import Robot
from hexa_check.timing.linear import MoveTiming
from hexa_check.timing.profile import rest_to_rest
from hexa_check.trajectory.model import Step

FloatArray = NDArray[np.float64]

SAME_JOINTS_RAD = 1e-9  #: joint travel below this [rad] counts as no motion
BRANCH_TOL_RAD = 1e-6  #: IK of the DK pose must give the commanded joints back to this [rad]
LINE_STEP_RAD = np.radians(0.25)  #: DK step along the joint line when only the end pose is wanted


def wrap(q: FloatArray) -> FloatArray:
    """Angles [rad] mapped into (-pi, pi]."""
    return np.asarray(np.pi - (np.pi - q) % (2.0 * np.pi))


@dataclass(frozen=True)
class JointPath:
    """Straight line in joint space from ``q_start`` to ``q_end`` [rad]; u = s in [0, 1]; poses by DK."""

    robot: Robot
    q_start: FloatArray  #: shape (6,) [rad]
    q_end: FloatArray  #: shape (6,) [rad]
    start_pose: FloatArray  #: platform pose at s = 0 [m, rad], the first DK guess
    tool: FloatArray | None = None  #: TCP offset [m, rad]: ``poses`` gives TCP poses; None: platform poses

    @property
    def travel_rad(self) -> float:
        """Largest joint travel [rad]."""
        return float(np.abs(self.q_end - self.q_start).max())

    def joints(self, s: FloatArray) -> FloatArray:
        """Joint angles (M, 6) [rad] at path parameters s (M,)."""
        return self.q_start + np.asarray(s, dtype=float)[:, None] * (self.q_end - self.q_start)

    def poses(self, s: FloatArray) -> FloatArray:
        """Poses (M, 6) [m, rad] at s (M,), in any order; NaN from the first unresolved s on.

        Platform poses, or TCP poses with a ``tool`` (the sampler turns every path's TCP poses into
        platform poses once).
        """
        s = np.asarray(s, dtype=float)
        order = np.argsort(s, kind="stable")
        sorted_poses = self._sorted_poses(s[order])
        out = np.empty_like(sorted_poses)
        out[order] = sorted_poses
        if self.tool is not None:
            from hexa_check.kinematics.tool import platform_to_tcp

            return platform_to_tcp(out, self.tool)
        return out

    def _sorted_poses(self, wanted: FloatArray) -> FloatArray:
        """Poses at sorted path parameters: a warm-started sequence from the start pose along a
        uniform grid of at most LINE_STEP_RAD of joint travel a step, then each wanted point solved
        from the grid pose just before it. (Solved along the wanted points themselves, the steps of
        a slow controller's samples grow several-fold from one to the next as a move accelerates,
        which the branch-jump check takes for a jump.) NaN from the first unresolved point on."""
        from hexa_check.kinematics.direct import direct_sequences

        if wanted.size == 0:
            return np.empty((0, 6))
        last = max(float(wanted[-1]), 0.0)
        steps = int(np.clip(np.ceil(self.travel_rad * last / LINE_STEP_RAD), 1, 200_000))
        grid = np.linspace(0.0, last, steps + 1)
        along = poses_along(self.robot, self.joints(grid), self.start_pose)
        before = np.clip(np.searchsorted(grid, wanted, side="right") - 1, 0, grid.size - 1)
        guesses = np.where(np.isfinite(along[before]), along[before], self.start_pose)
        joints = self.joints(wanted)
        solution = direct_sequences(self.robot, joints, guesses, np.ones(wanted.size, dtype=np.bool_))
        poses = np.array(solution.poses, dtype=float)
        good = solution.ok & np.all(np.isfinite(along[before]), axis=1)
        good &= _ik_agrees(self.robot, poses, joints, good)
        bad = np.flatnonzero(~good)
        if bad.size:
            poses[bad[0] :] = np.nan
        return poses


def _ik_agrees(robot: Robot, poses: FloatArray, joints: FloatArray, good: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """Rows whose IK gives back their joints (within BRANCH_TOL_RAD): the same branch (M,)."""
    from hexa_check.kinematics.inverse import leg_limits

    if not good.any():
        return good.copy()
    back = leg_limits(robot, np.where(good[:, None], poses, robot.home_pose)).joints
    with np.errstate(invalid="ignore"):
        return np.asarray(good & np.all(np.abs(wrap(back - joints)) <= BRANCH_TOL_RAD, axis=1), dtype=np.bool_)


def poses_along(robot: Robot, joints: FloatArray, guess: FloatArray) -> FloatArray:
    """DK poses (M, 6) [m, rad] of joint angles (M, 6) [rad] in path order, warm-started from ``guess``.

    A row that does not converge, jumps branch, or whose IK differs from its joints, and every row
    after it, is NaN.
    """
    from hexa_check.kinematics.direct import direct_kinematics

    solution = direct_kinematics(robot, joints, guess=guess)
    poses = np.array(solution.poses, dtype=float)
    good = _ik_agrees(robot, poses, joints, solution.ok)
    bad = np.flatnonzero(~good)
    if bad.size:
        poses[bad[0] :] = np.nan
    return poses


def end_pose_of(robot: Robot, q_start: FloatArray, q_end: FloatArray, start_pose: FloatArray) -> FloatArray | None:
    """The pose [m, rad] the joint line from q_start to q_end [rad] ends at, or None if DK loses it."""
    steps = int(np.clip(np.ceil(np.abs(q_end - q_start).max() / LINE_STEP_RAD), 1, 20_000))
    s = np.linspace(0.0, 1.0, steps + 1)
    path = JointPath(robot, q_start, q_end, start_pose)
    poses = poses_along(robot, path.joints(s), start_pose)
    return None if not np.all(np.isfinite(poses[-1])) else poses[-1]


def start_joints(robot: Robot, pose: FloatArray, what: str, file: str | None, line: int | None) -> FloatArray:
    """Joint angles [rad] at the pose a joint move starts from; an unreachable pose is an error there."""
    from hexa_check.kinematics.inverse import leg_limits

    q = leg_limits(robot, np.asarray(pose, dtype=float)[None, :]).joints[0]
    if not np.all(np.isfinite(q)):
        raise InputError(
            f"{what}: the joint move starts at a pose the robot cannot reach (no joint angles to start from); "
            "expected a reachable pose before a joint move",
            file,
            line,
        )
    return np.asarray(q, dtype=float)


def check_joint_limits(robot: Robot, q: FloatArray, what: str, file: str | None, line: int | None, angle: str) -> None:
    """Joint angles q [rad] (leg lengths [m] on a 6-UPS robot) outside the robot's active joint range
    are an error at ``line``; ``angle``: the unit the message uses (a length unit on 6-UPS, else mm)."""
    from hexa_check.units import ANGLE_UNITS_RAD, LENGTH_UNITS_M

    if robot.prismatic and angle not in LENGTH_UNITS_M:
        angle = "mm"
    scale = 1.0 / (LENGTH_UNITS_M[angle] if robot.prismatic else ANGLE_UNITS_RAD.get(angle, 1.0))
    for i in range(6):
        low, high = robot.joint_limits[i]
        if not low <= q[i] <= high:
            raise InputError(
                f"{what}: joint {i + 1} at {q[i] * scale:.6g} {angle} is outside its limits "
                f"[{low * scale:.6g}, {high * scale:.6g}] {angle} (robot {robot.name}); expected a target within them",
                file,
                line,
            )


def time_joint_move(
    robot: Robot, q_start: FloatArray, q_end: FloatArray, step: Step, step_file: str | None = None
) -> MoveTiming:
    """Time a joint move from ``q_start`` to ``q_end`` [rad] as programmed in ``step`` (see the module)."""
    travel = np.abs(q_end - q_start)
    lim = robot.motion_limits
    duration = step.duration_s
    if float(travel.max()) < SAME_JOINTS_RAD:
        if duration is None:
            raise InputError(
                "joint move to the joint angles it already is at (zero length); a speed cannot time it, "
                "give a duration instead (or use a dwell)",
                step_file,
                step.line,
            )
        return MoveTiming(rest_to_rest(2.0 / duration, 8.0 / duration**2, 64.0 / duration**3, duration), duration, ())
    velocity, acceleration, jerk = lim.velocity, lim.acceleration, lim.jerk
    if step.speed_fraction is not None:
        f = step.speed_fraction
        velocity, acceleration, jerk = velocity * f, acceleration * f**2, jerk * f**3
    if step.angular_speed_rps is not None:
        velocity = np.minimum(velocity, step.angular_speed_rps)
    moving = travel > SAME_JOINTS_RAD
    caps = [float(np.min(limit[moving] / travel[moving])) for limit in (velocity, acceleration, jerk)]
    messages: list[str] = []
    try:
        profile = rest_to_rest(caps[0], caps[1], caps[2], duration)
    except SolverError as exc:
        raise InputError(f"this joint move cannot be timed: {exc}", step_file, step.line) from None
    if duration is not None and profile.duration_s > duration * (1.0 + 1e-9) + 1e-9:
        messages.append(
            f"duration {duration:g} s is too short: within the joint limits this move takes {profile.duration_s:.3f} s"
        )
    return MoveTiming(profile, duration, tuple(messages))


def joint_move(
    robot: Robot,
    start_pose: FloatArray,
    step: Step,
    file: str | None,
    angle_unit: str = "deg",
    tool: FloatArray | None = None,
) -> tuple[JointPath, MoveTiming]:
    """The joint path and timing of a ``joint`` or ``ptp`` step starting at ``start_pose`` [m, rad].

    ``angle_unit`` (rad or deg) is the unit joint angles are written in in errors. With a ``tool``
    [m, rad], ``start_pose`` and a ``ptp`` target are TCP poses, and so are the path's poses.
    """
    from hexa_check.kinematics.inverse import leg_limits
    from hexa_check.kinematics.tool import is_identity, tcp_to_platform

    offset = None if is_identity(tool) else np.asarray(tool, dtype=float)

    def platform(pose: FloatArray) -> FloatArray:
        pose = np.asarray(pose, dtype=float)
        return pose if offset is None else tcp_to_platform(pose[None, :], offset)[0]

    start_pose = platform(start_pose)

    where = f"segments[{step.index}].{step.kind}"
    q_start = start_joints(robot, start_pose, where, file, step.line)
    if step.kind == "joint":
        assert step.joints is not None  # set by the loader for every joint step
        q_end = np.asarray(step.joints, dtype=float)
    else:
        assert step.target is not None
        q_end = np.asarray(leg_limits(robot, platform(step.target)[None, :]).joints[0], dtype=float)
        if not np.all(np.isfinite(q_end)):
            raise InputError(
                f"{where}.to: the target pose is not reachable (no inverse kinematics); expected a reachable pose",
                file,
                step.line,
            )
    check_joint_limits(robot, q_end, f"{where}.to", file, step.line, angle_unit)
    path = JointPath(robot, q_start, q_end, start_pose, offset)
    return path, time_joint_move(robot, q_start, q_end, step, file)
