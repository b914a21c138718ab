"""Compiled per-pose constants for the certified bounds of hexa_check.index.bounds.

Per pose: sigma_b = sqrt(lambda_min(C)) (C = sum s_i s_i^T, the smallest singular value of the
force block W_b of the wrench matrix), |W_a|_F (the moment block about the platform centre,
rows (R c_i) x s_i) and each leg's conditioning g_i = |s_i . t_i| (t_i the unit tangent of the
elbow circle; g_i = 0 is a leg singularity). Written like hexa_check.kinematics.kernels.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.kernels import (
    STATUS_NOT_FINITE,
    STATUS_TRANSLATIONAL,
    STATUS_UNREACHABLE,
    _cone_cosines,
    _eigenvalues,
    _gramian,
    _inline,
    _kernel,
    _leg,
    _pose_finite,
    _rotation,
)

#: relative slack taken off lambda_min(C) for its floating-point error (of trace(C))
EIGEN_SLACK = 1e-12


@_kernel
def neighbourhood_kernel(poses, A, U, E1, E2, a, l, c, branch, out_sigma_b, out_wa, out_g):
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


@_inline
def _cone_angle(cosine):
    """arccos of a cosine clipped to [-1, 1] [rad]; NaN stays NaN."""
    if math.isnan(cosine):
        return math.nan
    return math.acos(min(1.0, max(-1.0, cosine)))


@_kernel
def boundary_constants_kernel(
    poses, velocity, acceleration, A, U, E1, E2, a, l, c, branch, lower, upper, u_axes, u_half, s_axes,
    s_half, out_index, out_status, out_sb, out_wa, out_g, out_um, out_sm, out_jm, out_twist,
):  # fmt: skip
    """Everything the window bounds need at each pose (N, 6), with the legs solved once: I [m]
    and its status (kernels.index_kernel), sigma_b, |W_a|_F and g (neighbourhood_kernel), the
    universal / spherical cone margins (half angle minus the rod's angle) and the active-joint
    margins [rad] (kernels.limits_kernel). NaN where those kernels give NaN.

    With joint velocities ``velocity`` and accelerations ``acceleration`` (N, 6) [rad/s, rad/s^2]
    (empty arrays: none), also ``out_twist`` (N, 4): |omega| [rad/s], |v| of the platform centre
    [m/s] of the twist t with W t = J qdot, and the same norms of t' with W t' = J qddot; NaN
    where W is numerically singular.
    """
    G = np.empty(21)
    legs = np.empty((6, 8))
    Wt = np.empty((6, 8))
    for n in range(poses.shape[0]):
        out_twist[n, :] = np.nan
        pose = poses[n]
        if not _pose_finite(pose):
            out_index[n] = np.nan
            out_status[n] = STATUS_NOT_FINITE
            out_sb[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            out_um[n, :] = np.nan
            out_sm[n, :] = np.nan
            out_jm[n, :] = np.nan
            continue
        status, S, _ = _gramian(pose, A, E1, E2, a, l, c, branch, G, legs)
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
            lam, _, _ = _eigenvalues(S)
            out_index[n] = math.sqrt(max(lam, 0.0))
        R = _rotation(pose[3], pose[4], pose[5])
        c00 = c01 = c02 = c11 = c12 = c22 = 0.0
        wa = 0.0
        for i in range(6):
            c0, c1, c2 = legs[i, 0], legs[i, 1], legs[i, 2]
            s0, s1, s2 = legs[i, 3], legs[i, 4], legs[i, 5]
            cq, sq = legs[i, 6], legs[i, 7]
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
            q = math.atan2(sq, cq)
            out_jm[n, i] = min(q - lower[i], upper[i] - q)
            uc, sc = _cone_cosines(i, R, U, E1, E2, cq, sq, s0, s1, s2, u_axes, s_axes)
            out_um[n, i] = u_half - _cone_angle(uc)
            out_sm[n, i] = s_half - _cone_angle(sc)
            if velocity.shape[0] > 0:  # a row of W t = J qdot: [m_i, s_i] . t = a_i (s_i . t_i) qdot_i
                Wt[i, 0], Wt[i, 1], Wt[i, 2], Wt[i, 3], Wt[i, 4], Wt[i, 5] = m0, m1, m2, s0, s1, s2
                Wt[i, 6] = a[i] * (s0 * t0 + s1 * t1 + s2 * t2) * velocity[n, i]
                Wt[i, 7] = a[i] * (s0 * t0 + s1 * t1 + s2 * t2) * acceleration[n, i]
        lam0, _, _ = _eigenvalues((c00, c01, c02, c11, c12, c22))
        lam0 -= EIGEN_SLACK * (c00 + c11 + c22)
        out_sb[n] = math.sqrt(lam0) if lam0 > 0.0 else 0.0
        out_wa[n] = math.sqrt(wa)
        if velocity.shape[0] > 0:
            _twist_norms(Wt, out_twist[n])


@_inline
def _twist_norms(Wt, out):
    """out (4): |omega|, |v| of the solutions t of the 6x6 systems Wt[:, :6] t = Wt[:, 6] and
    Wt[:, 7] (Gaussian elimination with partial pivoting, in place); unchanged (NaN) where a
    pivot vanishes."""
    for col in range(6):
        best, row = abs(Wt[col, col]), col
        for r in range(col + 1, 6):
            if abs(Wt[r, col]) > best:
                best, row = abs(Wt[r, col]), r
        if not best > 1e-12:
            return
        if row != col:
            for k in range(8):
                Wt[col, k], Wt[row, k] = Wt[row, k], Wt[col, k]
        for r in range(col + 1, 6):
            f = Wt[r, col] / Wt[col, col]
            for k in range(col, 8):
                Wt[r, k] -= f * Wt[col, k]
    for rhs in (6, 7):
        for col in range(5, -1, -1):
            x = Wt[col, rhs]
            for k in range(col + 1, 6):
                x -= Wt[col, k] * Wt[k, rhs]
            Wt[col, rhs] = x / Wt[col, col]
        out[2 * (rhs - 6)] = math.sqrt(Wt[0, rhs] ** 2 + Wt[1, rhs] ** 2 + Wt[2, rhs] ** 2)
        out[2 * (rhs - 6) + 1] = math.sqrt(Wt[3, rhs] ** 2 + Wt[4, rhs] ** 2 + Wt[5, rhs] ** 2)


# ---- certified drops (hexa_check.index.bounds states the maths) ----

CONDITIONING_FLOOR = 1e-3  #: a leg counts as proven regular while g_i stays above this
BALL_ITERATIONS = 8  #: fixed-point steps on the platform's position and rotation lengths
BALL_SLACK = 1.05  #: the lengths checked are the fixed point times this
SINGLE_ENDED = 0  #: a period's bound from each end alone (joint boxes)
PROPORTIONAL = 1  #: every length grows with one fraction of the period (time or path parameter)
GENERAL = 2  #: lengths grow independently: sqrt(2) on the norms of the index drop


@_inline
def _turn(chord):
    """Angle between two unit vectors at distance ``chord`` [rad]."""
    return 2.0 * math.asin(chord / 2.0) if 0.0 <= chord < 2.0 else math.inf


@_inline
def _drop(I, sb, wa, g, lx, lr, lq, cn, a, l, du, dsp):
    """Largest fall of I over paths of position length lx [m], rotation lr [rad], joints lq (6) [rad];
    the cone-margin falls go into du, dsp (6). Returns (drop of I, ea, eb, v_max); inf: not proven."""
    ea2 = 0.0
    eb2 = 0.0
    ok = True
    for i in range(6):
        dC = lx + cn[i] * lr
        ds = (dC + a[i] * lq[i]) / l[i]
        dm = cn[i] * (lr + ds)
        ea2 += dm * dm
        eb2 += ds * ds
        if not (g[i] - ds - lq[i] > CONDITIONING_FLOOR):
            ok = False
        turn = _turn(ds)
        du[i] = turn + lq[i]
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


@_inline
def _ball(I, sb, wa, drive, rot, pos, lq, cn, a, l):
    """One fixed-point step on the platform's (rotation [rad], position [m]) lengths (stops)."""
    ea2 = 0.0
    eb2 = 0.0
    for i in range(6):
        dC = pos + cn[i] * rot
        ds = (dC + a[i] * lq[i]) / l[i]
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


@_inline
def _joint_drop(I, sb, wa, g, lq, cn, a, l, du, dsp):
    """Drops along a joint path of lengths lq (6) [rad] (or within a joint box lq): the platform
    follows the joints; the ball's lengths come from a fixed point. Returns the drop of I."""
    drive2 = 0.0
    for i in range(6):
        drive2 += (a[i] * lq[i]) ** 2
    drive = math.sqrt(drive2)
    rot, pos = 0.0, 0.0
    for _ in range(BALL_ITERATIONS):
        rot, pos = _ball(I, sb, wa, drive, rot, pos, lq, cn, a, l)
    rot, pos = rot * BALL_SLACK, pos * BALL_SLACK
    rot_new, pos_new = _ball(I, sb, wa, drive, rot, pos, lq, cn, a, l)
    if not (rot_new <= rot and pos_new <= pos):
        for i in range(6):
            du[i] = math.inf
            dsp[i] = math.inf
        return math.inf
    return _drop(I, sb, wa, g, pos, rot, lq, cn, a, l, du, dsp)[0]


@_inline
def _period_min(v0, v1, k0, k1):
    """min over lambda of max(v0 - lambda k0, v1 - (1 - lambda) k1); -inf when not proven."""
    if not (math.isfinite(v0) and math.isfinite(v1) and math.isfinite(k0) and math.isfinite(k1)):
        return -math.inf
    total = k0 + k1
    lam = (v0 - v1 + k1) / total if total > 0.0 else 0.5
    lam = min(1.0, max(0.0, lam))
    return min(max(v0 - lam * k0, v1 - (1.0 - lam) * k1), min(v0, v1))


@_inline
def _single(v0, v1, k0, k1):
    """max(v0 - k0, v1 - k1): each end's bound alone; -inf when neither is proven."""
    b0 = v0 - k0 if (math.isfinite(v0) and math.isfinite(k0)) else -math.inf
    b1 = v1 - k1 if (math.isfinite(v1) and math.isfinite(k1)) else -math.inf
    return max(b0, b1)


@_kernel
def joint_period_kernel(
    I0, sb0, wa0, g0, um0, sm0, lq0, I1, sb1, wa1, g1, um1, sm1, lq1, mode, cn, a, l, out_index, out_cone
):
    """Proven lower bounds of I [m] and of the smallest passive-cone margin [rad] over a period
    whose joints travel at most lq0 (lq1) from its start (end), shapes (N,) and (N, 6).

    ``mode`` SINGLE_ENDED: joint boxes, each end alone; PROPORTIONAL: path lengths growing with
    one fraction of the period (period_minimum of hexa_check.index.bounds).
    """
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I0.shape[0]):
        k0 = _joint_drop(I0[n], sb0[n], wa0[n], g0[n], lq0[n], cn, a, l, du0, ds0)
        k1 = _joint_drop(I1[n], sb1[n], wa1[n], g1[n], lq1[n], cn, a, l, du1, ds1)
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


