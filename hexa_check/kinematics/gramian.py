"""The Gramian of the rod wrenches and its Schur complement S = A - B C^-1 B^T (paper eqs. 10-17), compiled."""

from __future__ import annotations

from hexa_check.kinematics.jit import inline
from hexa_check.kinematics.leg_ik import leg, rotation_entries
from hexa_check.kinematics.status import STATUS_OK, STATUS_TRANSLATIONAL, STATUS_UNREACHABLE, TRANSLATIONAL_MARGIN


@inline
def schur(G):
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


@inline
def least_constrained_translation(G, Ci, w0, w1, w2):
    """v* = -C^-1 B^T omega* [m/s per unit twist]: the translation that goes with the rotation
    omega* (the eigenvector of S for lambda_min) in the least-constrained twist; G and C^-1 packed
    as in :func:`schur`."""
    bt0 = G[6] * w0 + G[9] * w1 + G[12] * w2
    bt1 = G[7] * w0 + G[10] * w1 + G[13] * w2
    bt2 = G[8] * w0 + G[11] * w1 + G[14] * w2
    v0 = -(Ci[0] * bt0 + Ci[1] * bt1 + Ci[2] * bt2)
    v1 = -(Ci[1] * bt0 + Ci[3] * bt1 + Ci[4] * bt2)
    v2 = -(Ci[2] * bt0 + Ci[4] * bt1 + Ci[5] * bt2)
    return v0, v1, v2


@inline
def accumulate(G, c0, c1, c2, s0, s1, s2):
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


@inline
def gramian(pose, A, E1, E2, a, l, c, branch, G, legs):
    """Solve the legs at one finite pose and accumulate the Gramian blocks G (21).

    legs (6, 8) receives C_i (3), s_i (3), cos q_i, sin q_i per leg. Returns the pose status
    (worst leg); with STATUS_TRANSLATIONAL when C is (nearly) singular, and then S, C^-1 as
    returned by :func:`schur`.
    """
    R = rotation_entries(pose[3], pose[4], pose[5])
    G[:] = 0.0
    status = STATUS_OK
    for i in range(6):
        st, c0, c1, c2, s0, s1, s2, cq, sq = leg(i, pose, R, A, E1, E2, a, l, c, branch)
        status = max(status, st)
        legs[i, 0], legs[i, 1], legs[i, 2] = c0, c1, c2
        legs[i, 3], legs[i, 4], legs[i, 5] = s0, s1, s2
        legs[i, 6], legs[i, 7] = cq, sq
        accumulate(G, c0, c1, c2, s0, s1, s2)
    ok, S, Ci = schur(G)
    if status != STATUS_UNREACHABLE and not ok:
        status = STATUS_TRANSLATIONAL
    return status, S, Ci
