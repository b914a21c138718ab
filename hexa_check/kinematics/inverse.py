"""Inverse kinematics over N poses: joint angles, elbows, reach and joint-limit checks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics import kernels
from hexa_check.kinematics.architecture import kinematics_of
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.kinematics.threads import run_rows
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LegLimits:
    """Joint angles and every limit at N poses (SI); what the checks need, per sample."""

    joints: FloatArray  #: active joint angles q, shape (N, 6) [rad], in (-pi, pi]; NaN if unreachable
    status: NDArray[np.int8]  #: kernels.STATUS_* per pose, shape (N,)
    universal_cos: FloatArray  #: cosine of the rod's angle from the universal joint's cone axis, (N, 6)
    spherical_cos: FloatArray  #: cosine of the rod's angle from the spherical joint's cone axis, (N, 6)
    within_limits: NDArray[np.bool_]  #: reachable and inside every active and passive limit, (N,)
    #: the active joints' limits per row, (N, 6) [rad] (6-UPS, 6-PUS: [m]): the robot's, broadcast
    #: (a view that holds no memory of its own; its rows taken are copies)
    joint_lower: FloatArray
    joint_upper: FloatArray

    def take(self, rows: NDArray[np.intp]) -> LegLimits:
        """The rows ``rows`` of every array."""
        return LegLimits(*(getattr(self, name)[rows] for name in LegLimits.__dataclass_fields__))

    @property
    def joint_margin(self) -> FloatArray:
        """Distance of q to its nearer limit, negative outside, (N, 6) [rad]; NaN where unreachable.

        Computed on each call, as the kernels compute it (``min(q - lower, upper - q)``, the same
        two roundings, so the same bits), rather than kept: a long programme's samples held it as
        one more (N, 6) array through the whole check.
        """
        return np.minimum(self.joints - self.joint_lower, self.joint_upper - self.joints)

    @property
    def reachable(self) -> NDArray[np.bool_]:
        """Every leg closes and none sits on a leg (inverse) singularity, shape (N,)."""
        return self.status == kernels.STATUS_OK

    @property
    def universal_angle(self) -> FloatArray:
        """Rod angle from the universal joint's cone axis, (N, 6) [rad]."""
        return np.arccos(np.clip(self.universal_cos, -1.0, 1.0))

    @property
    def spherical_angle(self) -> FloatArray:
        """Rod angle from the spherical joint's cone axis, (N, 6) [rad]."""
        return np.arccos(np.clip(self.spherical_cos, -1.0, 1.0))


@dataclass(frozen=True)
class LegSolution:
    """The six legs at N poses (SI). Unreachable poses hold NaN in joints, elbows and rods.

    Platform joints C_i = p + R c_i are finite wherever the pose is: they need no leg to close.
    """

    poses: FloatArray  #: shape (N, 6) [m, rad]
    elbows: FloatArray  #: B_i in the base frame, shape (N, 6, 3) [m]
    platform_joints: FloatArray  #: C_i in the base frame, shape (N, 6, 3) [m]
    rods: FloatArray  #: unit rod directions s_i = (C_i - B_i) / l_i, shape (N, 6, 3)
    limits: LegLimits
    universal_limit: float  #: [rad]
    spherical_limit: float  #: [rad]

    @property
    def joints(self) -> FloatArray:
        """Active joint angles q, shape (N, 6) [rad]."""
        return self.limits.joints

    @property
    def status(self) -> NDArray[np.int8]:
        """kernels.STATUS_* per pose, shape (N,)."""
        return self.limits.status

    @property
    def joint_margin(self) -> FloatArray:
        """Distance of q to its nearer limit, negative outside, (N, 6) [rad]."""
        return self.limits.joint_margin

    @property
    def universal_angle(self) -> FloatArray:
        """Rod angle from the universal joint's cone axis, (N, 6) [rad]."""
        return self.limits.universal_angle

    @property
    def spherical_angle(self) -> FloatArray:
        """Rod angle from the spherical joint's cone axis, (N, 6) [rad]."""
        return self.limits.spherical_angle

    @property
    def reachable(self) -> NDArray[np.bool_]:
        """Every leg closes and none sits on a leg (inverse) singularity, shape (N,)."""
        return self.limits.reachable

    @property
    def within_limits(self) -> NDArray[np.bool_]:
        """Reachable, active joints inside their range, passive joints inside their cones, (N,)."""
        return self.limits.within_limits


