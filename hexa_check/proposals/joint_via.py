"""A joint move (``joint`` or ``ptp``) through the singular region, split at via joint configurations.

A joint move's platform path is whatever the joints give (the direct kinematics of the joint
line q(s) = q0 + s (q1 - q0)), so it cannot be reshaped within tolerances like a linear move.
Instead the move is split: the worst pose on the joint line is lifted along the gradient of I
(the same least-deviation search as a reshape, with every axis free up to 50 mm / 15 deg) to a
pose clear of the target, and its inverse kinematics is the via configuration. Each of the two
joint lines is checked the same way and split again where it still dips (at most ``MAX_VIAS``
vias). The result is the same kind of move, with the same timing keys, written as a few lines
(``- joint: {to: [...]}`` or ``- ptp: {to: [...]}``); it is proposed only if it validates safe
on its own (from the step's start pose, at the run's options), slowed down if only its stops fail.
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.proposals.reshape import GENEROUS, _grow, _lowest
from hexa_check.trajectory.model import Step, Trajectory, frozen_array
from hexa_check.vocabulary import Status

if TYPE_CHECKING:
    from hexa_check.options import ValidationOptions, Validator
    from hexa_check.robot.model import Robot
    from hexa_check.timing.joint import JointPath

FloatArray = NDArray[np.float64]

GRID = 161  #: points checked along each joint line
MAX_VIAS = 3
LIFTS_M = (0.002, 0.006, 0.012)  #: how far above the target a via pose is lifted, tried in turn [m]


def _line(robot: Robot, q_a: FloatArray, q_b: FloatArray, pose_a: FloatArray) -> tuple[FloatArray, float, int]:
    """Platform poses (GRID, 6) along the joint line q_a -> q_b, their lowest I (-inf: unreachable or
    outside the limits) and where it is."""
    from hexa_check.index.measure import index_with_status
    from hexa_check.timing.joint import poses_along

    s = np.linspace(0.0, 1.0, GRID)
    poses = poses_along(robot, q_a + s[:, None] * (q_b - q_a), pose_a)
    if not np.all(np.isfinite(poses)):
        return poses, -np.inf, int(np.argmax(~np.all(np.isfinite(poses), axis=1)))
    low = _lowest(robot, poses)
    index, _ = index_with_status(robot, poses)
    return poses, low, int(np.nanargmin(index))


def via_joints(
    robot: Robot, q_start: FloatArray, q_end: FloatArray, start_pose: FloatArray, target: float, lift: float
) -> list[tuple[FloatArray, FloatArray]] | None:
    """(joints [rad], platform pose [m, rad]) of each via, in order, so that every joint line between
    q_start, the vias and q_end keeps I >= ``target`` [m]; None when none is found."""
    from hexa_check.kinematics.inverse import leg_limits

    def split(
        q_a: FloatArray, q_b: FloatArray, pose_a: FloatArray, room: int
    ) -> list[tuple[FloatArray, FloatArray]] | None:
        poses, low, worst = _line(robot, q_a, q_b, pose_a)
        if low >= target:
            return []
        if room == 0 or not np.all(np.isfinite(poses[worst])):
            return None
        delta, lifted = _grow(robot, poses[worst][None, :], np.ones(1), np.asarray(GENEROUS), target + lift)
        if lifted < target + lift:
            return None
        pose = poses[worst] + delta
        q_via = leg_limits(robot, pose[None, :]).joints[0]
        if not np.all(np.isfinite(q_via)):
            return None
        before = split(q_a, q_via, pose_a, room - 1)
        if before is None:
            return None
        after = split(q_via, q_b, pose, room - 1 - len(before))
        return None if after is None else [*before, (q_via, pose), *after]

    vias = split(q_start, q_end, start_pose, MAX_VIAS)
    return vias if vias is None or len(vias) <= MAX_VIAS else None


def via_steps(step: Step, path: JointPath, vias: list[tuple[FloatArray, FloatArray]]) -> tuple[Step, ...]:
    """``step`` as moves of its own kind through ``vias``, then to its own target; a duration is
    shared by joint travel."""
    from hexa_check.kinematics.tool import platform_to_tcp

    joints = [q for q, _ in vias] + [path.q_end]
    travel = np.abs(np.diff(np.vstack([path.q_start, *joints]), axis=0)).max(axis=1)
    moves = []
    for q, pose in vias:
        tcp = pose if path.tool is None else platform_to_tcp(pose[None, :], path.tool)[0]
        moves.append(replace(step, target=frozen_array(tcp), joints=frozen_array(q) if step.kind == "joint" else None))
    moves.append(step)
    out = []
    for k, move in enumerate(moves):
        duration = None if step.duration_s is None else float(step.duration_s) * float(travel[k] / travel.sum())
        name = f"{step.name or 'via'} ({k + 1}/{len(moves)})"
        out.append(replace(move, name=name, duration_s=duration))
    return tuple(out)


def find_joint_vias(
    robot: Robot,
    trajectory: Trajectory,
    index: int,
    path: JointPath,
    target: float,
    options: ValidationOptions,
    validate: Validator,
) -> tuple[tuple[Step, ...], float] | None:
    """Joint step ``index`` split at via configurations so that it validates safe on its own, and the
    speed factor applied (1: its own timing), or None."""
    from hexa_check.proposals.slowdown import step_start_pose
    from hexa_check.proposals.via_points import SLOWER_FIXES, _slowed

    step = trajectory.steps[index]
    start = step_start_pose(trajectory, index)

    def alone(moves: tuple[Step, ...]) -> Trajectory:
        return replace(trajectory, start=start, steps=tuple(replace(m, index=k) for k, m in enumerate(moves)))

    slower: tuple[Step, ...] | None = None
    for lift in LIFTS_M:
        vias = via_joints(robot, path.q_start, path.q_end, path.start_pose, target, lift)
        if not vias:
            continue
        moves = via_steps(step, path, vias)
        try:
            check = validate(robot, alone(moves), options)
        except HexaCheckError:
            continue
        if check.status == Status.SAFE:
            return moves, 1.0
        if slower is None and check.findings and all(f.cause in SLOWER_FIXES for f in check.findings):
            slower = moves
    if slower is not None:
        return _slowed(slower, lambda moves: validate(robot, alone(moves), options).status == Status.SAFE)
    return None
