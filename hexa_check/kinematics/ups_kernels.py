"""Compiled per-pose kernels of a 6-UPS (Gough-Stewart) robot: leg lengths, the index, its gradient.

The same signatures and status codes as :mod:`hexa_check.kinematics.kernels` (the Hexa's), with
the geometry arguments of :class:`~hexa_check.robot.model.UpsGeometry` (A, c) in place of the
Hexa's eight; :mod:`hexa_check.kinematics.architecture` picks one family per robot. The maths:

- leg i is the line from the base joint A_i to the platform joint C_i = p + R c_i; the actuator
  is its length L_i = |C_i - A_i| [m] (closed-form inverse kinematics), its unit direction
  s_i = (C_i - A_i) / L_i;
- each leg is a two-force member, its wrench a pure force along s_i through C_i, so the index is
  the Hexa's (paper section 4; docs/domain.md, "Other parallel robots"): the Gramian blocks, the
  3x3 Schur complement and its smallest eigenvalue are the same compiled helpers;
- the gradient by the envelope theorem as for the Hexa, with ds_i = (I - s_i s_i^T) dC_i / L_i
  (the leg length is free, the leg only turns about A_i).

A leg of zero length (C_i = A_i) has no direction: STATUS_UNREACHABLE. A 6-UPS leg has no
inverse singularity (J_q = identity), so STATUS_LEG_SINGULAR never occurs.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.eigen3 import eigenvalues, eigenvector
from hexa_check.kinematics.gramian import accumulate, least_constrained_translation, schur
from hexa_check.kinematics.jit import inline, kernel
from hexa_check.kinematics.leg_ik import pose_finite, rotation_entries, rpy_rate_axes
from hexa_check.kinematics.status import STATUS_NOT_FINITE, STATUS_OK, STATUS_TRANSLATIONAL, STATUS_UNREACHABLE

MIN_LEG_LENGTH_M = 1e-9  #: a shorter leg has no direction: the pose is unreachable


@inline
def _leg(i, pose, R, A, c):
    """Leg i at one pose: (status, C_i (3), s_i (3), L_i [m]); C_i in the base frame."""
    c0 = pose[0] + R[0] * c[i, 0] + R[1] * c[i, 1] + R[2] * c[i, 2]
    c1 = pose[1] + R[3] * c[i, 0] + R[4] * c[i, 1] + R[5] * c[i, 2]
    c2 = pose[2] + R[6] * c[i, 0] + R[7] * c[i, 1] + R[8] * c[i, 2]
    d0, d1, d2 = c0 - A[i, 0], c1 - A[i, 1], c2 - A[i, 2]
    length = math.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    status = STATUS_OK
    if not (MIN_LEG_LENGTH_M < length < math.inf):  # also catches NaN and overflow
        status = STATUS_UNREACHABLE
        length = 1.0
    inv = 1.0 / length
    return status, c0, c1, c2, d0 * inv, d1 * inv, d2 * inv, length


@inline
def _gramian(pose, A, c, G, legs):
    """The legs at one finite pose and the Gramian blocks G (21); legs (6, 7): C_i, s_i, L_i.

    Returns (status, S, C^-1) as kernels._gramian does.
    """
    R = rotation_entries(pose[3], pose[4], pose[5])
    G[:] = 0.0
    status = STATUS_OK
    for i in range(6):
        st, c0, c1, c2, s0, s1, s2, length = _leg(i, pose, R, A, c)
        status = max(status, st)
        legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
        legs[i, 3], legs[i, 4], legs[i, 5] = s0, s1, s2
        legs[i, 6] = length
        accumulate(G, c0, c1, c2, s0, s1, s2)
    ok, S, Ci = schur(G)
    if status != STATUS_UNREACHABLE and not ok:
        status = STATUS_TRANSLATIONAL
    return status, S, Ci


@kernel
def index_kernel(poses, A, c, out_index, out_status):
    """I = sqrt(lambda_min) [m] for each pose of ``poses`` (N, 6); status per pose (as kernels.index_kernel)."""
    G = np.empty(21)
    legs = np.empty((6, 7))
    for n in range(poses.shape[0]):
        pose = poses[n]
        status = STATUS_NOT_FINITE
        if pose_finite(pose):
            status, S, _ = _gramian(pose, A, c, G, legs)
        out_status[n] = status
        if status >= STATUS_UNREACHABLE:
            out_index[n] = np.nan
        elif status == STATUS_TRANSLATIONAL:
            out_index[n] = 0.0
        else:
            lam0, _, _ = eigenvalues(S)
            out_index[n] = math.sqrt(max(lam0, 0.0))


@kernel
def index_detail_kernel(poses, A, c, want_gradient, out_index, out_lambdas, out_twist, out_gradient, out_status):
    """I, the three lambda (ascending) [m^2], the least-constrained twist [omega; v] and dI/dp (6).

    As kernels.index_detail_kernel; dI/dp per [x y z roll pitch yaw] [m/m, m/rad], NaN where I = 0.
    """
    G = np.empty(21)
    legs = np.empty((6, 7))
    for n in range(poses.shape[0]):
        pose = poses[n]
        out_gradient[n, :] = np.nan
        status = STATUS_NOT_FINITE
        if pose_finite(pose):
            status, S, Ci = _gramian(pose, A, c, G, legs)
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
            c0, c1, c2 = legs[i, 0], legs[i, 1], legs[i, 2]
            s0, s1, s2 = legs[i, 3], legs[i, 4], legs[i, 5]
            inv_len = 1.0 / legs[i, 6]
            m0 = c1 * s2 - c2 * s1
            m1 = c2 * s0 - c0 * s2
            m2 = c0 * s1 - c1 * s0
            ws = m0 * w0 + m1 * w1 + m2 * w2 + s0 * v0 + s1 * v1 + s2 * v2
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
                along = s0 * dc0 + s1 * dc1 + s2 * dc2  # dL: the actuator's rate
                ds0 = (dc0 - s0 * along) * inv_len
                ds1 = (dc1 - s1 * along) * inv_len
                ds2 = (dc2 - s2 * along) * inv_len
                dm0 = dc1 * s2 - dc2 * s1 + c1 * ds2 - c2 * ds1
                dm1 = dc2 * s0 - dc0 * s2 + c2 * ds0 - c0 * ds2
                dm2 = dc0 * s1 - dc1 * s0 + c0 * ds1 - c1 * ds0
                dws = dm0 * w0 + dm1 * w1 + dm2 * w2 + ds0 * v0 + ds1 * v1 + ds2 * v2
                g[k] += 2.0 * ws * dws
        for k in range(6):
            out_gradient[n, k] = g[k] / (2.0 * index)


@kernel
def leg_kernel(poses, A, c, out_q, out_elbows, out_joints, out_rods, out_status):
    """Leg lengths q (N, 6) [m]; the leg's lower end (the base joints A_i, in the Hexa's elbow slot),
    platform joints C and unit leg directions s (N, 6, 3)."""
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
            st, c0, c1, c2, s0, s1, s2, length = _leg(i, pose, R, A, c)
            status = max(status, st)
            out_q[n, i] = length
            out_joints[n, i, 0], out_joints[n, i, 1], out_joints[n, i, 2] = c0, c1, c2
            out_rods[n, i, 0], out_rods[n, i, 1], out_rods[n, i, 2] = s0, s1, s2
            for r in range(3):
                out_elbows[n, i, r] = A[i, r]
        out_status[n] = status
        if status == STATUS_UNREACHABLE:
            out_q[n, :] = np.nan
            out_elbows[n, :, :] = np.nan
            out_rods[n, :, :] = np.nan


@kernel
def limits_kernel(
    poses, A, c, lower, upper, u_axes, u_cos, s_axes, s_cos,
    out_q, out_status, out_margin, out_u_cos, out_s_cos, out_within,
):  # fmt: skip
    """Leg lengths [m], stroke margins [m] and passive-joint cone cosines per pose.

    As kernels.limits_kernel: out_margin (N, 6) is the distance of L_i to the nearer stroke end
    (negative outside); out_u_cos: cosine of the leg's angle from the universal joint's cone axis
    (base frame), out_s_cos: from the spherical joint's (platform frame, R^T s).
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
            st, _, _, _, s0, s1, s2, length = _leg(i, pose, R, A, c)
            status = max(status, st)
            out_q[n, i] = length
            margin = min(length - lower[i], upper[i] - length)
            out_margin[n, i] = margin
            uc = s0 * u_axes[i, 0] + s1 * u_axes[i, 1] + s2 * u_axes[i, 2]
            sc = (
                (R[0] * s0 + R[3] * s1 + R[6] * s2) * s_axes[i, 0]
                + (R[1] * s0 + R[4] * s1 + R[7] * s2) * s_axes[i, 1]
                + (R[2] * s0 + R[5] * s1 + R[8] * s2) * s_axes[i, 2]
            )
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


