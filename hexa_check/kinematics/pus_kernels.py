"""Compiled per-pose kernels of a 6-PUS robot (linear-drive Hexa, Hexaglide): slider positions, index, gradient.

The same signatures and status codes as :mod:`hexa_check.kinematics.kernels` (the Hexa's), with
the geometry arguments of :class:`~hexa_check.robot.model.PusGeometry` (A, U, l, c, branch);
:mod:`hexa_check.kinematics.architecture` picks one family per robot. The maths:

- leg i: a slider on the rail through A_i with unit direction u_i, at q_i [m] along it
  (B_i = A_i + q_i u_i, the universal joint), a rod of fixed length l_i to the spherical joint
  C_i = p + R c_i. With d = C_i - A_i, |d - q u|^2 = l^2 gives
  q = d.u + branch * sqrt((d.u)^2 - |d|^2 + l^2) (closed form, one branch for the whole robot);
  a negative discriminant is out of reach, a zero one a leg (inverse) singularity;
- the rod is a two-force member: s_i = (C_i - B_i) / l_i, and the index is the Hexa's (paper
  section 4), the same compiled Gramian, Schur complement and eigen helpers;
- the gradient by the envelope theorem with dq = (s . dC) / (s . u), ds = (dC - u dq) / l.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.eigen3 import eigenvalues, eigenvector
from hexa_check.kinematics.gramian import accumulate, least_constrained_translation, schur
from hexa_check.kinematics.jit import inline, kernel
from hexa_check.kinematics.leg_ik import pose_finite, rotation_entries, rpy_rate_axes
from hexa_check.kinematics.status import (
    LEG_SINGULAR_MARGIN,
    STATUS_LEG_SINGULAR,
    STATUS_NOT_FINITE,
    STATUS_OK,
    STATUS_TRANSLATIONAL,
    STATUS_UNREACHABLE,
)


@inline
def _leg(i, pose, R, A, U, l, c, branch):
    """Leg i at one pose: (status, C_i (3), s_i (3), q_i [m]); C_i in the base frame."""
    c0 = pose[0] + R[0] * c[i, 0] + R[1] * c[i, 1] + R[2] * c[i, 2]
    c1 = pose[1] + R[3] * c[i, 0] + R[4] * c[i, 1] + R[5] * c[i, 2]
    c2 = pose[2] + R[6] * c[i, 0] + R[7] * c[i, 1] + R[8] * c[i, 2]
    d0, d1, d2 = c0 - A[i, 0], c1 - A[i, 1], c2 - A[i, 2]
    du = d0 * U[i, 0] + d1 * U[i, 1] + d2 * U[i, 2]
    disc = du * du - (d0 * d0 + d1 * d1 + d2 * d2) + l[i] * l[i]
    status = STATUS_OK
    if not (disc >= 0.0 and disc < math.inf):  # also catches NaN and overflow
        status = STATUS_UNREACHABLE
        disc = 0.0
    elif disc <= LEG_SINGULAR_MARGIN * l[i] * l[i]:  # rod perpendicular to the rail
        status = STATUS_LEG_SINGULAR
    q = du + branch * math.sqrt(disc)
    inv_l = 1.0 / l[i]
    s0 = (d0 - q * U[i, 0]) * inv_l
    s1 = (d1 - q * U[i, 1]) * inv_l
    s2 = (d2 - q * U[i, 2]) * inv_l
    return status, c0, c1, c2, s0, s1, s2, q


@inline
def _gramian(pose, A, U, l, c, branch, G, legs):
    """The legs at one finite pose and the Gramian blocks G (21); legs (6, 7): C_i, s_i, q_i.

    Returns (status, S, C^-1) as kernels._gramian does.
    """
    R = rotation_entries(pose[3], pose[4], pose[5])
    G[:] = 0.0
    status = STATUS_OK
    for i in range(6):
        st, c0, c1, c2, s0, s1, s2, q = _leg(i, pose, R, A, U, l, c, branch)
        status = max(status, st)
        legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
        legs[i, 3], legs[i, 4], legs[i, 5] = s0, s1, s2
        legs[i, 6] = q
        accumulate(G, c0, c1, c2, s0, s1, s2)
    ok, S, Ci = schur(G)
    if status != STATUS_UNREACHABLE and not ok:
        status = STATUS_TRANSLATIONAL
    return status, S, Ci


@kernel
def index_kernel(poses, A, U, l, c, branch, out_index, out_status):
    """I = sqrt(lambda_min) [m] for each pose of ``poses`` (N, 6); status per pose (as kernels.index_kernel)."""
    G = np.empty(21)
    legs = np.empty((6, 7))
    for n in range(poses.shape[0]):
        pose = poses[n]
        status = STATUS_NOT_FINITE
        if pose_finite(pose):
            status, S, _ = _gramian(pose, A, U, l, c, branch, G, legs)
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
    poses, A, U, l, c, branch, want_gradient, out_index, out_lambdas, out_twist, out_gradient, out_status
):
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
            status, S, Ci = _gramian(pose, A, U, l, c, branch, G, legs)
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
            u0, u1, u2 = U[i, 0], U[i, 1], U[i, 2]
            inv_su = 1.0 / (s0 * u0 + s1 * u1 + s2 * u2)
            inv_l = 1.0 / l[i]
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
                dq = (s0 * dc0 + s1 * dc1 + s2 * dc2) * inv_su
                ds0 = (dc0 - u0 * dq) * inv_l
                ds1 = (dc1 - u1 * dq) * inv_l
                ds2 = (dc2 - u2 * dq) * inv_l
                dm0 = dc1 * s2 - dc2 * s1 + c1 * ds2 - c2 * ds1
                dm1 = dc2 * s0 - dc0 * s2 + c2 * ds0 - c0 * ds2
                dm2 = dc0 * s1 - dc1 * s0 + c0 * ds1 - c1 * ds0
                dws = dm0 * w0 + dm1 * w1 + dm2 * w2 + ds0 * v0 + ds1 * v1 + ds2 * v2
                g[k] += 2.0 * ws * dws
        for k in range(6):
            out_gradient[n, k] = g[k] / (2.0 * index)


@kernel
def leg_kernel(poses, A, U, l, c, branch, out_q, out_elbows, out_joints, out_rods, out_status):
    """Slider positions q (N, 6) [m]; the sliders B_i (in the Hexa's elbow slot), platform joints C
    and rod directions s (N, 6, 3)."""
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
            st, c0, c1, c2, s0, s1, s2, q = _leg(i, pose, R, A, U, l, c, branch)
            status = max(status, st)
            out_q[n, i] = q
            out_joints[n, i, 0], out_joints[n, i, 1], out_joints[n, i, 2] = c0, c1, c2
            out_rods[n, i, 0], out_rods[n, i, 1], out_rods[n, i, 2] = s0, s1, s2
            for r in range(3):
                out_elbows[n, i, r] = A[i, r] + q * U[i, r]
        out_status[n] = status
        if status == STATUS_UNREACHABLE:
            out_q[n, :] = np.nan
            out_elbows[n, :, :] = np.nan
            out_rods[n, :, :] = np.nan


@kernel
def limits_kernel(
    poses, A, U, l, c, branch, lower, upper, u_axes, u_cos, s_axes, s_cos,
    out_q, out_status, out_margin, out_u_cos, out_s_cos, out_within,
):  # fmt: skip
    """Slider positions [m], margins to the slider limits [m] and passive-joint cone cosines per pose.

    As kernels.limits_kernel; the universal joint rides the slider without turning, so its cone
    axis is in the base frame; the spherical joint's in the platform frame (R^T s).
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
            st, _, _, _, s0, s1, s2, q = _leg(i, pose, R, A, U, l, c, branch)
            status = max(status, st)
            out_q[n, i] = q
            margin = min(q - lower[i], upper[i] - q)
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
def joint_derivatives_kernel(poses_minus, poses_plus, poses, du, A, U, l, c, branch, out_first, out_second):
    """dq/du and d2q/du2 (N, 6) [m per unit of u] by central differences of the slider positions."""
    for n in range(poses.shape[0]):
        if not (pose_finite(poses[n]) and pose_finite(poses_minus[n]) and pose_finite(poses_plus[n])):
            out_first[n, :] = np.nan
            out_second[n, :] = np.nan
            continue
        Rm = rotation_entries(poses_minus[n, 3], poses_minus[n, 4], poses_minus[n, 5])
        R0 = rotation_entries(poses[n, 3], poses[n, 4], poses[n, 5])
        Rp = rotation_entries(poses_plus[n, 3], poses_plus[n, 4], poses_plus[n, 5])
        for i in range(6):
            stm, _, _, _, _, _, _, qm = _leg(i, poses_minus[n], Rm, A, U, l, c, branch)
            st0, _, _, _, _, _, _, q0 = _leg(i, poses[n], R0, A, U, l, c, branch)
            stp, _, _, _, _, _, _, qp = _leg(i, poses_plus[n], Rp, A, U, l, c, branch)
            if max(stm, st0, stp) == STATUS_UNREACHABLE:
                out_first[n, i] = np.nan
                out_second[n, i] = np.nan
                continue
            h = du[n]
            out_first[n, i] = (qp - qm) / (2.0 * h)
            out_second[n, i] = (qp - 2.0 * q0 + qm) / (h * h)
