"""Compiled certified-bound kernels of a 6-UPS robot, the counterpart of bounds_kernel.py (the Hexa's).

Same contracts, argument order and modes as :mod:`hexa_check.kinematics.bounds_kernel`; the per-leg
"conditioning" slot of the constants holds the leg length L_i [m] at the base pose, and the
geometry arguments are the platform-joint radii |c_i| [m] alone. What changes against the Hexa
(docs/certified_bounds.md, section 9, states and proves it):

- leg directions: s_i = d_i / |d_i|, d_i = C_i - A_i with A_i fixed, so |ds_i/dtau| <= |dC_i/dtau| / L_i,
  and while C_i has moved a path length dC_i, L_i >= L_i0 - dC_i (|d| is 1-Lipschitz); hence
  |Delta s_i| <= dC_i / (L_i0 - dC_i), proven while L_i0 - dC_i > 0 (no conditioning floor: a UPS leg
  has no inverse singularity);
- actuators from a pose path: |Delta L_i| <= dC_i (the leg length is 1-Lipschitz in C_i);
- the platform from an actuator path (stops): W t = qdot exactly (J_q = identity), so the Hexa's
  ball argument holds with a_i = 1;
- passive cones: the universal joint's axis is fixed in the base (no arm turning it): its margin
  falls by at most the leg's turn; the spherical joint's by the turn plus the platform's rotation.

The index part (Weyl on W = [W_a W_b], rows (R c_i) x s_i and s_i) is the Hexa's unchanged.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.bounds_kernel import (
    BALL_ITERATIONS,
    BALL_SLACK,
    EIGEN_SLACK,
    PROPORTIONAL,
    SINGLE_ENDED,
    _general,
    _period_min,
    _single,
    _turn,
    _window_box,
)
from hexa_check.kinematics.eigen3 import eigenvalues
from hexa_check.kinematics.jit import inline, kernel
from hexa_check.kinematics.leg_ik import pose_finite, rotation_entries
from hexa_check.kinematics.status import STATUS_NOT_FINITE, STATUS_TRANSLATIONAL, STATUS_UNREACHABLE
from hexa_check.kinematics.ups_kernels import _gramian, _leg


@inline
def _cone_angle(cosine):
    if math.isnan(cosine):
        return math.nan
    return math.acos(min(1.0, max(-1.0, cosine)))


@inline
def _force_and_moment_blocks(pose, legs):
    """(sigma_b, |W_a|_F) from legs (6, 7): C_i, s_i, L_i; moments about the platform centre."""
    c00 = c01 = c02 = c11 = c12 = c22 = 0.0
    wa = 0.0
    for i in range(6):
        r0, r1, r2 = legs[i, 0] - pose[0], legs[i, 1] - pose[1], legs[i, 2] - pose[2]  # R c_i
        s0, s1, s2 = legs[i, 3], legs[i, 4], legs[i, 5]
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
    lam0, _, _ = eigenvalues((c00, c01, c02, c11, c12, c22))
    lam0 -= EIGEN_SLACK * (c00 + c11 + c22)
    return (math.sqrt(lam0) if lam0 > 0.0 else 0.0), math.sqrt(wa)


@kernel
def neighbourhood_kernel(poses, A, c, out_sigma_b, out_wa, out_g):
    """sigma_b (N,), |W_a|_F (N,) [m] and the leg lengths L (N, 6) [m] (the conditioning slot)."""
    legs = np.empty((6, 7))
    for n in range(poses.shape[0]):
        pose = poses[n]
        closed = pose_finite(pose)
        if closed:
            R = rotation_entries(pose[3], pose[4], pose[5])
            for i in range(6):
                st, c0, c1, c2, s0, s1, s2, length = _leg(i, pose, R, A, c)
                closed = closed and st != STATUS_UNREACHABLE
                legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
                legs[i, 3], legs[i, 4], legs[i, 5], legs[i, 6] = s0, s1, s2, length
        if not closed:
            out_sigma_b[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            continue
        out_sigma_b[n], out_wa[n] = _force_and_moment_blocks(pose, legs)
        for i in range(6):
            out_g[n, i] = legs[i, 6]


@kernel
def boundary_constants_kernel(
    poses, A, c, lower, upper, u_axes, u_half, s_axes, s_half,
    out_index, out_status, out_sb, out_wa, out_g, out_um, out_sm, out_jm,
):  # fmt: skip
    """I [m] and its status, sigma_b, |W_a|_F, the leg lengths L [m], the cone margins [rad] and
    the stroke margins [m] at each pose (N, 6), the legs solved once; NaN where not evaluable."""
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
            out_sb[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            out_um[n, :] = np.nan
            out_sm[n, :] = np.nan
            out_jm[n, :] = np.nan
            continue
        if status == STATUS_TRANSLATIONAL:
            out_index[n] = 0.0
        else:
            lam, _, _ = eigenvalues(S)
            out_index[n] = math.sqrt(max(lam, 0.0))
        out_sb[n], out_wa[n] = _force_and_moment_blocks(pose, legs)
        R = rotation_entries(pose[3], pose[4], pose[5])
        for i in range(6):
            s0, s1, s2, length = legs[i, 3], legs[i, 4], legs[i, 5], legs[i, 6]
            out_g[n, i] = length
            out_jm[n, i] = min(length - lower[i], upper[i] - length)
            uc = s0 * u_axes[i, 0] + s1 * u_axes[i, 1] + s2 * u_axes[i, 2]
            sc = (
                (R[0] * s0 + R[3] * s1 + R[6] * s2) * s_axes[i, 0]
                + (R[1] * s0 + R[4] * s1 + R[7] * s2) * s_axes[i, 1]
                + (R[2] * s0 + R[5] * s1 + R[8] * s2) * s_axes[i, 2]
            )
            out_um[n, i] = u_half - _cone_angle(uc)
            out_sm[n, i] = s_half - _cone_angle(sc)


@inline
def _drop(I, sb, wa, L, lx, lr, lq, cn, du, dsp):
    """Largest fall of I over paths of position length lx [m], rotation lr [rad] and actuator
    lengths lq (6) [m]; the cone-margin falls go into du, dsp (6). Returns (drop, ea, eb, v_max);
    inf: not proven."""
    ea2 = 0.0
    eb2 = 0.0
    ok = True
    for i in range(6):
        dC = lx + cn[i] * lr
        lo = L[i] - min(dC, lq[i])  # proven lower bound of the leg length along the way
        if not lo > 0.0:
            ok = False
            lo = 1.0
        ds = dC / lo
        dm = cn[i] * (lr + ds)
        ea2 += dm * dm
        eb2 += ds * ds
        turn = _turn(ds)
        du[i] = turn
        dsp[i] = turn + lr
    ea, eb = math.sqrt(ea2), math.sqrt(eb2)
    room = sb - eb
    if not (ok and room > 0.0):
        for i in range(6):
            du[i] = math.inf
            dsp[i] = math.inf
        return math.inf, math.inf, math.inf, math.inf
    v_max = (wa + ea) / room
    return ea + eb * v_max, ea, eb, v_max


@inline
def _ball(I, sb, wa, L, drive, rot, pos, lq, cn):
    """One fixed-point step on the platform's (rotation [rad], position [m]) lengths (stops)."""
    ea2 = 0.0
    eb2 = 0.0
    for i in range(6):
        dC = pos + cn[i] * rot
        lo = L[i] - min(dC, lq[i])
        if not lo > 0.0:
            return math.inf, math.inf
        ds = dC / lo
        dm = cn[i] * (rot + ds)
        ea2 += dm * dm
        eb2 += ds * ds
    ea, eb = math.sqrt(ea2), math.sqrt(eb2)
    room = sb - eb
    if not room > 0.0:
        return math.inf, math.inf
    index_lo = I - (ea + eb * (wa + ea) / room)
    if not index_lo > 0.0:
        return math.inf, math.inf
    rot_new = drive / index_lo
    return rot_new, (drive + (wa + ea) * rot_new) / room


