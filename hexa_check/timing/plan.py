"""The programme's timing plan: every step timed in order, as pieces on one clock.

:func:`time_steps` turns the steps of a :class:`~hexa_check.trajectory.model.Trajectory` into
:class:`~hexa_check.timing.piece.Piece` objects (each starting where the one before ended, at rest
unless it blends) and the limit notes the timing raised; :func:`effective_tool` is the TCP offset the
programme's poses are given for. :mod:`hexa_check.sampling` samples the plan.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.tool import is_identity, platform_to_tcp
from hexa_check.robot.model import Robot
from hexa_check.timing.blend import blend_pieces
from hexa_check.timing.circular import CircularPath
from hexa_check.timing.joint import end_pose_of, joint_move
from hexa_check.timing.linear import MoveTiming, time_linear_move
from hexa_check.timing.path import HoldPath, LinearPath, SplinePath
from hexa_check.timing.piece import LimitNote, Piece
from hexa_check.timing.samples_motion import join_samples, samples_motion_notes
from hexa_check.trajectory.model import Trajectory

FloatArray = NDArray[np.float64]


def time_steps(robot: Robot, trajectory: Trajectory) -> tuple[list[Piece], list[LimitNote]]:
    """Time every step in order; each starts where the one before ended, at rest unless that one blends."""
    pieces: list[Piece] = []
    notes: list[LimitNote] = []
    pose = np.asarray(trajectory.start, dtype=float)
    tool = effective_tool(robot, trajectory)
    t = 0.0
    timings: dict[tuple[bytes, bytes, float | None, float | None, float | None], MoveTiming] = {}
    for step in trajectory.steps:
        if step.kind == "linear":
            assert step.target is not None
            path = LinearPath(pose, np.asarray(step.target, dtype=float))
            # cycles repeat their moves: time each distinct move once
            key = (path.start.tobytes(), path.end.tobytes(), step.speed_mps, step.angular_speed_rps, step.duration_s)
            if key not in timings:
                timings[key] = time_linear_move(robot, path, step, trajectory.file, tool)
            timing = timings[key]
            notes.extend(LimitNote(step.index, step.line, m) for m in timing.limit_messages)
            pieces.append(Piece(step, t, timing.profile.duration_s, path, timing.profile))
        elif step.kind == "dwell":
            assert step.duration_s is not None
            pieces.append(Piece(step, t, step.duration_s, HoldPath(pose), None))
        elif step.kind == "circular":
            assert step.target is not None and step.via is not None
            arc = CircularPath(pose, np.asarray(step.target, dtype=float), np.asarray(step.via, dtype=float))
            timing = time_linear_move(robot, arc, step, trajectory.file, tool)
            notes.extend(LimitNote(step.index, step.line, m) for m in timing.limit_messages)
            pieces.append(Piece(step, t, timing.profile.duration_s, arc, timing.profile))
        elif step.kind in ("joint", "ptp"):
            joint_path, timing = joint_move(robot, pose, step, trajectory.file, trajectory.units.angle, tool)
            notes.extend(LimitNote(step.index, step.line, m) for m in timing.limit_messages)
            pieces.append(Piece(step, t, timing.profile.duration_s, joint_path, timing.profile))
            t += timing.profile.duration_s
            # the end pose by this robot's DK (the loader used the file's robot); lost on the way: the
            # samples after the loss are unreachable findings, and the next step starts at the file's pose
            reached = None
            if step.kind == "joint":
                reached = end_pose_of(robot, joint_path.q_start, joint_path.q_end, joint_path.start_pose)
                if reached is not None and tool is not None:
                    reached = platform_to_tcp(reached[None, :], tool)[0]
            pose = reached if reached is not None else np.asarray(step.end_pose(pose), dtype=float)
            continue
        else:
            assert step.times_s is not None and step.poses is not None
            # times from the step's start: a first time t0 > 0 holds the first pose for t0
            spline = SplinePath.through(step.times_s, step.poses)
            pieces.append(Piece(step, t, float(step.times_s[-1]), spline, None))
        t += pieces[-1].duration_s
        pose = np.asarray(step.end_pose(pose), dtype=float)
    pieces = join_samples(pieces)
    # with the programme's tool, so that the check reads the samples' TCP poses as such
    tooled = robot if tool is None else replace(robot, tool=tool)
    notes.extend(samples_motion_notes(tooled, pieces, trajectory.file))
    if any(step.blend_m for step in trajectory.steps):
        pieces = blend_pieces(pieces, trajectory)
    return pieces, notes


def effective_tool(robot: Robot, trajectory: Trajectory) -> FloatArray | None:
    """The TCP offset [m, rad] (6,) the programme's poses are given for: its own, else the robot's; None: none."""
    tool = trajectory.tool if trajectory.tool is not None else robot.tool
    return None if is_identity(tool) else np.asarray(tool, dtype=float)
