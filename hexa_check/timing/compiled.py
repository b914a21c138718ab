"""Compiled loops of the timing layer: constant-jerk motion and linear-move poses at many times.

Same maths as the numpy forms they replace (``constant_jerk.evaluate``, ``LinearPath.poses``),
compiled with numba so that a programme of a thousand short moves does not pay numpy's
per-call cost a dozen times per move. Tests compare them with plain numpy references.
"""

from __future__ import annotations

import math

from numba import njit


@njit(cache=True, error_model="numpy", nogil=True)
def constant_jerk_kernel(times, starts, state, jerks, out_p, out_v, out_a):
    """Position, velocity and acceleration at ``times`` (M,) [s] of a piecewise constant-jerk motion.

    Phase k starts at ``starts[k]`` [s] in state ``state[k]`` = (p, v, a) with jerk ``jerks[k]``;
    ``starts`` has one entry more than ``jerks``: after the last phase the motion goes on with
    zero jerk and zero acceleration from ``state[-1]``.
    """
    phases = jerks.size
    for m in range(times.size):
        t = times[m]
        k = 0
        while k < phases and starts[k + 1] <= t:  # the last start <= t (searchsorted "right" - 1)
            k += 1
        tau = t - starts[k]
        p, v = state[k, 0], state[k, 1]
        a = state[k, 2] if k < phases else 0.0
        j = jerks[k] if k < phases else 0.0
        out_p[m] = p + v * tau + a * tau * tau / 2 + j * tau**3 / 6
        out_v[m] = v + a * tau + j * tau * tau / 2
        out_a[m] = a + j * tau


@njit(cache=True, error_model="numpy", nogil=True)
def linear_poses_kernel(s, start, end, R0, rotvec, out):
    """Poses (M, 6) [m, rad] of a linear move at path parameters ``s`` (M,).

    Position on the straight line from ``start`` to ``end``; orientation R0 exp(s [rotvec])
    (``rotvec`` in the start's body frame) as roll-pitch-yaw with R = Rz Ry Rx, each angle
    within pi of the start's.
    """
    angle = math.sqrt(rotvec[0] ** 2 + rotvec[1] ** 2 + rotvec[2] ** 2)
    k0, k1, k2 = (rotvec[0] / angle, rotvec[1] / angle, rotvec[2] / angle) if angle > 0 else (0.0, 0.0, 0.0)
    two_pi = 2.0 * math.pi
    for m in range(s.size):
        u = s[m]
        for i in range(3):
            out[m, i] = start[i] + u * (end[i] - start[i])
        if angle == 0.0:  # pure translation: the orientation stays
            for i in range(3, 6):
                out[m, i] = start[i]
            continue
        # Rodrigues: E = I + sin(t) K + (1 - cos(t)) K^2, t = u angle
        t = u * angle
        sn, cs = math.sin(t), 1.0 - math.cos(t)
        e00, e01, e02 = 1.0 - cs * (k1 * k1 + k2 * k2), -sn * k2 + cs * k0 * k1, sn * k1 + cs * k0 * k2
        e10, e11, e12 = sn * k2 + cs * k0 * k1, 1.0 - cs * (k0 * k0 + k2 * k2), -sn * k0 + cs * k1 * k2
        e20, e21, e22 = -sn * k1 + cs * k0 * k2, sn * k0 + cs * k1 * k2, 1.0 - cs * (k0 * k0 + k1 * k1)
        r00 = R0[0, 0] * e00 + R0[0, 1] * e10 + R0[0, 2] * e20
        r10 = R0[1, 0] * e00 + R0[1, 1] * e10 + R0[1, 2] * e20
        r11 = R0[1, 0] * e01 + R0[1, 1] * e11 + R0[1, 2] * e21
        r12 = R0[1, 0] * e02 + R0[1, 1] * e12 + R0[1, 2] * e22
        r20 = R0[2, 0] * e00 + R0[2, 1] * e10 + R0[2, 2] * e20
        r21 = R0[2, 0] * e01 + R0[2, 1] * e11 + R0[2, 2] * e21
        r22 = R0[2, 0] * e02 + R0[2, 1] * e12 + R0[2, 2] * e22
        pitch = math.asin(min(1.0, max(-1.0, -r20)))
        if math.hypot(r00, r10) < 1e-12:  # gimbal lock: only roll -+ yaw is defined; yaw = 0
            roll, yaw = math.atan2(-r12, r11), 0.0
        else:
            roll, yaw = math.atan2(r21, r22), math.atan2(r10, r00)
        out[m, 3] = start[3] + (roll - start[3] + math.pi) % two_pi - math.pi
        out[m, 4] = start[4] + (pitch - start[4] + math.pi) % two_pi - math.pi
        out[m, 5] = start[5] + (yaw - start[5] + math.pi) % two_pi - math.pi
