"""Compiled Newton iteration for a 6-UPS robot's direct kinematics (leg lengths -> platform pose).

The Hexa's residual and Jacobian (:mod:`hexa_check.kinematics.direct_kernel`) with the legs'
lower ends fixed at the base joints A_i and the leg lengths as the lengths:
f_i(p) = (|C_i(p) - A_i|^2 - L_i^2) / (2 L_i) [m], df_i/dp_k = (C_i - A_i) . dC_i/dp_k / L_i.
A 6-UPS leg has no elbow, so the assembly mode is told by det(J) and by the step length alone.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hexa_check.kinematics.direct_kernel import (
    DK_BRANCH_JUMP,
    DK_NOT_CONVERGED,
    DK_NOT_FINITE,
    DK_OK,
    _jacobian,
    _residual,
    _solve6,
)
from hexa_check.kinematics.jit import FAST, inline
from hexa_check.kinematics.leg_ik import pose_finite
from hexa_check.kinematics.ups_kernels import MIN_LEG_LENGTH_M


@inline
def _newton(lengths, p, A, c, tol_m, max_iter, J, f, dx):
    """Newton from pose p (6, updated in place) for leg lengths (6) [m]: (status, det J, max |f_i| [m])."""
    det = 0.0
    residual = np.inf
    for _ in range(max_iter + 1):
        residual = _residual(p, A, lengths, c, f)
        if not residual < 1e3:  # diverged (or NaN)
            return DK_NOT_CONVERGED, 0.0, residual
        if residual < tol_m:
            if det == 0.0:
                _jacobian(p, A, lengths, c, J)
                det = _solve6(J, f, dx)
            return DK_OK, det, residual
        _jacobian(p, A, lengths, c, J)
        det = _solve6(J, f, dx)
        if det == 0.0:
            return DK_NOT_CONVERGED, 0.0, residual
        for k in range(6):
            p[k] += dx[k]
    return DK_NOT_CONVERGED, det, residual


@njit(cache=True, error_model="numpy", fastmath=FAST, nogil=True)
def direct_kernel(joints, guesses, restart, A, c, tol_m, max_iter, jump_m, out_poses, out_status, out_residual):
    """Direct kinematics of every row of leg lengths ``joints`` (N, 6) [m], warm-started sample to
    sample; the same contract as direct_kernel.direct_kernel (restarts, extrapolation, branch jumps)."""
    J = np.empty((6, 6))
    f = np.empty(6)
    dx = np.empty(6)
    p = np.empty(6)
    prev_sign = 0.0
    n_ok = 0
    for n in range(joints.shape[0]):
        if restart[n]:
            n_ok = 0
            prev_sign = 0.0
        positive = True
        for i in range(6):
            positive = positive and joints[n, i] > MIN_LEG_LENGTH_M
        if not (pose_finite(joints[n]) and positive):
            out_poses[n, :] = np.nan
            out_status[n] = DK_NOT_FINITE
            out_residual[n] = np.nan
            n_ok = 0
            continue
        if n_ok == 0:
            for k in range(6):
                p[k] = guesses[n, k]
        elif n_ok == 1:
            for k in range(6):
                p[k] = out_poses[n - 1, k]
        else:
            for k in range(6):
                p[k] = 2.0 * out_poses[n - 1, k] - out_poses[n - 2, k]
        status, det, residual = _newton(joints[n], p, A, c, tol_m, max_iter, J, f, dx)
        out_residual[n] = residual
        if status != DK_OK:
            out_poses[n, :] = np.nan
            out_status[n] = status
            n_ok = 0
            prev_sign = 0.0
            continue
        for k in range(6):
            out_poses[n, k] = p[k]
        sign = 1.0 if det > 0.0 else -1.0
        if prev_sign != 0.0 and sign != prev_sign:
            status = DK_BRANCH_JUMP
        if n_ok >= 2:
            step, before = 0.0, 0.0
            for k in range(6):
                step = max(step, abs(p[k] - out_poses[n - 1, k]))
                before = max(before, abs(out_poses[n - 1, k] - out_poses[n - 2, k]))
            if step > jump_m + 3.0 * before:
                status = DK_BRANCH_JUMP
        out_status[n] = status
        prev_sign = sign
        n_ok += 1
