"""Compiled per-pose kernels: leg inverse kinematics, the power-inspired index and its gradient.

Plain loops over poses compiled with numba (``cache=True``: compiled once per machine, then
loaded from ``__pycache__``). Inputs are arrays of SI poses, shape (N, 6); outputs go into
arrays the caller allocates. No per-sample Python objects; per-pose values live in scalars
(tuples), which keeps a pose at a few hundred nanoseconds. The maths:

- leg IK in closed form (docs/domain.md, "Leg inverse kinematics"); q = alpha + branch * beta with
  alpha = atan2(Q, P), beta = acos(K / sqrt(P^2 + Q^2)), evaluated without trigonometry;
- the index as the smallest eigenvalue of the 3x3 Schur complement S = A - B C^-1 B^T of the
  Gramian (paper eqs. 10-17; docs/domain.md, "The power-inspired measure"), whose three eigenvalues
  are the finite roots of det(M - lambda D) = 0 (paper eq. 15);
- the gradient by the envelope theorem (docs/domain.md, "Gradient").

Status codes (one per pose) are the ``STATUS_*`` constants below; anything but
``STATUS_OK`` means the index cannot be trusted and the caller must fail closed.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# Ordered by severity: the status of a pose is the worst of its legs' (max).
STATUS_OK = 0
STATUS_LEG_SINGULAR = 1  #: |K| = sqrt(P^2 + Q^2) within LEG_SINGULAR_MARGIN: inverse singularity
STATUS_TRANSLATIONAL = 2  #: all rods parallel to a plane: C = sum s s^T singular (I reported 0)
STATUS_UNREACHABLE = 3  #: |K| > sqrt(P^2 + Q^2) for some leg
STATUS_NOT_FINITE = 4  #: the pose itself holds NaN or infinity

LEG_SINGULAR_MARGIN = 1e-9  #: on 1 - |K| / sqrt(P^2 + Q^2)
TRANSLATIONAL_MARGIN = 1e-9  #: on det(C) / (trace(C) / 3)^3
DOUBLE_ROOT_BAND = 1e-3  #: closed-form parameter r within this of 1: two smallest lambda nearly equal

# Floating-point licences: fused multiply-add, reciprocals and reassociation only. NaN and
# infinity keep their IEEE meaning (no "nnan"/"ninf"), so the fail-closed checks stay real.
_FAST = {"contract", "arcp", "reassoc"}


def _kernel(func):
    """A compiled kernel; it releases the GIL, so row chunks can run on several threads."""
    return njit(cache=True, error_model="numpy", fastmath=_FAST, nogil=True)(func)


def _inline(func):
    return njit(cache=True, error_model="numpy", fastmath=_FAST, inline="always")(func)


@_inline
def _rotation(roll, pitch, yaw):
    """The nine entries of R = Rz(yaw) Ry(pitch) Rx(roll), row-major."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return (
        cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
        -sp, cp * sr, cp * cr,
    )  # fmt: skip


@_inline
def _leg(i, pose, R, A, E1, E2, a, l, c, branch):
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


@_inline
def _pose_finite(pose):
    ok = True
    for k in range(6):
        ok = ok and math.isfinite(pose[k])
    return ok


@_inline
def _schur(G):
    """S = A - B C^-1 B^T from the Gramian blocks packed in G (21).

    G holds A (a00 a01 a02 a11 a12 a22), B (b00..b22, row-major) and C (c00 c01 c02 c11 c12 c22).
    Returns (ok, S (6, packed like A), C^-1 (6, packed like C)); ok is False when C is (nearly)
    singular, i.e. a translational singularity.
    """
    c00, c01, c02, c11, c12, c22 = G[15], G[16], G[17], G[18], G[19], G[20]
    k00 = c11 * c22 - c12 * c12
    k01 = c02 * c12 - c01 * c22
    k02 = c01 * c12 - c02 * c11
    det = c00 * k00 + c01 * k01 + c02 * k02
    tr3 = (c00 + c11 + c22) / 3.0
    ok = det > TRANSLATIONAL_MARGIN * tr3 * tr3 * tr3
    inv = 1.0 / det if ok else 0.0
    i00, i01, i02 = k00 * inv, k01 * inv, k02 * inv
    i11 = (c00 * c22 - c02 * c02) * inv
    i12 = (c02 * c01 - c00 * c12) * inv
    i22 = (c00 * c11 - c01 * c01) * inv
    b00, b01, b02, b10, b11, b12, b20, b21, b22 = G[6], G[7], G[8], G[9], G[10], G[11], G[12], G[13], G[14]
    # T = B C^-1 (3x3), then S = A - T B^T
    t00 = b00 * i00 + b01 * i01 + b02 * i02
    t01 = b00 * i01 + b01 * i11 + b02 * i12
    t02 = b00 * i02 + b01 * i12 + b02 * i22
    t10 = b10 * i00 + b11 * i01 + b12 * i02
    t11 = b10 * i01 + b11 * i11 + b12 * i12
    t12 = b10 * i02 + b11 * i12 + b12 * i22
    t20 = b20 * i00 + b21 * i01 + b22 * i02
    t21 = b20 * i01 + b21 * i11 + b22 * i12
    t22 = b20 * i02 + b21 * i12 + b22 * i22
    s00 = G[0] - (t00 * b00 + t01 * b01 + t02 * b02)
    s01 = G[1] - (t00 * b10 + t01 * b11 + t02 * b12)
    s02 = G[2] - (t00 * b20 + t01 * b21 + t02 * b22)
    s11 = G[3] - (t10 * b10 + t11 * b11 + t12 * b12)
    s12 = G[4] - (t10 * b20 + t11 * b21 + t12 * b22)
    s22 = G[5] - (t20 * b20 + t21 * b21 + t22 * b22)
    return ok, (s00, s01, s02, s11, s12, s22), (i00, i01, i02, i11, i12, i22)


