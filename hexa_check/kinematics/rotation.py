"""Rotations, vectorised: roll-pitch-yaw R = Rz(yaw) Ry(pitch) Rx(roll) (pinocchio.rpy convention), rotation vectors.

Also the rotation vector of a matrix, its inverse (Rodrigues) and the unwrapping of angles towards a
reference, shared by the move geometry (timing/path.py) and the blends (timing/blend.py).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray


def rpy_to_matrix(rpy: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrices, shape (..., 3, 3), from [roll, pitch, yaw] [rad], shape (..., 3)."""
    rpy = np.asarray(rpy, dtype=float)
    cr, sr = np.cos(rpy[..., 0]), np.sin(rpy[..., 0])
    cp, sp = np.cos(rpy[..., 1]), np.sin(rpy[..., 1])
    cy, sy = np.cos(rpy[..., 2]), np.sin(rpy[..., 2])
    R = np.empty((*rpy.shape[:-1], 3, 3))
    R[..., 0, 0] = cy * cp
    R[..., 0, 1] = cy * sp * sr - sy * cr
    R[..., 0, 2] = cy * sp * cr + sy * sr
    R[..., 1, 0] = sy * cp
    R[..., 1, 1] = sy * sp * sr + cy * cr
    R[..., 1, 2] = sy * sp * cr - cy * sr
    R[..., 2, 0] = -sp
    R[..., 2, 1] = cp * sr
    R[..., 2, 2] = cp * cr
    return R


def matrix_to_rpy(R: ArrayLike) -> NDArray[np.float64]:
    """[roll, pitch, yaw] [rad], shape (..., 3), of rotation matrices (..., 3, 3); pitch in [-pi/2, pi/2]."""
    R = np.asarray(R, dtype=float)
    pitch = np.arcsin(np.clip(-R[..., 2, 0], -1.0, 1.0))
    roll = np.arctan2(R[..., 2, 1], R[..., 2, 2])
    yaw = np.arctan2(R[..., 1, 0], R[..., 0, 0])
    # gimbal lock (pitch = +-90 deg): only roll -+ yaw is defined; take yaw = 0
    locked = np.hypot(R[..., 0, 0], R[..., 1, 0]) < 1e-12
    roll = np.where(locked, np.arctan2(-R[..., 1, 2], R[..., 1, 1]), roll)
    yaw = np.where(locked, 0.0, yaw)
    return np.stack([roll, pitch, yaw], axis=-1)


def angular_velocity_basis(rpy: ArrayLike) -> NDArray[np.float64]:
    """E with omega = E @ d[roll, pitch, yaw]/dt, shape (..., 3, 3): columns Rz Ry x, Rz y, z."""
    rpy = np.asarray(rpy, dtype=float)
    cp, sp = np.cos(rpy[..., 1]), np.sin(rpy[..., 1])
    cy, sy = np.cos(rpy[..., 2]), np.sin(rpy[..., 2])
    E = np.zeros((*rpy.shape[:-1], 3, 3))
    E[..., 0, 0], E[..., 1, 0], E[..., 2, 0] = cy * cp, sy * cp, -sp
    E[..., 0, 1], E[..., 1, 1] = -sy, cy
    E[..., 2, 2] = 1.0
    return E


def rotvec_of(R: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rotation vector (axis * angle) [rad] of one rotation matrix."""
    cos_angle = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    angle = float(np.arccos(cos_angle))
    if angle < 1e-12:
        return np.zeros(3)
    if np.pi - angle < 1e-6:  # near 180 deg: axis from the symmetric part
        B = (R + np.eye(3)) / 2.0
        axis = np.sqrt(np.clip(np.diag(B), 0.0, None))
        k = int(np.argmax(axis))
        axis = B[k] / np.sqrt(B[k, k])
        return axis / np.linalg.norm(axis) * angle
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / (2.0 * np.sin(angle))
    return axis * angle


def exp_so3(rotvecs: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rotation matrices (M, 3, 3) of rotation vectors (M, 3) (Rodrigues)."""
    angle = np.linalg.norm(rotvecs, axis=-1)
    safe = np.where(angle > 0, angle, 1.0)
    k = rotvecs / safe[:, None]
    K = np.zeros((*rotvecs.shape[:-1], 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    s, c = np.sin(angle)[:, None, None], np.cos(angle)[:, None, None]
    return np.eye(3) + s * K + (1 - c) * (K @ K)


def unwrap_towards(rpy: NDArray[np.float64], reference: NDArray[np.float64]) -> NDArray[np.float64]:
    """Shift each angle by multiples of 2 pi to lie within pi of ``reference``."""
    return reference + (rpy - reference + np.pi) % (2 * np.pi) - np.pi
