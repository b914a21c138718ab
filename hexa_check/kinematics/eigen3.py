"""Eigenvalues and eigenvectors of a symmetric 3x3 matrix in closed form, compiled (inlined helpers).

The index's three lambda are the finite roots of det(M - lambda D) = 0 (paper eq. 15), i.e. the
eigenvalues of the Schur complement S (packed as in :func:`hexa_check.kinematics.gramian.schur`).
"""

from __future__ import annotations

import math

from hexa_check.kinematics.jit import inline

DOUBLE_ROOT_BAND = 1e-3  #: closed-form parameter r within this of 1: two smallest lambda nearly equal


@inline
def eigenvector(S, lam):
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


@inline
def eigenvalues(S):
    """Ascending eigenvalues of the symmetric 3x3 S (packed as in schur), trigonometric closed form."""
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
    v0, v1, v2 = eigenvector(S, big)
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
