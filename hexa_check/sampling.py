"""Sample a trajectory once at the controller rate: the shared form every check reads.

Per sample: time, pose, active joint angles, velocities and accelerations, the index and the
limit state. Joint rates come from the path: q_dot = q_u u_dot and q_ddot = q_uu u_dot^2 +
q_u u_ddot, with q_u and q_uu central differences of the closed-form IK along the path
parameter u (s of a linear move, time of a samples segment).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics.architecture import kinematics_of
from hexa_check.kinematics.inverse import LegLimits, leg_limits
from hexa_check.kinematics.threads import run_rows
from hexa_check.kinematics.tool import tcp_to_platform
from hexa_check.motion_limits import MOTION_STEP_S, MotionExcess, motion_excess
from hexa_check.robot.model import Robot
from hexa_check.timing.joint import JointPath
from hexa_check.timing.path import HoldPath, LinearPath
from hexa_check.timing.piece import LimitNote, Piece  # re-exported: where they lived before
from hexa_check.timing.plan import effective_tool, time_steps  # re-exported: where they lived before
from hexa_check.trajectory.model import Trajectory

FloatArray = NDArray[np.float64]

MAX_SAMPLES = 5_000_000  #: one validation holds at most this many samples (about 6 GB at the peak)
POSE_STEP = 1e-5  #: finite-difference step along the path, in pose units [m or rad]
TIME_STEP_S = 1e-4  #: finite-difference step of a samples segment [s]


@dataclass(frozen=True)
class SampledTrajectory:
    """A trajectory sampled at the controller rate (SI). Arrays have one row per sample."""

    trajectory: Trajectory
    robot: Robot
    rate_hz: float
    times: FloatArray  #: (N,) [s]
    step_of_sample: NDArray[np.int32]  #: (N,) index into trajectory.steps
    poses: FloatArray  #: (N, 6) [m, rad]
    joints: FloatArray  #: (N, 6) [rad]
    joint_velocity: FloatArray  #: (N, 6) [rad/s]
    joint_acceleration: FloatArray  #: (N, 6) [rad/s^2]
    index: FloatArray  #: (N,) [m]; NaN where not evaluable
    index_status: NDArray[np.int8]  #: (N,) kernels.STATUS_*
    limits: LegLimits  #: joint angles, limit margins, passive cones, assembly mode per sample
    pieces: tuple[Piece, ...]
    #: the motion against the motion limits: a programme's at least every
    #: motion_limits.MOTION_STEP_S (velocity, acceleration, mean jerk), a joint log's rows'
    #: velocity and acceleration (hexa_check.replay)
    motion: MotionExcess
    limit_notes: tuple[LimitNote, ...] = field(default=())
    sample_lines: NDArray[np.int64] | None = None  #: input-file line of every sample (joint logs)
    tool: FloatArray | None = None  #: TCP offset [m, rad] (6,); None: ``poses`` are the programme's poses
    tcp_poses: FloatArray | None = None  #: (N, 6) [m, rad] the programme's (TCP) poses, with a tool

    @property
    def period_s(self) -> float:
        """Controller period [s]."""
        return 1.0 / self.rate_hz

    @property
    def duration_s(self) -> float:
        """Programme duration [s]."""
        return float(self.times[-1]) if self.times.size else 0.0

    @property
    def over_motion_limits(self) -> NDArray[np.bool_]:
        """Samples whose joint rates exceed the motion limits (N,), NaN rates included (fail closed):
        ``motion.over`` (a programme's samples steps are left to their own check)."""
        return self.motion.over


def sample_trajectory(robot: Robot, trajectory: Trajectory, rate_hz: float | None = None) -> SampledTrajectory:
    """Sample ``trajectory`` at ``rate_hz`` (default: the file's rate, else the robot's) [Hz]."""
    rate = rate_hz or trajectory.rate_hz or robot.rate_hz
    pieces, notes = time_steps(robot, trajectory)
    total = sum(p.duration_s for p in pieces)
    if total * rate > MAX_SAMPLES:
        limit_s = MAX_SAMPLES / rate
        crossing = next(p for p in pieces if p.start_s + p.duration_s > limit_s)
        raise InputError(
            f"the programme lasts {total:.6g} s: {total * rate:.3g} samples at {rate:g} Hz, expected at most "
            f"{MAX_SAMPLES:,} (split the programme or lower --rate)",
            trajectory.file,
            crossing.step.line,
        )
    from hexa_check.memory_budget import check_sample_count, max_samples_per_file

    if total * rate > max_samples_per_file():  # --jobs x this file's peak must fit: refused before sampling
        limit_s = max_samples_per_file() / rate
        crossing = next(p for p in pieces if p.start_s + p.duration_s > limit_s)
        check_sample_count(total * rate, rate, trajectory.file, crossing.step.line)
    count = int(np.floor(total * rate + 1e-9)) + 1
    times = np.arange(count) / rate
    if total - times[-1] > 1e-9:
        times = np.append(times, total)
    starts = np.array([p.start_s for p in pieces])
    which = np.clip(np.searchsorted(starts, times, side="right") - 1, 0, len(pieces) - 1).astype(np.int32)
    tool = effective_tool(robot, trajectory)
    poses, qd, qdd, tcp_poses = _poses_and_joint_rates(robot, pieces, times, which, tool)
    limits = leg_limits(robot, poses)
    index, status = index_with_status(robot, poses)
    step_of_sample = np.array([pieces[k].step.index for k in range(len(pieces))], dtype=np.int32)[which]
    motion = _motion_check(robot, pieces, times, which, qd, qdd, tool)
    return SampledTrajectory(
        trajectory=trajectory,
        robot=robot,
        rate_hz=float(rate),
        times=times,
        step_of_sample=step_of_sample,
        poses=poses,
        joints=limits.joints,
        joint_velocity=qd,
        joint_acceleration=qdd,
        index=index,
        index_status=status,
        limits=limits,
        pieces=tuple(pieces),
        limit_notes=tuple(notes),
        tool=tool,
        tcp_poses=tcp_poses,
        motion=motion,
    )


def _motion_check(
    robot: Robot,
    pieces: list[Piece],
    times: FloatArray,
    which: NDArray[np.int32],
    qd: FloatArray,
    qdd: FloatArray,
    tool: FloatArray | None,
) -> MotionExcess:
    """The motion limits at the samples and, where they are more than MOTION_STEP_S apart, at
    points that subdivide every period (hexa_check.motion_limits)."""
    in_samples = np.array([p.step.kind == "samples" for p in pieces], dtype=np.bool_)
    if times.size < 2 or float(np.max(np.diff(times))) <= MOTION_STEP_S * (1.0 + 1e-9):
        return motion_excess(robot.motion_limits, times, qd, qdd, in_samples[which])
    parts = np.maximum(1, np.ceil(np.diff(times) / MOTION_STEP_S - 1e-9)).astype(np.intp)
    owner = np.append(np.repeat(np.arange(times.size - 1), parts), times.size - 1)
    first = np.concatenate([[0], np.cumsum(parts)[:-1]])
    fraction = (np.arange(owner.size - 1) - np.repeat(first, parts)) / np.repeat(parts, parts)
    dense = np.append(times[:-1][owner[:-1]] + fraction * np.diff(times)[owner[:-1]], times[-1])
    starts = np.array([p.start_s for p in pieces])
    dense_which = np.clip(np.searchsorted(starts, dense, side="right") - 1, 0, len(pieces) - 1).astype(np.int32)
    _, dense_qd, dense_qdd, _ = _poses_and_joint_rates(robot, pieces, dense, dense_which, tool)
    return motion_excess(robot.motion_limits, dense, dense_qd, dense_qdd, in_samples[dense_which], owner)


def _poses_and_joint_rates(
    robot: Robot, pieces: list[Piece], times: FloatArray, which: NDArray[np.int32], tool: FloatArray | None = None
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray | None]:
    """Poses (N, 6) [m, rad], joint velocities [rad/s] and accelerations [rad/s^2] at ``times``.

    Each piece gives its poses at u and u -/+ du; the IK differences of all pieces then run in
    one call (on several threads for long programmes).
    """
    n = times.size
    poses, minus, plus = np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6))
    du, u_dot, u_ddot = np.ones(n), np.zeros(n), np.zeros(n)
    held = np.zeros(n, dtype=np.bool_)
    bounds = np.searchsorted(which, np.arange(len(pieces) + 1))  # samples are in time order
    for k, piece in enumerate(pieces):
        rows = slice(bounds[k], bounds[k + 1])
        if bounds[k + 1] == bounds[k]:
            continue
        local_t = times[rows] - piece.start_s
        if isinstance(piece.path, HoldPath):
            poses[rows] = minus[rows] = plus[rows] = piece.path.poses(local_t)
            held[rows] = True
            continue
        u, u_dot[rows], u_ddot[rows], du[rows] = _path_parameter(piece, local_t)
        m = u.size
        around = piece.path.poses(np.concatenate([u, u - du[rows], u + du[rows]]))
        poses[rows], minus[rows], plus[rows] = around[:m], around[m : 2 * m], around[2 * m :]
    tcp_poses = None
    if tool is not None:  # the paths give TCP poses; the kinematics wants the platform's (kinematics/tool.py)
        tcp_poses = poses
        poses, minus, plus = (tcp_to_platform(a, tool) for a in (poses, minus, plus))
    first, second = np.empty((n, 6)), np.empty((n, 6))
    run_rows(kinematics_of(robot).joint_derivatives, (minus, plus, poses, du), robot.geometry, (first, second))
    del minus, plus
    qd = first * u_dot[:, None]
    qdd = second * (u_dot**2)[:, None] + first * u_ddot[:, None]
    qd[held], qdd[held] = 0.0, 0.0  # a held pose does not move, reachable or not
    _joint_move_rates(pieces, bounds, poses, u_dot, u_ddot, qd, qdd)
    return poses, qd, qdd, tcp_poses