@_inline
def _window_box(x, low, high):
    """Largest per-axis distance [rad] from x to a window's joint excursion [low, high]; inf
    where any of them is not finite (not proven)."""
    below, above = x - low, high - x
    if not (math.isfinite(below) and math.isfinite(above)):
        return math.inf
    return max(below, above)


@_kernel
def joint_windows_kernel(I, sb, wa, g, um, sm, position, low, high, cn, a, l, out_index, out_cone):
    """Per stop n cut into K windows: the lowest proven I [m] and the lowest proven passive-cone
    margin [rad] over all its windows (joint_period_kernel's SINGLE_ENDED rule, window by window).

    Boundary constants I, sb, wa (N, K+1), g, um, sm (N, K+1, 6) and boundary displacements
    ``position`` (N, K+1, 6) [rad]; each window's exact per-axis excursion ``low``, ``high``
    (N, K, 6) [rad]. Window w is proven from boundary w with its joint box from there and from
    boundary w+1 with its own (the same windows and boxes as joint_period_bounds is given by
    hexa_check.braking.check, without the per-window copies). NaN bounds count as -inf.
    """
    lq0, lq1 = np.empty(6), np.empty(6)
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I.shape[0]):
        index = math.inf
        cone = math.inf
        for w in range(low.shape[1]):
            for i in range(6):
                lq0[i] = _window_box(position[n, w, i], low[n, w, i], high[n, w, i])
                lq1[i] = _window_box(position[n, w + 1, i], low[n, w, i], high[n, w, i])
            k0 = _joint_drop(I[n, w], sb[n, w], wa[n, w], g[n, w], lq0, cn, a, l, du0, ds0)
            k1 = _joint_drop(I[n, w + 1], sb[n, w + 1], wa[n, w + 1], g[n, w + 1], lq1, cn, a, l, du1, ds1)
            bound = _single(I[n, w], I[n, w + 1], k0, k1)
            index = min(index, bound if not math.isnan(bound) else -math.inf)
            for i in range(6):
                u = _single(um[n, w, i], um[n, w + 1, i], du0[i], du1[i])
                s = _single(sm[n, w, i], sm[n, w + 1, i], ds0[i], ds1[i])
                cone = min(cone, u if not math.isnan(u) else -math.inf)
                cone = min(cone, s if not math.isnan(s) else -math.inf)
        out_index[n] = index
        out_cone[n] = cone


