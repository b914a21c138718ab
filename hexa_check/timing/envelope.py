"""How far the programmed pose can travel within each controller period: proven path lengths.

For period k, [t_k, t_k+1], an upper bound of the position path length [m] and of the rotation
path length (integral of |omega|) [rad], per kind of step:

- linear move (and each move of a blended chain): position on a line and slerp, so the lengths
  are |P_1 - P_0| and the slerp angle times the s-length, with the s-length
  int |ds/dt| dt <= |s(t_k+1) - s(t_k)| + 2 (t_k+1 - t_k) max(0, -min ds/dt), the minimum of
  ds/dt taken exactly over the Ruckig profile (a quadratic per constant-jerk phase); blended
  moves add up (velocities add; |omega| <= sum of each move's angle times its |ds/dt|);
- samples step: the executed cubic spline (its own end conditions and clock), whose second
  derivative is linear between knots, so over a period |f''| <= A (its largest value at the
  period's ends and the knots inside it) and sup |f'| over the period <=
  (|f'(t_k)| + |f'(t_k+1)| + A h) / 2; position length <= h |sup f'_xyz|, rotation length <=
  h (sup |roll'| + sup |pitch'| + sup |yaw'|) (|omega| <= the sum of the rates of
  Rz Ry Rx); outside its knots the pose is held;
- dwell: zero.
A period that crosses steps sums the parts. A path kind not listed gives no bound (fail closed).
With a tool the pieces give the TCP's path; the platform's position length adds the tool's lever
arm times the rotation length.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from hexa_check.timing.blend import BlendedPath
from hexa_check.timing.circular import CircularPath
from hexa_check.timing.path import HoldPath, LinearPath, SplinePath
from hexa_check.timing.profile import PathProfile

if TYPE_CHECKING:
    from hexa_check.timing.piece import Piece

FloatArray = NDArray[np.float64]


def backward_speed(profile: PathProfile) -> float:
    """max(0, -min ds/dt) over a profile [1/s], exact: ds/dt is a quadratic in each phase."""
    v, a = profile.start[1], profile.start[2]
    lowest = v
    for d, j in zip(profile.durations, profile.jerks, strict=False):
        ends = v + a * d + j * d * d / 2
        lowest = min(lowest, ends)
        if j != 0.0 and 0.0 < -a / j < d:
            tau = -a / j
            lowest = min(lowest, v + a * tau + j * tau * tau / 2)
        v, a = ends, a + j * d
    return max(0.0, -lowest)


def _s_length(profile: PathProfile, t0: FloatArray, t1: FloatArray) -> FloatArray:
    """Upper bound of int |ds/dt| over [t0, t1] (local times of the move) [1]."""
    t0c = np.clip(t0, 0.0, profile.duration_s)
    t1c = np.clip(t1, 0.0, profile.duration_s)
    s0 = np.where(t0 >= profile.duration_s, 1.0, profile.evaluate(t0c)[0])
    s1 = np.where(t1 >= profile.duration_s, 1.0, profile.evaluate(t1c)[0])
    return np.asarray(np.abs(s1 - s0) + 2.0 * backward_speed(profile) * (t1c - t0c))


def period_lengths(
    pieces: tuple[Piece, ...], times: FloatArray, tool: FloatArray | None = None
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Position [m] and rotation [rad] path-length bounds per period (N-1,), inf where unknown, and
    whether both grow with one scalar (the period lies in one linear move or dwell).

    With a ``tool`` (the TCP in the platform frame [m, rad], (6,)) the pieces give the TCP's path
    and the lengths are the platform's: it turns as the TCP does, and its origin sits the tool's
    lever arm r away, so its speed is at most |v_TCP| + |omega| |r|: position length + |r| x
    rotation length (both still grow with the one scalar where the TCP's do)."""
    n = times.size - 1
    length_x, length_rot = np.zeros(max(n, 0)), np.zeros(max(n, 0))
    parts = np.zeros(max(n, 0), dtype=np.int64)
    straight = np.ones(max(n, 0), dtype=np.bool_)
    if n <= 0:
        return length_x, length_rot, straight
    for piece in pieces:
        start, end = piece.start_s, piece.start_s + piece.duration_s
        lo = max(int(np.searchsorted(times, start, side="right")) - 1, 0)
        hi = min(int(np.searchsorted(times, end, side="left")), n)
        if hi <= lo:
            continue
        k = np.arange(lo, hi)
        t0 = np.maximum(times[k], start) - start
        t1 = np.minimum(times[k + 1], end) - start
        keep = t1 > t0
        k, t0, t1 = k[keep], t0[keep], t1[keep]
        dx, dr = _piece_lengths(piece, t0, t1)
        length_x[k] += dx
        length_rot[k] += dr
        parts[k] += 1
        if not (isinstance(piece.path, HoldPath) or (isinstance(piece.path, LinearPath) and piece.profile is not None)):
            straight[k] = False
        if isinstance(piece.path, CircularPath):  # an arc: its length bound holds, but it is not a line
            straight[k] = False
    if tool is not None:
        length_x = length_x + float(np.linalg.norm(tool[:3])) * length_rot
    return length_x, length_rot, straight & (parts <= 1)


