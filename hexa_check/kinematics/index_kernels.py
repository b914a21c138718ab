"""The power-inspired index I = sqrt(lambda_min) per pose, its eigen-detail and gradient, compiled.

The index is the smallest eigenvalue of the Schur complement of the Gramian (docs/domain.md, "The
power-inspired measure"); the gradient by the envelope theorem (docs/domain.md, "Gradient").
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.eigen3 import eigenvalues, eigenvector
from hexa_check.kinematics.gramian import gramian, least_constrained_translation
from hexa_check.kinematics.jit import kernel
from hexa_check.kinematics.leg_ik import pose_finite, rpy_rate_axes
from hexa_check.kinematics.status import STATUS_NOT_FINITE, STATUS_TRANSLATIONAL, STATUS_UNREACHABLE


@kernel
def index_kernel(poses, A, U, E1, E2, a, l, c, branch, out_index, out_status):
    """I = sqrt(lambda_min) [m] for each pose of ``poses`` (N, 6); status per pose.

    I is NaN where the pose is not finite or unreachable, 0 at a translational singularity.
    """
    G = np.empty(21)
    legs = np.empty((6, 8))
    for n in range(poses.shape[0]):
        pose = poses[n]
        status = STATUS_NOT_FINITE
        if pose_finite(pose):
            status, S, _ = gramian(pose, A, E1, E2, a, l, c, branch, G, legs)
        out_status[n] = status
        if status >= STATUS_UNREACHABLE:
            out_index[n] = np.nan
        elif status == STATUS_TRANSLATIONAL:
            out_index[n] = 0.0
        else:
            lam0, _, _ = eigenvalues(S)
            out_index[n] = math.sqrt(max(lam0, 0.0))


@kernel
def index_detail_kernel(
    poses, A, U, E1, E2, a, l, c, branch, want_gradient, out_index, out_lambdas, out_twist, out_gradient, out_status
):
    """I, the three lambda (ascending) [m^2], the least-constrained twist [omega; v] and dI/dp (6).

    dI/dp is per [x y z roll pitch yaw] in [m/m, m/rad]; NaN where I = 0 (undefined there).
    """
    G = np.empty(21)
    legs = np.empty((6, 8))  # C (3), s (3), cos q, sin q per leg
    for n in range(poses.shape[0]):
        pose = poses[n]
        out_gradient[n, :] = np.nan
        status = STATUS_NOT_FINITE
        if pose_finite(pose):
            status, S, Ci = gramian(pose, A, E1, E2, a, l, c, branch, G, legs)
        out_status[n] = status
        if status >= STATUS_UNREACHABLE:
            out_index[n] = np.nan
            out_lambdas[n, :] = np.nan
            out_twist[n, :] = np.nan
            continue
        if status == STATUS_TRANSLATIONAL:
            out_index[n] = 0.0
            out_lambdas[n, :] = 0.0
            out_twist[n, :] = np.nan
            continue
        lam0, lam1, lam2 = eigenvalues(S)
        index = math.sqrt(max(lam0, 0.0))
        out_index[n] = index
        out_lambdas[n, 0], out_lambdas[n, 1], out_lambdas[n, 2] = lam0, lam1, lam2
        w0, w1, w2 = eigenvector(S, lam0)
        v0, v1, v2 = least_constrained_translation(G, Ci, w0, w1, w2)
        out_twist[n, 0], out_twist[n, 1], out_twist[n, 2] = w0, w1, w2
        out_twist[n, 3], out_twist[n, 4], out_twist[n, 5] = v0, v1, v2
        if not want_gradient or not index > 0.0:
            continue
        o = rpy_rate_axes(pose[4], pose[5])
        g = np.zeros(6)
        for i in range(6):
            c0, c1, c2, s0, s1, s2, cq, sq = (
                legs[i, 0],
                legs[i, 1],
                legs[i, 2],
                legs[i, 3],
                legs[i, 4],
                legs[i, 5],
                legs[i, 6],
                legs[i, 7],
            )
            m0 = c1 * s2 - c2 * s1
            m1 = c2 * s0 - c0 * s2
            m2 = c0 * s1 - c1 * s0
            ws = m0 * w0 + m1 * w1 + m2 * w2 + s0 * v0 + s1 * v1 + s2 * v2
            # elbow tangent b' = a (-sin q e1 + cos q e2); dq = (s . dC) / (s . b')
            bp0 = a[i] * (-sq * E1[i, 0] + cq * E2[i, 0])
            bp1 = a[i] * (-sq * E1[i, 1] + cq * E2[i, 1])
            bp2 = a[i] * (-sq * E1[i, 2] + cq * E2[i, 2])
            inv_sbp = 1.0 / (s0 * bp0 + s1 * bp1 + s2 * bp2)
            inv_l = 1.0 / l[i]
            r0, r1, r2 = c0 - pose[0], c1 - pose[1], c2 - pose[2]
            for k in range(6):
                if k < 3:
                    dc0 = 1.0 if k == 0 else 0.0
                    dc1 = 1.0 if k == 1 else 0.0
                    dc2 = 1.0 if k == 2 else 0.0
                else:  # dC = omega_k x (C - t)
                    ok0, ok1, ok2 = o[k - 3]
                    dc0 = ok1 * r2 - ok2 * r1
                    dc1 = ok2 * r0 - ok0 * r2
                    dc2 = ok0 * r1 - ok1 * r0
                dq = (s0 * dc0 + s1 * dc1 + s2 * dc2) * inv_sbp
                ds0 = (dc0 - bp0 * dq) * inv_l
                ds1 = (dc1 - bp1 * dq) * inv_l
                ds2 = (dc2 - bp2 * dq) * inv_l
                dm0 = dc1 * s2 - dc2 * s1 + c1 * ds2 - c2 * ds1
                dm1 = dc2 * s0 - dc0 * s2 + c2 * ds0 - c0 * ds2
                dm2 = dc0 * s1 - dc1 * s0 + c0 * ds1 - c1 * ds0
                dws = dm0 * w0 + dm1 * w1 + dm2 * w2 + ds0 * v0 + ds1 * v1 + ds2 * v2
                g[k] += 2.0 * ws * dws
        for k in range(6):
            out_gradient[n, k] = g[k] / (2.0 * index)