@_inline
def _twist_ball(I, sb, wa, tw, qd, accel, jerk, lq, dt, rot, pos, cn, a, l):
    """One fixed-point step on the (rotation [rad], position [m]) lengths of a joint path of
    duration dt [s] from a pose with twist norms tw (4: |omega|, |v| of W^-1 J qdot and of
    W^-1 J qddot there), |joint rates| qd (6), joint accelerations within accel (6), jerks within
    jerk (6) and joints within the box lq (6) (docs/certified_bounds.md, section 4)."""
    ea2 = 0.0
    eb2 = 0.0
    rho2 = 0.0
    jerk2 = 0.0
    for i in range(6):
        dC = pos + cn[i] * rot
        ds = (dC + a[i] * lq[i]) / l[i]
        dm = cn[i] * (rot + ds)
        ea2 += dm * dm
        eb2 += ds * ds
        # |J - J_0| |qdot|, J_ii = a_i (s_i . t_i): s_i turns by ds_i, t_i by lq_i
        rho2 += (a[i] * (ds + lq[i]) * (qd[i] + accel[i] * dt)) ** 2
        jerk2 += (a[i] * jerk[i]) ** 2  # |J_0| |qdot - qdot_0 - qddot_0 s| <= a_i jerk_i s^2 / 2
    ea, eb = math.sqrt(ea2), math.sqrt(eb2)
    room = sb - eb
    if not room > 0.0:
        return math.inf, math.inf
    wa_hi = wa + ea
    index_lo = I - (ea + eb * wa_hi / room)
    if not index_lo > 0.0:
        return math.inf, math.inf
    # rho = J qdot - W t_lin = W (t - t_lin), t_lin = t_0 + t'_0 s: its integral over the path
    rho = dt * (math.sqrt(rho2) + ea * (tw[0] + tw[2] * dt) + eb * (tw[1] + tw[3] * dt))
    rho += dt * dt * dt / 6.0 * math.sqrt(jerk2)
    rot_new = dt * tw[0] + 0.5 * dt * dt * tw[2] + rho / index_lo
    return rot_new, dt * tw[1] + 0.5 * dt * dt * tw[3] + (1.0 + wa_hi / index_lo) * rho / room