@_inline
def _accumulate(G, c0, c1, c2, s0, s1, s2):
    """Add one rod's wrench w = [C x s; s] to the Gramian blocks G (21)."""
    m0 = c1 * s2 - c2 * s1
    m1 = c2 * s0 - c0 * s2
    m2 = c0 * s1 - c1 * s0
    G[0] += m0 * m0
    G[1] += m0 * m1
    G[2] += m0 * m2
    G[3] += m1 * m1
    G[4] += m1 * m2
    G[5] += m2 * m2
    G[6] += m0 * s0
    G[7] += m0 * s1
    G[8] += m0 * s2
    G[9] += m1 * s0
    G[10] += m1 * s1
    G[11] += m1 * s2
    G[12] += m2 * s0
    G[13] += m2 * s1
    G[14] += m2 * s2
    G[15] += s0 * s0
    G[16] += s0 * s1
    G[17] += s0 * s2
    G[18] += s1 * s1
    G[19] += s1 * s2
    G[20] += s2 * s2


@_inline
def _eigenvector(S, lam):
    """Unit eigenvector of S for eigenvalue lam: the largest cross product of two rows of S - lam I.

    Sign fixed so that its largest component is positive; (1, 0, 0) for a triple root.
    """
    s00, s01, s02, s11, s12, s22 = S
    r0 = (s00 - lam, s01, s02)
    r1 = (s01, s11 - lam, s12)
    r2 = (s02, s12, s22 - lam)
    best_x, best_y, best_z, best = 1.0, 0.0, 0.0, 0.0
    for pair in range(3):
        u = r0 if pair < 2 else r1
        v = r1 if pair == 0 else r2
        x = u[1] * v[2] - u[2] * v[1]
        y = u[2] * v[0] - u[0] * v[2]
        z = u[0] * v[1] - u[1] * v[0]
        n = x * x + y * y + z * z
        if n > best:
            best_x, best_y, best_z, best = x, y, z, n
    if not best > 1e-300:
        return 1.0, 0.0, 0.0
    norm = math.sqrt(best)
    big = best_x
    if abs(best_y) > abs(big):
        big = best_y
    if abs(best_z) > abs(big):
        big = best_z
    k = 1.0 / norm if big >= 0.0 else -1.0 / norm
    return best_x * k, best_y * k, best_z * k