@inline
def _joint_drop(I, sb, wa, L, lq, cn, du, dsp):
    """Drops along an actuator path of lengths lq (6) [m] (or within an actuator box lq): W t = qdot,
    the ball's lengths from a fixed point (as bounds_kernel._joint_drop with a_i = 1)."""
    drive2 = 0.0
    for i in range(6):
        drive2 += lq[i] * lq[i]
    drive = math.sqrt(drive2)
    rot, pos = 0.0, 0.0
    for _ in range(BALL_ITERATIONS):
        rot, pos = _ball(I, sb, wa, L, drive, rot, pos, lq, cn)
    rot, pos = rot * BALL_SLACK, pos * BALL_SLACK
    rot_new, pos_new = _ball(I, sb, wa, L, drive, rot, pos, lq, cn)
    if not (rot_new <= rot and pos_new <= pos):
        for i in range(6):
            du[i] = math.inf
            dsp[i] = math.inf
        return math.inf
    return _drop(I, sb, wa, L, pos, rot, lq, cn, du, dsp)[0]


@kernel
def joint_period_kernel(
    I0, sb0, wa0, g0, um0, sm0, lq0, I1, sb1, wa1, g1, um1, sm1, lq1, mode, cn, out_index, out_cone
):
    """As bounds_kernel.joint_period_kernel; g0, g1: leg lengths [m], lq0, lq1: actuator travel [m]."""
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I0.shape[0]):
        k0 = _joint_drop(I0[n], sb0[n], wa0[n], g0[n], lq0[n], cn, du0, ds0)
        k1 = _joint_drop(I1[n], sb1[n], wa1[n], g1[n], lq1[n], cn, du1, ds1)
        cone = math.inf
        if mode == SINGLE_ENDED:
            out_index[n] = _single(I0[n], I1[n], k0, k1)
            for i in range(6):
                cone = min(cone, _single(um0[n, i], um1[n, i], du0[i], du1[i]))
                cone = min(cone, _single(sm0[n, i], sm1[n, i], ds0[i], ds1[i]))
        else:
            out_index[n] = _period_min(I0[n], I1[n], k0, k1)
            for i in range(6):
                cone = min(cone, _period_min(um0[n, i], um1[n, i], du0[i], du1[i]))
                cone = min(cone, _period_min(sm0[n, i], sm1[n, i], ds0[i], ds1[i]))
        out_cone[n] = cone


