"""Joint angles, active-limit margins and passive-joint cone cosines per pose, compiled."""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.jit import inline, kernel
from hexa_check.kinematics.leg_ik import leg, pose_finite, rotation_entries
from hexa_check.kinematics.status import STATUS_NOT_FINITE, STATUS_OK, STATUS_UNREACHABLE


@inline
def cone_cosines(i, R, U, E1, E2, cq, sq, s0, s1, s2, u_axes, s_axes):
    """Cosines of rod i's angles from its universal-joint and spherical-joint cone axes.

    Universal joint: the rod in the arm frame (x along the arm, y = u x x, z = u); spherical
    joint: the rod in the platform frame (R^T s).
    """
    x0, x1, x2 = cq * E1[i, 0] + sq * E2[i, 0], cq * E1[i, 1] + sq * E2[i, 1], cq * E1[i, 2] + sq * E2[i, 2]
    y0 = U[i, 1] * x2 - U[i, 2] * x1
    y1 = U[i, 2] * x0 - U[i, 0] * x2
    y2 = U[i, 0] * x1 - U[i, 1] * x0
    uc = (
        (s0 * x0 + s1 * x1 + s2 * x2) * u_axes[i, 0]
        + (s0 * y0 + s1 * y1 + s2 * y2) * u_axes[i, 1]
        + (s0 * U[i, 0] + s1 * U[i, 1] + s2 * U[i, 2]) * u_axes[i, 2]
    )
    sc = (
        (R[0] * s0 + R[3] * s1 + R[6] * s2) * s_axes[i, 0]
        + (R[1] * s0 + R[4] * s1 + R[7] * s2) * s_axes[i, 1]
        + (R[2] * s0 + R[5] * s1 + R[8] * s2) * s_axes[i, 2]
    )
    return uc, sc


@kernel
def limits_kernel(
    poses, A, U, E1, E2, a, l, c, branch, lower, upper, u_axes, u_cos, s_axes, s_cos,
    out_q, out_status, out_margin, out_u_cos, out_s_cos, out_within,
):  # fmt: skip
    """Joint angles, limit margins and passive-joint cone cosines per pose.

    out_margin (N, 6): distance of q to its nearer active limit [rad] (negative outside);
    out_u_cos / out_s_cos (N, 6): cosine of the rod's angle from the universal joint's cone axis
    (arm frame x_arm, u x x_arm, u) and from the spherical joint's (platform frame); a joint is
    inside its cone when the cosine is at least ``u_cos`` / ``s_cos`` (cosine of the half-angle).
    out_within (N,): reachable and inside every limit.
    """
    for n in range(poses.shape[0]):
        pose = poses[n]
        if not pose_finite(pose):
            out_status[n] = STATUS_NOT_FINITE
            out_q[n, :] = np.nan
            out_margin[n, :] = np.nan
            out_u_cos[n, :] = np.nan
            out_s_cos[n, :] = np.nan
            out_within[n] = False
            continue
        R = rotation_entries(pose[3], pose[4], pose[5])
        status = STATUS_OK
        inside = True
        for i in range(6):
            st, c0, c1, c2, s0, s1, s2, cq, sq = leg(i, pose, R, A, E1, E2, a, l, c, branch)
            status = max(status, st)
            q = math.atan2(sq, cq)
            out_q[n, i] = q
            margin = min(q - lower[i], upper[i] - q)
            out_margin[n, i] = margin
            uc, sc = cone_cosines(i, R, U, E1, E2, cq, sq, s0, s1, s2, u_axes, s_axes)
            out_u_cos[n, i] = uc
            out_s_cos[n, i] = sc
            inside = inside and margin >= 0.0 and uc >= u_cos and sc >= s_cos
        out_status[n] = status
        if status == STATUS_UNREACHABLE:
            out_q[n, :] = np.nan
            out_margin[n, :] = np.nan
            out_u_cos[n, :] = np.nan
            out_s_cos[n, :] = np.nan
            out_within[n] = False
            continue
        out_within[n] = inside and status == STATUS_OK
