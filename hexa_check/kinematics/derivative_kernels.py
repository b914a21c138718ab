"""Joint-angle derivatives dq/du and d2q/du2 along a path by central differences of the IK, compiled."""

from __future__ import annotations

import numpy as np

from hexa_check.kinematics.jit import kernel
from hexa_check.kinematics.leg_ik import leg, pose_finite, rotation_entries
from hexa_check.kinematics.status import STATUS_UNREACHABLE


@kernel
def joint_derivatives_kernel(poses_minus, poses_plus, poses, du, A, U, E1, E2, a, l, c, branch, out_first, out_second):
    """dq/du and d2q/du2 (N, 6) by central differences of the IK at u - du, u, u + du (du (N,)).

    Differences are taken on (cos q, sin q), which needs no atan2 and no angle wrapping:
    q' = c s' - s c' and q'' = c s'' - s c'' for a unit vector (c, s).
    """
    for n in range(poses.shape[0]):
        if not (pose_finite(poses[n]) and pose_finite(poses_minus[n]) and pose_finite(poses_plus[n])):
            out_first[n, :] = np.nan
            out_second[n, :] = np.nan
            continue
        Rm = rotation_entries(poses_minus[n, 3], poses_minus[n, 4], poses_minus[n, 5])
        R0 = rotation_entries(poses[n, 3], poses[n, 4], poses[n, 5])
        Rp = rotation_entries(poses_plus[n, 3], poses_plus[n, 4], poses_plus[n, 5])
        for i in range(6):
            stm, _, _, _, _, _, _, cm, sm = leg(i, poses_minus[n], Rm, A, E1, E2, a, l, c, branch)
            st0, _, _, _, _, _, _, c0, s0 = leg(i, poses[n], R0, A, E1, E2, a, l, c, branch)
            stp, _, _, _, _, _, _, cp, sp = leg(i, poses_plus[n], Rp, A, E1, E2, a, l, c, branch)
            if max(stm, st0, stp) == STATUS_UNREACHABLE:
                out_first[n, i] = np.nan
                out_second[n, i] = np.nan
                continue
            h = du[n]
            dc, ds = (cp - cm) / (2.0 * h), (sp - sm) / (2.0 * h)
            ddc, dds = (cp - 2.0 * c0 + cm) / (h * h), (sp - 2.0 * s0 + sm) / (h * h)
            out_first[n, i] = c0 * ds - s0 * dc
            out_second[n, i] = c0 * dds - s0 * ddc