@_inline
def twist_lengths(I, sb, wa, tw, qd, accel, jerk, lq, dt, cn, a, l):
    """Proven (rotation [rad], position [m]) path lengths of the platform over a joint path of
    duration dt [s] (_twist_ball's arguments), from a fixed point checked with BALL_SLACK; inf
    where not proven."""
    finite = math.isfinite(dt)
    for k in range(4):
        finite = finite and math.isfinite(tw[k])
    if not finite:
        return math.inf, math.inf
    rot, pos = dt * tw[0] + 0.5 * dt * dt * tw[2], dt * tw[1] + 0.5 * dt * dt * tw[3]
    for _ in range(BALL_ITERATIONS):
        rot_new, pos_new = _twist_ball(I, sb, wa, tw, qd, accel, jerk, lq, dt, rot, pos, cn, a, l)
        settled = rot_new <= rot * 1.001 and pos_new <= pos * 1.001  # the slack check below proves it
        rot, pos = rot_new, pos_new
        if settled or not (math.isfinite(rot) and math.isfinite(pos)):
            break
    rot, pos = rot * BALL_SLACK, pos * BALL_SLACK
    rot_new, pos_new = _twist_ball(I, sb, wa, tw, qd, accel, jerk, lq, dt, rot, pos, cn, a, l)
    if not (rot_new <= rot and pos_new <= pos):
        return math.inf, math.inf
    return rot, pos


