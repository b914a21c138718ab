"""The literal per-sample form of the paper, kept as the independent reference.

One pose at a time, plain numpy: IK by the textbook atan2/acos formula, the six normalised
wrenches w_i = [C_i x s_i; s_i] (axis order), the 6x6 Gramian M = sum w_i w_i^T (paper eq. 10),
and the eigenvalues xi of M^-1 D (paper eq. 16), lambda = 1/xi. Slow on purpose: used by the
tests and as the baseline of ``make bench``, never by the tool itself.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.model import PusGeometry, Robot, UpsGeometry

D = np.diag([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])


def literal_wrenches(robot: Robot, pose: ArrayLike) -> NDArray[np.float64] | None:
    """The six normalised rod wrenches (6, 6), one per row, or None if the pose is unreachable.

    On a 6-UPS robot the legs are the lines from A_i to C_i (s_i = (C_i - A_i) / |C_i - A_i|).
    """
    pose = np.asarray(pose, dtype=float)
    R = rpy_to_matrix(pose[3:])
    if isinstance(robot.geometry, PusGeometry):  # slider q = d.u + branch sqrt((d.u)^2 - |d|^2 + l^2)
        pus = robot.geometry
        C = pose[:3] + pus.platform_joints @ R.T
        d = C - pus.rail_points
        du = np.sum(d * pus.rail_directions, axis=1)
        disc = du**2 - np.sum(d * d, axis=1) + pus.rod_lengths**2
        if np.any(disc < 0):
            return None
        q = du + pus.slider_branch * np.sqrt(disc)
        s = (d - q[:, None] * pus.rail_directions) / pus.rod_lengths[:, None]
        return np.hstack([np.cross(C, s), s])
    if isinstance(robot.geometry, UpsGeometry):
        ups = robot.geometry
        C = pose[:3] + ups.platform_joints @ R.T
        s = C - ups.base_joints
        s /= np.linalg.norm(s, axis=1, keepdims=True)
        return np.hstack([np.cross(C, s), s])
    g = robot.hexa
    wrenches = np.empty((6, 6))
    for i in range(6):
        Ci = pose[:3] + R @ g.platform_joints[i]
        d = Ci - g.base_joints[i]
        e1 = g.arm_zero[i]
        e2 = np.cross(g.drive_axes[i], e1)
        a, l = g.arm_lengths[i], g.rod_lengths[i]
        P, Q, K = 2 * a * d @ e1, 2 * a * d @ e2, d @ d + a * a - l * l
        if abs(K) > np.hypot(P, Q):
            return None
        q = np.arctan2(Q, P) + g.elbow_branch * np.arccos(K / np.hypot(P, Q))
        Bi = g.base_joints[i] + a * (np.cos(q) * e1 + np.sin(q) * e2)
        si = (Ci - Bi) / l
        wrenches[i, :3] = np.cross(Ci, si)
        wrenches[i, 3:] = si
    return wrenches


def literal_lambdas(robot: Robot, pose: ArrayLike) -> NDArray[np.float64]:
    """The three finite lambda of det(M - lambda D) = 0, ascending [m^2], via eig(M^-1 D) (eq. 16)."""
    wrenches = literal_wrenches(robot, pose)
    if wrenches is None:
        return np.full(3, np.nan)
    M = wrenches.T @ wrenches
    xi = np.linalg.eigvals(np.linalg.inv(M) @ D)
    xi = np.sort(np.real(xi))[-3:]  # three nonzero roots; the other three are 0
    return np.sort(1.0 / xi)


def literal_index(robot: Robot, pose: ArrayLike) -> float:
    """I = sqrt(lambda_min) [m] at one pose by the literal 6x6 form (NaN if unreachable)."""
    return float(np.sqrt(literal_lambdas(robot, pose)[0]))
