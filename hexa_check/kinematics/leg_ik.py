"""Leg inverse kinematics in closed form (docs/domain.md, "Leg inverse kinematics"), compiled.

q = alpha + branch * beta with alpha = atan2(Q, P), beta = acos(K / sqrt(P^2 + Q^2)), evaluated
without trigonometry. ``rotation_entries``, ``leg`` and ``pose_finite`` are inlined helpers the other
kernels share; ``leg_kernel`` solves the six legs at every pose.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.jit import inline, kernel
from hexa_check.kinematics.status import (
    LEG_SINGULAR_MARGIN,
    STATUS_LEG_SINGULAR,
    STATUS_NOT_FINITE,
    STATUS_OK,
    STATUS_UNREACHABLE,
)


@inline
def rpy_rate_axes(pitch, yaw):
    """The platform's angular velocity per unit rate of roll, pitch and yaw (rows: Rz Ry x, Rz y,
    z) at ``pitch``, ``yaw`` [rad], for the RPY convention of :func:`rotation_entries`."""
    cth, sth = math.cos(pitch), math.sin(pitch)
    cph, sph = math.cos(yaw), math.sin(yaw)
    return ((cph * cth, sph * cth, -sth), (-sph, cph, 0.0), (0.0, 0.0, 1.0))


@inline
def rotation_entries(roll, pitch, yaw):
    """The nine entries of R = Rz(yaw) Ry(pitch) Rx(roll), row-major."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return (
        cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
        -sp, cp * sr, cp * cr,
    )  # fmt: skip


@inline
def leg(i, pose, R, A, E1, E2, a, l, c, branch):
    """Leg i at one pose: (status, C_i (3), s_i (3), cos q_i, sin q_i); C_i in the base frame."""
    c0 = pose[0] + R[0] * c[i, 0] + R[1] * c[i, 1] + R[2] * c[i, 2]
    c1 = pose[1] + R[3] * c[i, 0] + R[4] * c[i, 1] + R[5] * c[i, 2]
    c2 = pose[2] + R[6] * c[i, 0] + R[7] * c[i, 1] + R[8] * c[i, 2]
    d0, d1, d2 = c0 - A[i, 0], c1 - A[i, 1], c2 - A[i, 2]
    P = 2.0 * a[i] * (d0 * E1[i, 0] + d1 * E1[i, 1] + d2 * E1[i, 2])
    Q = 2.0 * a[i] * (d0 * E2[i, 0] + d1 * E2[i, 1] + d2 * E2[i, 2])
    K = d0 * d0 + d1 * d1 + d2 * d2 + a[i] * a[i] - l[i] * l[i]
    h = math.sqrt(P * P + Q * Q)
    status = STATUS_OK
    if not (h > 0.0 and abs(K) <= h and h < math.inf):  # also catches NaN and overflow
        status = STATUS_UNREACHABLE
        h = 1.0
        K = 0.0
    ratio = K / h
    if status == STATUS_OK and 1.0 - abs(ratio) < LEG_SINGULAR_MARGIN:
        status = STATUS_LEG_SINGULAR
    sb = branch * math.sqrt(max(0.0, 1.0 - ratio * ratio))
    ca, sa = P / h, Q / h
    cq = ca * ratio - sa * sb
    sq = sa * ratio + ca * sb
    inv_l = 1.0 / l[i]
    s0 = (c0 - A[i, 0] - a[i] * (cq * E1[i, 0] + sq * E2[i, 0])) * inv_l
    s1 = (c1 - A[i, 1] - a[i] * (cq * E1[i, 1] + sq * E2[i, 1])) * inv_l
    s2 = (c2 - A[i, 2] - a[i] * (cq * E1[i, 2] + sq * E2[i, 2])) * inv_l
    return status, c0, c1, c2, s0, s1, s2, cq, sq


@inline
def pose_finite(pose):
    ok = True
    for k in range(6):
        ok = ok and math.isfinite(pose[k])
    return ok


@kernel
def leg_kernel(poses, A, U, E1, E2, a, l, c, branch, out_q, out_elbows, out_joints, out_rods, out_status):
    """Joint angles q (N, 6) [rad, in (-pi, pi]], elbows B, platform joints C and rod directions s (N, 6, 3)."""
    for n in range(poses.shape[0]):
        pose = poses[n]
        if not pose_finite(pose):
            out_status[n] = STATUS_NOT_FINITE
            out_q[n, :] = np.nan
            out_elbows[n, :, :] = np.nan
            out_joints[n, :, :] = np.nan
            out_rods[n, :, :] = np.nan
            continue
        R = rotation_entries(pose[3], pose[4], pose[5])
        status = STATUS_OK
        for i in range(6):
            st, c0, c1, c2, s0, s1, s2, cq, sq = leg(i, pose, R, A, E1, E2, a, l, c, branch)
            status = max(status, st)
            out_q[n, i] = math.atan2(sq, cq)
            out_joints[n, i, 0], out_joints[n, i, 1], out_joints[n, i, 2] = c0, c1, c2
            out_rods[n, i, 0], out_rods[n, i, 1], out_rods[n, i, 2] = s0, s1, s2
            for r in range(3):
                out_elbows[n, i, r] = A[i, r] + a[i] * (cq * E1[i, r] + sq * E2[i, r])
        out_status[n] = status
        if status == STATUS_UNREACHABLE:
            out_q[n, :] = np.nan
            out_elbows[n, :, :] = np.nan
            out_rods[n, :, :] = np.nan