@_inline
def _twist_drop(I, sb, wa, g, tw, qd, accel, jerk, lq, dt, cn, a, l, du, dsp):
    """Drops along a joint path of duration dt [s] (_twist_ball's arguments): _joint_drop with the
    platform's lengths from its actual twist and twist rate plus a proven remainder
    (twist_lengths). Returns the drop of I (inf: not proven)."""
    rot, pos = twist_lengths(I, sb, wa, tw, qd, accel, jerk, lq, dt, cn, a, l)
    if not (math.isfinite(rot) and math.isfinite(pos)):
        for i in range(6):
            du[i] = math.inf
            dsp[i] = math.inf
        return math.inf
    return _drop(I, sb, wa, g, pos, rot, lq, cn, a, l, du, dsp)[0]


@_kernel
def joint_windows_twist_kernel(
    I, sb, wa, g, um, sm, twist, velocity, position, low, high, dt, accel, jerk, cn, a, l, out_index, out_cone
):
    """joint_windows_kernel with each end's drop the direction-aware one (_twist_drop), or the
    joint-box drop (_joint_drop) where that is not proven: twist norms ``twist`` (N, K+1, 4) and joint rates
    ``velocity`` (N, K+1, 6) at the boundaries, window durations dt (N, K) [s], per stop the
    largest |joint acceleration| ``accel`` (N, 6) [rad/s^2], the jerk limits ``jerk`` (6)
    [rad/s^3]."""
    lq0, lq1, qd0, qd1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    hq0, hq1, hu0, hs0, hu1, hs1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I.shape[0]):
        index = math.inf
        cone = math.inf
        for w in range(low.shape[1]):
            for i in range(6):
                lq0[i] = _window_box(position[n, w, i], low[n, w, i], high[n, w, i])
                lq1[i] = _window_box(position[n, w + 1, i], low[n, w, i], high[n, w, i])
                qd0[i], qd1[i] = abs(velocity[n, w, i]), abs(velocity[n, w + 1, i])
            k0 = _twist_drop(I[n, w], sb[n, w], wa[n, w], g[n, w], twist[n, w], qd0, accel[n], jerk, lq0,
                             dt[n, w], cn, a, l, du0, ds0)  # fmt: skip
            k1 = _twist_drop(I[n, w + 1], sb[n, w + 1], wa[n, w + 1], g[n, w + 1], twist[n, w + 1], qd1,
                             accel[n], jerk, lq1, dt[n, w], cn, a, l, du1, ds1)  # fmt: skip
            if not math.isfinite(k0):  # the joint box alone (it holds for any path in the box)
                k0 = _joint_drop(I[n, w], sb[n, w], wa[n, w], g[n, w], lq0, cn, a, l, du0, ds0)
            if not math.isfinite(k1):
                k1 = _joint_drop(I[n, w + 1], sb[n, w + 1], wa[n, w + 1], g[n, w + 1], lq1, cn, a, l, du1, ds1)
            bound = _single(I[n, w], I[n, w + 1], k0, k1)
            # or the window split at its time midpoint, each half from its own end: the halves'
            # joint boxes from |qdot| tau + accel tau^2 / 2 (tau = dt / 2), capped by the window's
            half = 0.5 * dt[n, w]
            for i in range(6):
                hq0[i] = min(lq0[i], qd0[i] * half + 0.5 * accel[n, i] * half * half)
                hq1[i] = min(lq1[i], qd1[i] * half + 0.5 * accel[n, i] * half * half)
            h0 = _twist_drop(I[n, w], sb[n, w], wa[n, w], g[n, w], twist[n, w], qd0, accel[n], jerk, hq0,
                             half, cn, a, l, hu0, hs0)  # fmt: skip
            h1 = _twist_drop(I[n, w + 1], sb[n, w + 1], wa[n, w + 1], g[n, w + 1], twist[n, w + 1], qd1,
                             accel[n], jerk, hq1, half, cn, a, l, hu1, hs1)  # fmt: skip
            bound = max(bound, _split(I[n, w], I[n, w + 1], h0, h1))
            index = min(index, bound if not math.isnan(bound) else -math.inf)
            for i in range(6):
                u = max(_single(um[n, w, i], um[n, w + 1, i], du0[i], du1[i]),
                        _split(um[n, w, i], um[n, w + 1, i], hu0[i], hu1[i]))  # fmt: skip
                s = max(_single(sm[n, w, i], sm[n, w + 1, i], ds0[i], ds1[i]),
                        _split(sm[n, w, i], sm[n, w + 1, i], hs0[i], hs1[i]))  # fmt: skip
                cone = min(cone, u if not math.isnan(u) else -math.inf)
                cone = min(cone, s if not math.isnan(s) else -math.inf)
        out_index[n] = index
        out_cone[n] = cone


