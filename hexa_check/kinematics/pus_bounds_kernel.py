"""Compiled per-pose constants for the certified bounds of a 6-PUS robot (bounds_kernel.py: the Hexa's).

A 6-PUS leg is the Hexa's with the elbow circle replaced by the rail: B_i = A_i + q_i u_i moves
exactly |dq_i| (a_i = 1 in docs/certified_bounds.md, sections 2-4), its unit tangent u_i is fixed
(the Hexa's |dt_i| <= |dq_i| holds with room to spare) and the leg's conditioning is
g_i = |s_i . u_i|. So the Hexa's period kernels apply with a_i = 1 (docs/certified_bounds.md,
section 10); this module gives the per-pose constants: sigma_b, |W_a|_F, g and the margins.
"""

from __future__ import annotations

import math

import numpy as np

from hexa_check.kinematics.bounds_kernel import _cone_angle
from hexa_check.kinematics.eigen3 import eigenvalues
from hexa_check.kinematics.jit import kernel
from hexa_check.kinematics.leg_ik import pose_finite, rotation_entries
from hexa_check.kinematics.pus_kernels import _gramian, _leg
from hexa_check.kinematics.status import STATUS_NOT_FINITE, STATUS_TRANSLATIONAL, STATUS_UNREACHABLE
from hexa_check.kinematics.ups_bounds_kernel import _force_and_moment_blocks


@kernel
def neighbourhood_kernel(poses, A, U, l, c, branch, out_sigma_b, out_wa, out_g):
    """sigma_b (N,), |W_a|_F (N,) [m] and the legs' conditioning g_i = |s_i . u_i| (N, 6)."""
    legs = np.empty((6, 7))
    for n in range(poses.shape[0]):
        pose = poses[n]
        closed = pose_finite(pose)
        if closed:
            R = rotation_entries(pose[3], pose[4], pose[5])
            for i in range(6):
                st, c0, c1, c2, s0, s1, s2, q = _leg(i, pose, R, A, U, l, c, branch)
                closed = closed and st != STATUS_UNREACHABLE
                legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
                legs[i, 3], legs[i, 4], legs[i, 5], legs[i, 6] = s0, s1, s2, q
        if not closed:
            out_sigma_b[n] = np.nan
            out_wa[n] = np.nan
            out_g[n, :] = np.nan
            continue
        out_sigma_b[n], out_wa[n] = _force_and_moment_blocks(pose, legs)
        for i in range(6):
            out_g[n, i] = abs(legs[i, 3] * U[i, 0] + legs[i, 4] * U[i, 1] + legs[i, 5] * U[i, 2])


@kernel
def boundary_constants_kernel(
    poses, A, U, l, c, branch, lower, upper, u_axes, u_half, s_axes, s_half,
    out_index, out_status, out_sb, out_wa, out_g, out_um, out_sm, out_jm,
):  # fmt: skip
    """I [m] and its status, sigma_b, |W_a|_F, g = |s . u|, the cone margins [rad] and the slider
    margins [m] at each pose (N, 6), the legs solved once; NaN where not evaluable."""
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
            s0, s1, s2, q = legs[i, 3], legs[i, 4], legs[i, 5], legs[i, 6]
            out_g[n, i] = abs(s0 * U[i, 0] + s1 * U[i, 1] + s2 * U[i, 2])
            out_jm[n, i] = min(q - lower[i], upper[i] - q)
            uc = s0 * u_axes[i, 0] + s1 * u_axes[i, 1] + s2 * u_axes[i, 2]
            sc = (
                (R[0] * s0 + R[3] * s1 + R[6] * s2) * s_axes[i, 0]
                + (R[1] * s0 + R[4] * s1 + R[7] * s2) * s_axes[i, 1]
                + (R[2] * s0 + R[5] * s1 + R[8] * s2) * s_axes[i, 2]
            )
            out_um[n, i] = u_half - _cone_angle(uc)
            out_sm[n, i] = s_half - _cone_angle(sc)