@kernel
def joint_windows_kernel(I, sb, wa, g, um, sm, position, low, high, cn, out_index, out_cone):
    """As bounds_kernel.joint_windows_kernel (g: leg lengths [m]; displacements in [m])."""
    lq0, lq1 = np.empty(6), np.empty(6)
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I.shape[0]):
        index = math.inf
        cone = math.inf
        for w in range(low.shape[1]):
            for i in range(6):
                lq0[i] = _window_box(position[n, w, i], low[n, w, i], high[n, w, i])
                lq1[i] = _window_box(position[n, w + 1, i], low[n, w, i], high[n, w, i])
            k0 = _joint_drop(I[n, w], sb[n, w], wa[n, w], g[n, w], lq0, cn, du0, ds0)
            k1 = _joint_drop(I[n, w + 1], sb[n, w + 1], wa[n, w + 1], g[n, w + 1], lq1, cn, du1, ds1)
            bound = _single(I[n, w], I[n, w + 1], k0, k1)
            index = min(index, bound if not math.isnan(bound) else -math.inf)
            for i in range(6):
                u = _single(um[n, w, i], um[n, w + 1, i], du0[i], du1[i])
                s = _single(sm[n, w, i], sm[n, w + 1, i], ds0[i], ds1[i])
                cone = min(cone, u if not math.isnan(u) else -math.inf)
                cone = min(cone, s if not math.isnan(s) else -math.inf)
        out_index[n] = index
        out_cone[n] = cone


@kernel
def pose_period_kernel(
    I0, sb0, wa0, g0, um0, sm0, jm0, I1, sb1, wa1, g1, um1, sm1, jm1, lx, lr, mode, cn,
    out_index, out_cone, out_joint,
):  # fmt: skip
    """As bounds_kernel.pose_period_kernel; the actuators travel at most dC_i = lx + |c_i| lr [m]."""
    lq, g_common = np.empty(6), np.empty(6)
    du0, ds0, du1, ds1, duc, dsc = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I0.shape[0]):
        for i in range(6):
            lq[i] = lx[n] + cn[i] * lr[n]
        k0, _, _, v0 = _drop(I0[n], sb0[n], wa0[n], g0[n], lx[n], lr[n], lq, cn, du0, ds0)
        k1, _, _, v1 = _drop(I1[n], sb1[n], wa1[n], g1[n], lx[n], lr[n], lq, cn, du1, ds1)
        if mode[n] == PROPORTIONAL:
            index = _period_min(I0[n], I1[n], k0, k1)
            cone = math.inf
            joint = math.inf
            for i in range(6):
                cone = min(cone, _period_min(um0[n, i], um1[n, i], du0[i], du1[i]))
                cone = min(cone, _period_min(sm0[n, i], sm1[n, i], ds0[i], ds1[i]))
                joint = min(joint, _period_min(jm0[n, i], jm1[n, i], lq[i], lq[i]))
        else:
            for i in range(6):
                g_common[i] = min(g0[n, i], g1[n, i])
            _, ea, eb, _ = _drop(min(I0[n], I1[n]), min(sb0[n], sb1[n]), max(wa0[n], wa1[n]), g_common,
                                 lx[n], lr[n], lq, cn, duc, dsc)  # fmt: skip
            index = _single(I0[n], I1[n], k0, k1)
            if math.isfinite(k0) and math.isfinite(k1) and math.isfinite(ea):
                mean = (I0[n] + I1[n] - math.sqrt(2.0) * (ea + eb * max(v0, v1))) / 2.0
                index = max(index, min(mean, min(I0[n], I1[n])))
            cone = math.inf
            joint = math.inf
            for i in range(6):
                cone = min(cone, _general(um0[n, i], um1[n, i], du0[i], du1[i], duc[i]))
                cone = min(cone, _general(sm0[n, i], sm1[n, i], ds0[i], ds1[i], dsc[i]))
                joint = min(joint, _general(jm0[n, i], jm1[n, i], lq[i], lq[i], lq[i]))
        out_index[n] = index
        out_cone[n] = cone
        out_joint[n] = joint
