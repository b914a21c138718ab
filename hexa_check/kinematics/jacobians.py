"""Jacobians of the Hexa: J_x (rod wrenches) and J_q (actuators), q_dot = J_q^-1 J_x t.

Twists are in ray order t = [omega; v_O] with v_O the velocity of the platform point at the
base origin (paper eq. 1); rows of J_x are the normalised rod wrenches in axis order,
w_i = [C_i x s_i; s_i] (paper eq. 6-7). J_q is diagonal: J_q,ii = s_i . dB_i/dq_i [m/rad].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.inverse import LegSolution
from hexa_check.kinematics.rotation import angular_velocity_basis
from hexa_check.robot.model import PusGeometry, Robot

FloatArray = NDArray[np.float64]


def direct_jacobian(legs: LegSolution) -> FloatArray:
    """J_x, shape (N, 6, 6): row i is w_i = [C_i x s_i; s_i] (v_i = J_x t, paper eq. 6)."""
    moments = np.cross(legs.platform_joints, legs.rods)
    return np.concatenate([moments, legs.rods], axis=-1)


def inverse_jacobian_diagonal(robot: Robot, legs: LegSolution) -> FloatArray:
    """Diagonal of J_q, shape (N, 6): s_i . a_i (-sin q_i e1_i + cos q_i e2_i) [m/rad] on a 6-RUS
    robot; 1 on a 6-UPS robot (the actuator rate is the leg's length rate, s_i . dC_i/dt); s_i . u_i
    on a 6-PUS robot (the slider's rail direction)."""
    if isinstance(robot.geometry, PusGeometry):
        return np.sum(legs.rods * robot.geometry.rail_directions, axis=-1)
    if robot.prismatic:
        return np.ones(legs.joints.shape)
    g = robot.hexa
    q = legs.joints[..., None]
    tangent = g.arm_lengths[:, None] * (-np.sin(q) * g.arm_zero + np.cos(q) * g.arm_normal)
    return np.sum(legs.rods * tangent, axis=-1)


def twist_from_pose_rate(poses: FloatArray, pose_rates: FloatArray) -> FloatArray:
    """Ray-order twists [omega; v_O], shape (N, 6), from d/dt [x y z roll pitch yaw] (N, 6).

    v_O is the velocity of the body point at the base origin: v_O = v_t - omega x t.
    """
    omega = np.einsum("nij,nj->ni", angular_velocity_basis(poses[:, 3:]), pose_rates[:, 3:])
    v_origin = pose_rates[:, :3] - np.cross(omega, poses[:, :3])
    return np.concatenate([omega, v_origin], axis=-1)


def joint_rates(robot: Robot, legs: LegSolution, pose_rates: FloatArray) -> FloatArray:
    """Actuator rates q_dot [rad/s], shape (N, 6), for pose rates (N, 6) [m/s, rad/s]."""
    twist = twist_from_pose_rate(legs.poses, pose_rates)
    rod_speeds = np.einsum("nij,nj->ni", direct_jacobian(legs), twist)
    return rod_speeds / inverse_jacobian_diagonal(robot, legs)