@_inline
def _eigenvalues(S):
    """Ascending eigenvalues of the symmetric 3x3 S (packed as in _schur), trigonometric closed form."""
    s00, s01, s02, s11, s12, s22 = S
    p1 = s01 * s01 + s02 * s02 + s12 * s12
    q = (s00 + s11 + s22) / 3.0
    p2 = (s00 - q) ** 2 + (s11 - q) ** 2 + (s22 - q) ** 2 + 2.0 * p1
    if not p2 > 1e-300:
        return q, q, q
    p = math.sqrt(p2 / 6.0)
    inv_p = 1.0 / p
    b00, b11, b22 = (s00 - q) * inv_p, (s11 - q) * inv_p, (s22 - q) * inv_p
    b01, b02, b12 = s01 * inv_p, s02 * inv_p, s12 * inv_p
    r = 0.5 * (b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02))
    r = min(1.0, max(-1.0, r))
    phi = math.acos(r) / 3.0
    big = q + 2.0 * p * math.cos(phi)
    small = q + 2.0 * p * math.cos(phi + 2.0 * math.pi / 3.0)
    if r < 1.0 - DOUBLE_ROOT_BAND:
        return small, 3.0 * q - big - small, big
    # the two smallest roots (nearly) coincide: acos loses half the digits there, while the
    # largest root stays exact; deflate it and solve the 2x2 rest in a cancellation-free form
    v0, v1, v2 = _eigenvector(S, big)
    if abs(v0) < 0.6:  # e1: a unit vector orthogonal to v
        e0, e1_, e2_ = 0.0, -v2, v1
    else:
        e0, e1_, e2_ = -v1, v0, 0.0
    ne = math.sqrt(e0 * e0 + e1_ * e1_ + e2_ * e2_)
    e0, e1_, e2_ = e0 / ne, e1_ / ne, e2_ / ne
    f0 = v1 * e2_ - v2 * e1_  # f = v x e
    f1 = v2 * e0 - v0 * e2_
    f2 = v0 * e1_ - v1 * e0
    se0 = s00 * e0 + s01 * e1_ + s02 * e2_
    se1 = s01 * e0 + s11 * e1_ + s12 * e2_
    se2 = s02 * e0 + s12 * e1_ + s22 * e2_
    sf0 = s00 * f0 + s01 * f1 + s02 * f2
    sf1 = s01 * f0 + s11 * f1 + s12 * f2
    sf2 = s02 * f0 + s12 * f1 + s22 * f2
    t11 = e0 * se0 + e1_ * se1 + e2_ * se2
    t22 = f0 * sf0 + f1 * sf1 + f2 * sf2
    t12 = e0 * sf0 + e1_ * sf1 + e2_ * sf2
    mean = 0.5 * (t11 + t22)
    radius = math.hypot(0.5 * (t11 - t22), t12)
    return mean - radius, mean + radius, big


@_inline
def _gramian(pose, A, E1, E2, a, l, c, branch, G, legs):
    """Solve the legs at one finite pose and accumulate the Gramian blocks G (21).

    legs (6, 8) receives C_i (3), s_i (3), cos q_i, sin q_i per leg. Returns the pose status
    (worst leg); with STATUS_TRANSLATIONAL when C is (nearly) singular, and then S, C^-1 as
    returned by :func:`_schur`.
    """
    R = _rotation(pose[3], pose[4], pose[5])
    G[:] = 0.0
    status = STATUS_OK
    for i in range(6):
        st, c0, c1, c2, s0, s1, s2, cq, sq = _leg(i, pose, R, A, E1, E2, a, l, c, branch)
        status = max(status, st)
        legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
        legs[i, 3], legs[i, 4], legs[i, 5] = s0, s1, s2
        legs[i, 6], legs[i, 7] = cq, sq
        _accumulate(G, c0, c1, c2, s0, s1, s2)
    ok, S, Ci = _schur(G)
    if status != STATUS_UNREACHABLE and not ok:
        status = STATUS_TRANSLATIONAL
    return status, S, Ci


@_kernel
def index_kernel(poses, A, U, E1, E2, a, l, c, branch, out_index, out_status):
    """I = sqrt(lambda_min) [m] for each pose of ``poses`` (N, 6); status per pose.

    I is NaN where the pose is not finite or unreachable, 0 at a translational singularity.
    """
    G = np.empty(21)
    legs = np.empty((6, 8))
    for n in range(poses.shape[0]):
        pose = poses[n]
        status = STATUS_NOT_FINITE
        if _pose_finite(pose):
            status, S, _ = _gramian(pose, A, E1, E2, a, l, c, branch, G, legs)
        out_status[n] = status
        if status >= STATUS_UNREACHABLE:
            out_index[n] = np.nan
        elif status == STATUS_TRANSLATIONAL:
            out_index[n] = 0.0
        else:
            lam0, _, _ = _eigenvalues(S)
            out_index[n] = math.sqrt(max(lam0, 0.0))


@_kernel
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
        if _pose_finite(pose):
            status, S, Ci = _gramian(pose, A, E1, E2, a, l, c, branch, G, legs)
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
        lam0, lam1, lam2 = _eigenvalues(S)
        index = math.sqrt(max(lam0, 0.0))
        out_index[n] = index
        out_lambdas[n, 0], out_lambdas[n, 1], out_lambdas[n, 2] = lam0, lam1, lam2
        w0, w1, w2 = _eigenvector(S, lam0)
        # v* = -C^-1 B^T omega*
        bt0 = G[6] * w0 + G[9] * w1 + G[12] * w2
        bt1 = G[7] * w0 + G[10] * w1 + G[13] * w2
        bt2 = G[8] * w0 + G[11] * w1 + G[14] * w2
        v0 = -(Ci[0] * bt0 + Ci[1] * bt1 + Ci[2] * bt2)
        v1 = -(Ci[1] * bt0 + Ci[3] * bt1 + Ci[4] * bt2)
        v2 = -(Ci[2] * bt0 + Ci[4] * bt1 + Ci[5] * bt2)
        out_twist[n, 0], out_twist[n, 1], out_twist[n, 2] = w0, w1, w2
        out_twist[n, 3], out_twist[n, 4], out_twist[n, 5] = v0, v1, v2
        if not want_gradient or not index > 0.0:
            continue
        # omega per unit rate of roll, pitch, yaw: columns Rz Ry x, Rz y, z
        cth, sth = math.cos(pose[4]), math.sin(pose[4])
        cph, sph = math.cos(pose[5]), math.sin(pose[5])
        o = ((cph * cth, sph * cth, -sth), (-sph, cph, 0.0), (0.0, 0.0, 1.0))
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


