"""Inverse kinematics over N poses: joint angles, elbows, reach and joint-limit checks."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics import kernels
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LegSolution:
    """The six legs at N poses (SI). Unreachable poses hold NaN in joints, elbows and rods.

    Platform joints C_i = p + R c_i are finite wherever the pose is: they need no leg to close.
    """

    poses: FloatArray  #: shape (N, 6) [m, rad]
    joints: FloatArray  #: active joint angles q, shape (N, 6) [rad], in (-pi, pi]
    elbows: FloatArray  #: B_i in the base frame, shape (N, 6, 3) [m]
    platform_joints: FloatArray  #: C_i in the base frame, shape (N, 6, 3) [m]
    rods: FloatArray  #: unit rod directions s_i = (C_i - B_i) / l_i, shape (N, 6, 3)
    status: NDArray[np.int8]  #: kernels.STATUS_* per pose, shape (N,)
    joint_margin: FloatArray  #: distance of q to its nearer limit, negative outside, (N, 6) [rad]
    universal_angle: FloatArray  #: rod angle from the universal joint's cone axis, (N, 6) [rad]
    spherical_angle: FloatArray  #: rod angle from the spherical joint's cone axis, (N, 6) [rad]
    universal_limit: float  #: [rad]
    spherical_limit: float  #: [rad]

    @property
    def reachable(self) -> NDArray[np.bool_]:
        """Every leg closes and none sits on a leg (inverse) singularity, shape (N,)."""
        return self.status == kernels.STATUS_OK

    @property
    def within_limits(self) -> NDArray[np.bool_]:
        """Reachable, active joints inside their range, passive joints inside their cones, (N,)."""
        with np.errstate(invalid="ignore"):
            inside = (
                (self.joint_margin >= 0.0).all(axis=1)
                & (self.universal_angle <= self.universal_limit).all(axis=1)
                & (self.spherical_angle <= self.spherical_limit).all(axis=1)
            )
        return self.reachable & inside


def solve_legs(robot: Robot, poses: ArrayLike) -> LegSolution:
    """Closed-form IK of ``robot`` at ``poses`` (N, 6) [m, rad] (DOMAIN.md, "Leg inverse kinematics")."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    q = np.empty((n, 6))
    elbows = np.empty((n, 6, 3))
    joints = np.empty((n, 6, 3))
    rods = np.empty((n, 6, 3))
    status = np.empty(n, dtype=np.int8)
    kernels.leg_kernel(poses, *robot.geometry, q, elbows, joints, rods, status)
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    margin = np.minimum(q - lo, hi - q)
    universal, spherical = passive_joint_angles(robot, poses, elbows, rods)
    return LegSolution(
        poses=poses,
        joints=q,
        elbows=elbows,
        platform_joints=joints,
        rods=rods,
        status=status,
        joint_margin=margin,
        universal_angle=universal,
        spherical_angle=spherical,
        universal_limit=robot.universal_cone_half_angle,
        spherical_limit=robot.spherical_cone_half_angle,
    )


def arm_frames(robot: Robot, elbows: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Arm frame axes (x along the arm, y = u x x, z = u), each shape (N, 6, 3)."""
    g = robot.geometry
    x_arm = (elbows - g.base_joints) / g.arm_lengths[:, None]
    z_arm = np.broadcast_to(g.drive_axes, x_arm.shape)
    y_arm = np.cross(z_arm, x_arm)
    return x_arm, y_arm, z_arm


def passive_joint_angles(
    robot: Robot, poses: FloatArray, elbows: FloatArray, rods: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Rod angles from the universal-joint and spherical-joint cone axes, each (N, 6) [rad]."""
    x_arm, y_arm, z_arm = arm_frames(robot, elbows)
    rod_in_arm = np.stack(
        [np.sum(rods * x_arm, axis=-1), np.sum(rods * y_arm, axis=-1), np.sum(rods * z_arm, axis=-1)], axis=-1
    )
    universal = _angle(rod_in_arm, robot.universal_cone_axes)
    R = rpy_to_matrix(poses[:, 3:])
    rod_in_platform = np.einsum("nji,nkj->nki", R, rods)  # R^T s
    spherical = _angle(rod_in_platform, robot.spherical_cone_axes)
    return universal, spherical


def _angle(vectors: FloatArray, axes: FloatArray) -> FloatArray:
    with np.errstate(invalid="ignore"):
        cosine = np.clip(np.sum(vectors * axes, axis=-1), -1.0, 1.0)
    return np.arccos(cosine)
