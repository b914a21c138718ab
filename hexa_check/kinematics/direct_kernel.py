"""Compiled Newton iteration for the direct kinematics (joint angles -> platform pose).

Residual per leg: f_i(p) = (|C_i(p) - B_i(q_i)|^2 - l_i^2) / (2 l_i) [m]; Jacobian
df_i/dp_k = (C_i - B_i) . dC_i/dp_k / l_i, with dC_i/dp_k = e_k for x, y, z and
omega_k x (C_i - t) for roll, pitch, yaw (omega_k: columns Rz Ry x, Rz y, z).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from hexa_check.kinematics.jit import FAST, inline
from hexa_check.kinematics.leg_ik import leg, pose_finite, rotation_entries, rpy_rate_axes
from hexa_check.kinematics.status import STATUS_UNREACHABLE

DK_OK = 0
DK_NOT_CONVERGED = 5  #: Newton did not reach the tolerance in the allowed iterations
DK_BRANCH_JUMP = 6  #: converged, but on another assembly mode than the previous sample
DK_NOT_FINITE = 4  #: joint angles hold NaN or infinity

BRANCH_TOLERANCE = 1e-6  #: on cos q and sin q when checking the elbow branch of a solution


@inline
def _solve6(J, f, dx):
    """Solve J dx = -f (6x6) by Gaussian elimination with partial pivoting; J and f are destroyed.

    Returns the determinant of J (0 when singular).
    """
    det = 1.0
    for col in range(6):
        piv = col
        for r in range(col + 1, 6):
            if abs(J[r, col]) > abs(J[piv, col]):
                piv = r
        if J[piv, col] == 0.0:
            return 0.0
        if piv != col:
            det = -det
            for k in range(6):
                J[col, k], J[piv, k] = J[piv, k], J[col, k]
            f[col], f[piv] = f[piv], f[col]
        det *= J[col, col]
        for r in range(col + 1, 6):
            factor = J[r, col] / J[col, col]
            for k in range(col, 6):
                J[r, k] -= factor * J[col, k]
            f[r] -= factor * f[col]
    for r in range(5, -1, -1):
        acc = -f[r]
        for k in range(r + 1, 6):
            acc -= J[r, k] * dx[k]
        dx[r] = acc / J[r, r]
    return det


@inline
def _elbows(qrow, A, E1, E2, a, B, cs):
    """Elbow positions B (6, 3) and (cos q, sin q) per leg into cs (6, 2) for joint angles qrow (6)."""
    for i in range(6):
        cq, sq = math.cos(qrow[i]), math.sin(qrow[i])
        cs[i, 0], cs[i, 1] = cq, sq
        for r in range(3):
            B[i, r] = A[i, r] + a[i] * (cq * E1[i, r] + sq * E2[i, r])


@inline
def _residual(p, B, l, c, f):
    """Leg-length residuals f (6) [m] at pose p; returns max |f| (NaN-propagating)."""
    R = rotation_entries(p[3], p[4], p[5])
    residual = 0.0
    for i in range(6):
        g0 = p[0] + R[0] * c[i, 0] + R[1] * c[i, 1] + R[2] * c[i, 2] - B[i, 0]
        g1 = p[1] + R[3] * c[i, 0] + R[4] * c[i, 1] + R[5] * c[i, 2] - B[i, 1]
        g2 = p[2] + R[6] * c[i, 0] + R[7] * c[i, 1] + R[8] * c[i, 2] - B[i, 2]
        f[i] = (g0 * g0 + g1 * g1 + g2 * g2 - l[i] * l[i]) / (2.0 * l[i])
        if not abs(f[i]) <= residual:
            residual = abs(f[i])
    return residual


@inline
def _jacobian(p, B, l, c, J):
    """d f_i / d p (6, 6) at pose p: (C_i - B_i) . dC_i/dp_k / l_i."""
    R = rotation_entries(p[3], p[4], p[5])
    o = rpy_rate_axes(p[4], p[5])
    for i in range(6):
        r0 = R[0] * c[i, 0] + R[1] * c[i, 1] + R[2] * c[i, 2]
        r1 = R[3] * c[i, 0] + R[4] * c[i, 1] + R[5] * c[i, 2]
        r2 = R[6] * c[i, 0] + R[7] * c[i, 1] + R[8] * c[i, 2]
        g0, g1, g2 = p[0] + r0 - B[i, 0], p[1] + r1 - B[i, 1], p[2] + r2 - B[i, 2]
        J[i, 0], J[i, 1], J[i, 2] = g0 / l[i], g1 / l[i], g2 / l[i]
        for k in range(3):
            ok0, ok1, ok2 = o[k]
            d0 = ok1 * r2 - ok2 * r1
            d1 = ok2 * r0 - ok0 * r2
            d2 = ok0 * r1 - ok1 * r0
            J[i, 3 + k] = (g0 * d0 + g1 * d1 + g2 * d2) / l[i]


@inline
def _on_branch(p, cs, A, E1, E2, a, l, c, branch):
    """Whether the closed-form IK of pose p on the robot's elbow branch gives back the joints.

    A direct-kinematics solution may close a leg with its elbow on the other branch (the other
    root of the leg equation): a pose this robot cannot be in without passing a leg singularity.
    """
    R = rotation_entries(p[3], p[4], p[5])
    for i in range(6):
        st, _, _, _, _, _, _, cq, sq = leg(i, p, R, A, E1, E2, a, l, c, branch)
        if st == STATUS_UNREACHABLE:
            return False
        if abs(cq - cs[i, 0]) > BRANCH_TOLERANCE or abs(sq - cs[i, 1]) > BRANCH_TOLERANCE:
            return False
    return True


@inline
def _newton(qrow, p, A, E1, E2, a, l, c, branch, tol_m, max_iter, J, f, dx, B, cs):
    """Newton from pose p (6, updated in place) for joint angles qrow (6).

    Converged when the largest leg-length residual is below ``tol_m`` and the IK of the
    solution on the robot's elbow branch gives back ``qrow``. Returns (status, det J, max |f_i|
    [m]); status is DK_OK, DK_NOT_CONVERGED or DK_BRANCH_JUMP (other elbow branch).
    J, f, dx, B, cs are scratch.
    """
    _elbows(qrow, A, E1, E2, a, B, cs)
    det = 0.0
    residual = np.inf
    for _ in range(max_iter + 1):
        residual = _residual(p, B, l, c, f)
        if not residual < 1e3:  # diverged (or NaN)
            return DK_NOT_CONVERGED, 0.0, residual
        if residual < tol_m:
            if det == 0.0:  # converged without a step: the Jacobian still tells the assembly mode
                _jacobian(p, B, l, c, J)
                det = _solve6(J, f, dx)
            if not _on_branch(p, cs, A, E1, E2, a, l, c, branch):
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
    joints,
    guesses,
    restart,
    A,
    U,
    E1,
    E2,
    a,
    l,
    c,
    branch,
    tol_m,
    max_iter,
    jump_m,
    out_poses,
    out_status,
    out_residual,
):
    """Direct kinematics of every row of ``joints`` (N, 6) [rad], warm-started sample to sample.

    A row with ``restart[n]`` (and the row after a failure) starts from ``guesses[n]`` (N, 6);
    every other row from the linear extrapolation of the two before it (one sequence per
    restart). A row whose Newton iteration fails keeps NaN. ``out_residual``: max_i |f_i| [m].
    """
    J = np.empty((6, 6))
    f = np.empty(6)
    dx = np.empty(6)
    B = np.empty((6, 3))
    cs = np.empty((6, 2))
    p = np.empty(6)
    prev_sign = 0.0
    n_ok = 0  # consecutive converged samples before this one
    for n in range(joints.shape[0]):
        if restart[n]:
            n_ok = 0
            prev_sign = 0.0
        if not pose_finite(joints[n]):  # six finite joint angles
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
        status, det, residual = _newton(joints[n], p, A, E1, E2, a, l, c, branch, tol_m, max_iter, J, f, dx, B, cs)
        out_residual[n] = residual
        if status != DK_OK:  # no pose, or a pose of the other elbow branch: not this robot's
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
        if n_ok >= 2:  # a step much longer than the one before: another assembly mode
            step, before = 0.0, 0.0
            for k in range(6):
                step = max(step, abs(p[k] - out_poses[n - 1, k]))
                before = max(before, abs(out_poses[n - 1, k] - out_poses[n - 2, k]))
            if step > jump_m + 3.0 * before:
                status = DK_BRANCH_JUMP
        out_status[n] = status
        prev_sign = sign
        n_ok += 1