@kernel
def joint_derivatives_kernel(poses_minus, poses_plus, poses, du, A, c, out_first, out_second):
    """dL/du and d2L/du2 (N, 6) [m per unit of u] by central differences of the leg lengths at
    u - du, u, u + du (du (N,)), as kernels.joint_derivatives_kernel."""
    for n in range(poses.shape[0]):
        if not (pose_finite(poses[n]) and pose_finite(poses_minus[n]) and pose_finite(poses_plus[n])):
            out_first[n, :] = np.nan
            out_second[n, :] = np.nan
            continue
        Rm = rotation_entries(poses_minus[n, 3], poses_minus[n, 4], poses_minus[n, 5])
        R0 = rotation_entries(poses[n, 3], poses[n, 4], poses[n, 5])
        Rp = rotation_entries(poses_plus[n, 3], poses_plus[n, 4], poses_plus[n, 5])
        for i in range(6):
            stm, _, _, _, _, _, _, lm = _leg(i, poses_minus[n], Rm, A, c)
            st0, _, _, _, _, _, _, l0 = _leg(i, poses[n], R0, A, c)
            stp, _, _, _, _, _, _, lp = _leg(i, poses_plus[n], Rp, A, c)
            if max(stm, st0, stp) == STATUS_UNREACHABLE:
                out_first[n, i] = np.nan
                out_second[n, i] = np.nan
                continue
            h = du[n]
            out_first[n, i] = (lp - lm) / (2.0 * h)
            out_second[n, i] = (lp - 2.0 * l0 + lm) / (h * h)