@_kernel
def leg_kernel(poses, A, U, E1, E2, a, l, c, branch, out_q, out_elbows, out_joints, out_rods, out_status):
    """Joint angles q (N, 6) [rad, in (-pi, pi]], elbows B, platform joints C and rod directions s (N, 6, 3)."""
    for n in range(poses.shape[0]):
        pose = poses[n]
        if not _pose_finite(pose):
            out_status[n] = STATUS_NOT_FINITE
            out_q[n, :] = np.nan
            out_elbows[n, :, :] = np.nan
            out_joints[n, :, :] = np.nan
            out_rods[n, :, :] = np.nan
            continue
        R = _rotation(pose[3], pose[4], pose[5])
        status = STATUS_OK
        for i in range(6):
            st, c0, c1, c2, s0, s1, s2, cq, sq = _leg(i, pose, R, A, E1, E2, a, l, c, branch)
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


@_inline
def _cone_cosines(i, R, U, E1, E2, cq, sq, s0, s1, s2, u_axes, s_axes):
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


@_kernel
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
        if not _pose_finite(pose):
            out_status[n] = STATUS_NOT_FINITE
            out_q[n, :] = np.nan
            out_margin[n, :] = np.nan
            out_u_cos[n, :] = np.nan
            out_s_cos[n, :] = np.nan
            out_within[n] = False
            continue
        R = _rotation(pose[3], pose[4], pose[5])
        status = STATUS_OK
        inside = True
        for i in range(6):
            st, c0, c1, c2, s0, s1, s2, cq, sq = _leg(i, pose, R, A, E1, E2, a, l, c, branch)
            status = max(status, st)
            q = math.atan2(sq, cq)
            out_q[n, i] = q
            margin = min(q - lower[i], upper[i] - q)
            out_margin[n, i] = margin
            uc, sc = _cone_cosines(i, R, U, E1, E2, cq, sq, s0, s1, s2, u_axes, s_axes)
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


@_kernel
def joint_derivatives_kernel(poses_minus, poses_plus, poses, du, A, U, E1, E2, a, l, c, branch, out_first, out_second):
    """dq/du and d2q/du2 (N, 6) by central differences of the IK at u - du, u, u + du (du (N,)).

    Differences are taken on (cos q, sin q), which needs no atan2 and no angle wrapping:
    q' = c s' - s c' and q'' = c s'' - s c'' for a unit vector (c, s).
    """
    for n in range(poses.shape[0]):
        if not (_pose_finite(poses[n]) and _pose_finite(poses_minus[n]) and _pose_finite(poses_plus[n])):
            out_first[n, :] = np.nan
            out_second[n, :] = np.nan
            continue
        Rm = _rotation(poses_minus[n, 3], poses_minus[n, 4], poses_minus[n, 5])
        R0 = _rotation(poses[n, 3], poses[n, 4], poses[n, 5])
        Rp = _rotation(poses_plus[n, 3], poses_plus[n, 4], poses_plus[n, 5])
        for i in range(6):
            stm, _, _, _, _, _, _, cm, sm = _leg(i, poses_minus[n], Rm, A, E1, E2, a, l, c, branch)
            st0, _, _, _, _, _, _, c0, s0 = _leg(i, poses[n], R0, A, E1, E2, a, l, c, branch)
            stp, _, _, _, _, _, _, cp, sp = _leg(i, poses_plus[n], Rp, A, E1, E2, a, l, c, branch)
            if max(stm, st0, stp) == STATUS_UNREACHABLE:
                out_first[n, i] = np.nan
                out_second[n, i] = np.nan
                continue
            h = du[n]
            dc, ds = (cp - cm) / (2.0 * h), (sp - sm) / (2.0 * h)
            ddc, dds = (cp - 2.0 * c0 + cm) / (h * h), (sp - 2.0 * s0 + sm) / (h * h)
            out_first[n, i] = c0 * ds - s0 * dc
            out_second[n, i] = c0 * dds - s0 * ddc