def _piece_lengths(piece: Piece, t0: FloatArray, t1: FloatArray) -> tuple[FloatArray, FloatArray]:
    path = piece.path
    if isinstance(path, HoldPath):
        return np.zeros(t0.size), np.zeros(t0.size)
    if isinstance(path, LinearPath) and piece.profile is not None:
        ls = _s_length(piece.profile, t0, t1)
        return path.length_m * ls, path.angle_rad * ls
    if isinstance(path, BlendedPath):
        dx, dr = np.zeros(t0.size), np.zeros(t0.size)
        c0, c1 = t0 + path.offset_s, t1 + path.offset_s
        for move in path.moves:
            m_end = move.start_s + move.profile.duration_s
            if m_end <= c0.min() or move.start_s >= c1.max():
                continue
            ls = _s_length(move.profile, c0 - move.start_s, c1 - move.start_s)
            dx += move.path.length_m * ls
            dr += move.path.angle_rad * ls
        return dx, dr
    if isinstance(path, SplinePath):
        return _spline_lengths(path, t0, t1)
    return np.full(t0.size, np.inf), np.full(t0.size, np.inf)


def _spline_lengths(path: SplinePath, t0: FloatArray, t1: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The executed spline's own lengths (``path.spline``: its end conditions, on its clock with
    ``offset_s``; held, so still, outside its knots): f'' is linear between knots, so over a
    period |f''| is at most its largest value at the period's ends and the knots inside it, and
    sup |f'| <= (|f'(c0)| + |f'(c1)| + A (c1 - c0)) / 2 (f' is A-Lipschitz)."""
    spline = path.spline
    first, second = spline.derivative(1), spline.derivative(2)
    knots = path.times
    c0 = np.clip(t0 + path.offset_s, knots[0], knots[-1])
    c1 = np.clip(t1 + path.offset_s, knots[0], knots[-1])
    curvature = np.maximum(np.abs(second(c0)), np.abs(second(c1)))  # (P, 6)
    at_knots = np.abs(second(knots))  # (M, 6)
    inside_from = np.searchsorted(knots, c0, side="right")
    inside_to = np.searchsorted(knots, c1, side="left")
    for j in np.flatnonzero(inside_to > inside_from):  # periods with knots inside: few
        curvature[j] = np.maximum(curvature[j], at_knots[inside_from[j] : inside_to[j]].max(axis=0))
    h = c1 - c0
    sup = (np.abs(first(c0)) + np.abs(first(c1)) + curvature * h[:, None]) / 2.0
    position = h * np.sqrt((sup[:, :3] ** 2).sum(axis=1))
    rotation = h * sup[:, 3:].sum(axis=1)
    return np.asarray(position), np.asarray(rotation)
