"""Compiled per-pose constants for the certified bounds of hexa_check.index.bounds.

Per pose: sigma_b = sqrt(lambda_min(C)) (C = sum s_i s_i^T, the smallest singular value of the
force block W_b of the wrench matrix), |W_a|_F (the moment block about the platform centre,
rows (R c_i) x s_i) and each leg's conditioning g_i = |s_i . t_i| (t_i the unit tangent of the
elbow circle; g_i = 0 is a leg singularity). Written like hexa_check.kinematics.kernels.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.kernels import _eigenvalues, _kernel, _leg, _pose_finite, _rotation

#: relative slack taken off lambda_min(C) for its floating-point error (of trace(C))
EIGEN_SLACK = 1e-12


@_kernel
def neighbourhood_kernel(poses, A, U, E1, E2, a, l, c, branch, out_sigma_b, out_wa, out_g):  # type: ignore[no-untyped-def]
    """sigma_b (N,), |W_a|_F (N,) [m] and leg conditioning g (N, 6) at ``poses`` (N, 6).

    NaN where the pose is not finite or a leg does not close (the caller fails closed).
    """
    for n in range(poses.shape[0]):
        pose = poses[n]
        if not _pose_finite(pose):
            out_sigma_b[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            continue
        R = _rotation(pose[3], pose[4], pose[5])
        c00 = c01 = c02 = c11 = c12 = c22 = 0.0
        wa = 0.0
        closed = True
        for i in range(6):
            st, c0, c1, c2, s0, s1, s2, cq, sq = _leg(i, pose, R, A, E1, E2, a, l, c, branch)
            if st == 3:  # kernels.STATUS_UNREACHABLE
                closed = False
            r0, r1, r2 = c0 - pose[0], c1 - pose[1], c2 - pose[2]  # R c_i
            m0 = r1 * s2 - r2 * s1
            m1 = r2 * s0 - r0 * s2
            m2 = r0 * s1 - r1 * s0
            wa += m0 * m0 + m1 * m1 + m2 * m2
            c00 += s0 * s0
            c01 += s0 * s1
            c02 += s0 * s2
            c11 += s1 * s1
            c12 += s1 * s2
            c22 += s2 * s2
            t0 = -sq * E1[i, 0] + cq * E2[i, 0]
            t1 = -sq * E1[i, 1] + cq * E2[i, 1]
            t2 = -sq * E1[i, 2] + cq * E2[i, 2]
            out_g[n, i] = abs(s0 * t0 + s1 * t1 + s2 * t2)
        if not closed:
            out_sigma_b[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            continue
        lam0, _, _ = _eigenvalues((c00, c01, c02, c11, c12, c22))
        lam0 -= EIGEN_SLACK * (c00 + c11 + c22)
        out_sigma_b[n] = math.sqrt(lam0) if lam0 > 0.0 else 0.0
        out_wa[n] = math.sqrt(wa)