def limits_kernel_args(robot: Robot) -> tuple[object, ...]:
    """The robot's arguments of its architecture's limits kernel, between the poses and the
    outputs: geometry, active joint limits [rad], cone axes and the cosines of the half angles."""
    return (
        *robot.geometry,
        np.ascontiguousarray(robot.joint_limits[:, 0]),
        np.ascontiguousarray(robot.joint_limits[:, 1]),
        np.ascontiguousarray(robot.universal_cone_axes),
        float(np.cos(robot.universal_cone_half_angle)),
        np.ascontiguousarray(robot.spherical_cone_axes),
        float(np.cos(robot.spherical_cone_half_angle)),
    )


def leg_limits(robot: Robot, poses: ArrayLike) -> LegLimits:
    """Joint angles and limit state at ``poses`` (N, 6) [m, rad], in one compiled pass."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    q = np.empty((n, 6))
    status = np.empty(n, dtype=np.int8)
    margin = np.empty((n, 6))
    universal = np.empty((n, 6))
    spherical = np.empty((n, 6))
    within = np.empty(n, dtype=np.bool_)
    args = limits_kernel_args(robot)
    run_rows(kinematics_of(robot).limits, (poses,), args, (q, status, margin, universal, spherical, within))
    del margin  # LegLimits.joint_margin computes it again, the same, from q
    lower, upper = (np.broadcast_to(robot.joint_limits[:, j], (n, 6)) for j in (0, 1))
    return LegLimits(q, status, universal, spherical, within, lower, upper)


def passive_joints_inside(robot: Robot, poses: ArrayLike) -> NDArray[np.bool_]:
    """Reachable with every passive joint inside its cone (active joints not checked), (N,)."""
    limits = leg_limits(robot, poses)
    with np.errstate(invalid="ignore"):  # NaN cosines (unreachable) compare False
        universal = (limits.universal_cos >= np.cos(robot.universal_cone_half_angle)).all(axis=1)
        spherical = (limits.spherical_cos >= np.cos(robot.spherical_cone_half_angle)).all(axis=1)
    return np.asarray(limits.reachable & universal & spherical, dtype=np.bool_)


def solve_legs(robot: Robot, poses: ArrayLike) -> LegSolution:
    """Closed-form IK of ``robot`` at ``poses`` (N, 6) [m, rad] (docs/domain.md, "Leg inverse kinematics")."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    q = np.empty((n, 6))
    elbows = np.empty((n, 6, 3))
    joints = np.empty((n, 6, 3))
    rods = np.empty((n, 6, 3))
    status = np.empty(n, dtype=np.int8)
    run_rows(kinematics_of(robot).legs, (poses,), robot.geometry, (q, elbows, joints, rods, status))
    return LegSolution(
        poses=poses,
        elbows=elbows,
        platform_joints=joints,
        rods=rods,
        limits=leg_limits(robot, poses),
        universal_limit=robot.universal_cone_half_angle,
        spherical_limit=robot.spherical_cone_half_angle,
    )


def arm_frames(robot: Robot, elbows: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Arm frame axes (x along the arm, y = u x x, z = u), each shape (N, 6, 3) (6-RUS only)."""
    g = robot.hexa
    x_arm = (elbows - g.base_joints) / g.arm_lengths[:, None]
    z_arm = np.broadcast_to(g.drive_axes, x_arm.shape)
    y_arm = np.cross(z_arm, x_arm)
    return x_arm, y_arm, z_arm
