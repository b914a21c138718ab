"""Compiled Newton iteration for a 6-PUS robot's direct kinematics (slider positions -> platform pose).

The Hexa's residual and Jacobian (:mod:`hexa_check.kinematics.direct_kernel`) with the rods' lower
ends at the sliders B_i = A_i + q_i u_i: f_i(p) = (|C_i(p) - B_i|^2 - l_i^2) / (2 l_i) [m]. A
solution is on this robot's branch only if the closed-form slider position of its legs gives the
joints back (the other root of the leg equation is another working mode).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from hexa_check.kinematics.direct_kernel import (
    BRANCH_TOLERANCE,
    DK_BRANCH_JUMP,
    DK_NOT_CONVERGED,
    DK_NOT_FINITE,
    DK_OK,
    _jacobian,
    _residual,
    _solve6,
)
from hexa_check.kinematics.jit import FAST, inline
from hexa_check.kinematics.leg_ik import pose_finite, rotation_entries
from hexa_check.kinematics.pus_kernels import _leg
from hexa_check.kinematics.status import STATUS_UNREACHABLE


@inline
def _on_branch(p, qrow, A, U, l, c, branch):
    R = rotation_entries(p[3], p[4], p[5])
    for i in range(6):
        st, _, _, _, _, _, _, q = _leg(i, p, R, A, U, l, c, branch)
        if st == STATUS_UNREACHABLE or abs(q - qrow[i]) > BRANCH_TOLERANCE * l[i]:
            return False
    return True


@inline
def _newton(qrow, p, A, U, l, c, branch, tol_m, max_iter, J, f, dx, B):
    """Newton from pose p (6, updated in place) for slider positions qrow (6) [m]: (status, det J, max |f_i|)."""
    for i in range(6):
        for r in range(3):
            B[i, r] = A[i, r] + qrow[i] * U[i, r]
    det = 0.0
    residual = np.inf
    for _ in range(max_iter + 1):
        residual = _residual(p, B, l, c, f)
        if not residual < 1e3:
            return DK_NOT_CONVERGED, 0.0, residual
        if residual < tol_m:
            if det == 0.0:
                _jacobian(p, B, l, c, J)
                det = _solve6(J, f, dx)
            if not _on_branch(p, qrow, A, U, l, c, branch):
                return DK_BRANCH_JUMP, det, residual
            return DK_OK, det, residual
        _jacobian(p, B, l, c, J)
        det = _solve6(J, f, dx)
        if det == 0.0:
            return DK_NOT_CONVERGED, 0.0, residual
        for k in range(6):
            p[k] += dx[k]
    return DK_NOT_CONVERGED, det, residual


@njit(cache=True, error_model="numpy", fastmath=FAST, nogil=True)
def direct_kernel(
    joints, guesses, restart, A, U, l, c, branch, tol_m, max_iter, jump_m, out_poses, out_status, out_residual
):
    """Direct kinematics of every row of slider positions ``joints`` (N, 6) [m], warm-started sample
    to sample; the same contract as direct_kernel.direct_kernel (restarts, extrapolation, branch jumps)."""
    J = np.empty((6, 6))
    f = np.empty(6)
    dx = np.empty(6)
    B = np.empty((6, 3))
    p = np.empty(6)
    prev_sign = 0.0
    n_ok = 0
    for n in range(joints.shape[0]):
        if restart[n]:
            n_ok = 0
            prev_sign = 0.0
        if not pose_finite(joints[n]):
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
        status, det, residual = _newton(joints[n], p, A, U, l, c, branch, tol_m, max_iter, J, f, dx, B)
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