@_kernel
def node_windows_twist_kernel(
    left, right, stop, low, high, wanted, I, sb, wa, g, um, sm, twist, velocity, position, time, accel, jerk, cn, a,
    l, out_index, out_cone,
):  # fmt: skip
    """joint_windows_twist_kernel's bound for W windows given by their end boundaries, one bound
    per window: window w runs from boundary ``left[w]`` to ``right[w]`` (W,) of stop ``stop[w]``,
    its excursion ``low``, ``high`` (W, 6) [rad]; per boundary the constants I, sb, wa (B,), g,
    um, sm (B, 6), the twist norms (B, 4), joint rates (B, 6) [rad/s], displacements (B, 6) [rad]
    and times (B,) [s]; per stop the largest |joint acceleration| ``accel`` (N, 6) [rad/s^2]; the
    jerk limits (6) [rad/s^3]. Outputs per window: the bounds of I [m] and of the smallest cone
    margin [rad]. (The window body is joint_windows_twist_kernel's; a test checks they agree.)

    ``wanted`` (W,) [m]: where the two halves (each from its own end) already prove I >= wanted[w]
    and every cone margin >= 0, their bound is returned and the whole-window drops are not
    computed (at most the full rule's, still proven and >= wanted; inf: always the full rule)."""
    lq0, lq1, qd0, qd1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    du0, ds0, du1, ds1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    hq0, hq1, hu0, hs0, hu1, hs1 = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for w in range(left.shape[0]):
        p, q, n = left[w], right[w], stop[w]
        dt = time[q] - time[p]
        for i in range(6):
            lq0[i] = _window_box(position[p, i], low[w, i], high[w, i])
            lq1[i] = _window_box(position[q, i], low[w, i], high[w, i])
            qd0[i], qd1[i] = abs(velocity[p, i]), abs(velocity[q, i])
        # the window split at its time midpoint, each half from its own end (as there): the
        # halves' joint boxes from |qdot| tau + accel tau^2 / 2 (tau = dt / 2), capped by the window's
        half = 0.5 * dt
        for i in range(6):
            hq0[i] = min(lq0[i], qd0[i] * half + 0.5 * accel[n, i] * half * half)
            hq1[i] = min(lq1[i], qd1[i] * half + 0.5 * accel[n, i] * half * half)
        h0 = _twist_drop(I[p], sb[p], wa[p], g[p], twist[p], qd0, accel[n], jerk, hq0, half, cn, a, l, hu0, hs0)
        h1 = _twist_drop(I[q], sb[q], wa[q], g[q], twist[q], qd1, accel[n], jerk, hq1, half, cn, a, l, hu1, hs1)
        halves = _split(I[p], I[q], h0, h1)
        if halves >= wanted[w]:  # enough from the halves: the whole-window drops are not needed
            cone = math.inf
            for i in range(6):
                cone = min(cone, _split(um[p, i], um[q, i], hu0[i], hu1[i]), _split(sm[p, i], sm[q, i], hs0[i], hs1[i]))
            if cone >= 0.0:
                out_index[w] = halves
                out_cone[w] = cone
                continue
        k0 = _twist_drop(I[p], sb[p], wa[p], g[p], twist[p], qd0, accel[n], jerk, lq0, dt, cn, a, l, du0, ds0)
        k1 = _twist_drop(I[q], sb[q], wa[q], g[q], twist[q], qd1, accel[n], jerk, lq1, dt, cn, a, l, du1, ds1)
        if not math.isfinite(k0):  # the joint box alone (it holds for any path in the box)
            k0 = _joint_drop(I[p], sb[p], wa[p], g[p], lq0, cn, a, l, du0, ds0)
        if not math.isfinite(k1):
            k1 = _joint_drop(I[q], sb[q], wa[q], g[q], lq1, cn, a, l, du1, ds1)
        bound = max(_single(I[p], I[q], k0, k1), halves)
        out_index[w] = bound if not math.isnan(bound) else -math.inf
        cone = math.inf
        for i in range(6):
            u = max(_single(um[p, i], um[q, i], du0[i], du1[i]), _split(um[p, i], um[q, i], hu0[i], hu1[i]))
            s = max(_single(sm[p, i], sm[q, i], ds0[i], ds1[i]), _split(sm[p, i], sm[q, i], hs0[i], hs1[i]))
            cone = min(cone, u if not math.isnan(u) else -math.inf)
            cone = min(cone, s if not math.isnan(s) else -math.inf)
        out_cone[w] = cone