def _joint_move_rates(
    pieces: list[Piece],
    bounds: NDArray[np.intp],
    poses: FloatArray,
    u_dot: FloatArray,
    u_ddot: FloatArray,
    qd: FloatArray,
    qdd: FloatArray,
) -> None:
    """Joint moves' rates from their profile, in place: q_dot = dq s_dot, q_ddot = dq s_ddot [rad/s, rad/s^2].

    Exact (the sampled joints are q(s) to ~1e-9 rad, tests/test_joint_moves.py), where the IK
    differences of DK poses carry the DK's noise (~1e-12 m / du^2) into q_ddot. Rows whose pose
    the DK lost stay NaN (fail closed).
    """
    for k, piece in enumerate(pieces):
        if not isinstance(piece.path, JointPath) or bounds[k + 1] == bounds[k]:
            continue
        rows = slice(bounds[k], bounds[k + 1])
        dq = piece.path.q_end - piece.path.q_start
        resolved = np.asarray(np.isfinite(poses[rows]).all(axis=1)).reshape(-1, 1)
        qd[rows] = np.where(resolved, dq * u_dot[rows, None], np.nan)
        qdd[rows] = np.where(resolved, dq * u_ddot[rows, None], np.nan)


def piece_poses(piece: Piece, local_t: FloatArray) -> FloatArray:
    """The programme's poses (M, 6) [m, rad] of ``piece`` at its local times (M,) [s] (TCP poses
    with a tool), through the piece's own timing."""
    if isinstance(piece.path, HoldPath):
        return piece.path.poses(local_t)
    return piece.path.poses(_path_parameter(piece, np.asarray(local_t, dtype=float))[0])


def _path_parameter(piece: Piece, local_t: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """u, du/dt, d2u/dt2 at local times [s] of a moving piece, and the difference step du per row."""
    n = local_t.size
    if isinstance(piece.path, LinearPath):
        assert piece.profile is not None  # every linear piece is timed
        u, u_dot, u_ddot = piece.profile.evaluate(local_t)
        scale = max(piece.path.length_m, piece.path.angle_rad, 1e-9)
        return u, u_dot, u_ddot, np.full(n, min(POSE_STEP / scale, 1e-3))
    if isinstance(piece.path, JointPath):
        assert piece.profile is not None  # every joint piece is timed
        u, u_dot, u_ddot = piece.profile.evaluate(local_t)
        return u, u_dot, u_ddot, np.full(n, min(POSE_STEP / max(piece.path.travel_rad, 1e-9), 1e-3))
    return local_t, np.ones(n), np.zeros(n), np.full(n, TIME_STEP_S)