@_inline
def _split(v0, v1, k0, k1):
    """min(v0 - k0, v1 - k1): the first half from its start, the second from its end; -inf
    unless both are proven."""
    if not (math.isfinite(v0) and math.isfinite(v1) and math.isfinite(k0) and math.isfinite(k1)):
        return -math.inf
    return min(v0 - k0, v1 - k1)


@_inline
def _path_joints(g, lx, lr, cn, a, l, lq):
    """Joint lengths lq (6) [rad] along a pose path: |dq_i| <= |dC_i| / (a_i g_floor), the floor
    (half, else a quarter of g_i) proven by a fixed point; inf where neither holds."""
    for i in range(6):
        dC = lx + cn[i] * lr
        lq[i] = math.inf
        for share in (0.5, 0.25):
            floor = share * g[i]
            if floor > 0.0:
                trial = dC / (a[i] * floor)
                ds = (dC + a[i] * trial) / l[i]
                if g[i] - ds - trial >= floor:
                    lq[i] = trial
                    break


@_kernel
def pose_period_kernel(
    I0, sb0, wa0, g0, um0, sm0, jm0, I1, sb1, wa1, g1, um1, sm1, jm1, lx, lr, mode, cn, a, l,
    out_index, out_cone, out_joint,
):  # fmt: skip
    """Proven lower bounds of I [m], the smallest cone margin and the smallest joint margin [rad]
    over a period of the programmed path whose pose travels at most lx [m] and lr [rad].

    ``mode[n]`` PROPORTIONAL (position and rotation lengths grow with one fraction: a linear move
    or a dwell) or GENERAL (sqrt(2) on the norms of the index drop; cone and joint drops are
    additive along the path, so their two-ended mean holds as is).
    """
    lq0, lq1, lqc, g_common = np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    du0, ds0, du1, ds1, duc, dsc = np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6), np.empty(6)
    for n in range(I0.shape[0]):
        _path_joints(g0[n], lx[n], lr[n], cn, a, l, lq0)
        _path_joints(g1[n], lx[n], lr[n], cn, a, l, lq1)
        k0, _, _, v0 = _drop(I0[n], sb0[n], wa0[n], g0[n], lx[n], lr[n], lq0, cn, a, l, du0, ds0)
        k1, _, _, v1 = _drop(I1[n], sb1[n], wa1[n], g1[n], lx[n], lr[n], lq1, cn, a, l, du1, ds1)
        if mode[n] == PROPORTIONAL:
            index = _period_min(I0[n], I1[n], k0, k1)
            cone = math.inf
            joint = math.inf
            for i in range(6):
                cone = min(cone, _period_min(um0[n, i], um1[n, i], du0[i], du1[i]))
                cone = min(cone, _period_min(sm0[n, i], sm1[n, i], ds0[i], ds1[i]))
                joint = min(joint, _period_min(jm0[n, i], jm1[n, i], lq0[i], lq1[i]))
        else:
            for i in range(6):
                lqc[i] = max(lq0[i], lq1[i])
                g_common[i] = min(g0[n, i], g1[n, i])
            # the common (larger) drop bounds both ends' drops at every split of the path
            _, ea, eb, _ = _drop(min(I0[n], I1[n]), min(sb0[n], sb1[n]), max(wa0[n], wa1[n]), g_common,
                                 lx[n], lr[n], lqc, cn, a, l, duc, dsc)  # fmt: skip
            index = _single(I0[n], I1[n], k0, k1)
            if math.isfinite(k0) and math.isfinite(k1) and math.isfinite(ea):
                mean = (I0[n] + I1[n] - math.sqrt(2.0) * (ea + eb * max(v0, v1))) / 2.0
                index = max(index, min(mean, min(I0[n], I1[n])))
            cone = math.inf
            joint = math.inf
            for i in range(6):
                cone = min(cone, _general(um0[n, i], um1[n, i], du0[i], du1[i], duc[i]))
                cone = min(cone, _general(sm0[n, i], sm1[n, i], ds0[i], ds1[i], dsc[i]))
                joint = min(joint, _general(jm0[n, i], jm1[n, i], lq0[i], lq1[i], lqc[i]))
        out_index[n] = index
        out_cone[n] = cone
        out_joint[n] = joint


@_inline
def _general(v0, v1, k0, k1, kc):
    """A margin whose drop is additive along the path (common drop kc over the whole period)."""
    best = _single(v0, v1, k0, k1)
    if math.isfinite(v0) and math.isfinite(v1) and math.isfinite(kc):
        best = max(best, min((v0 + v1 - kc) / 2.0, min(v0, v1)))
    return best
