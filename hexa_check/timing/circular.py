"""Circular moves: an arc through the start, ``via`` and ``to`` positions, orientation by slerp.

The position runs on the circle through the three points, from the start through ``via`` to
``to`` (the shorter or the longer way round, whichever passes ``via``), at a constant rate of arc
angle in the path parameter s in [0, 1]; the orientation is the slerp from the start's to
``to``'s, in the same s (as a linear move). ``via``'s orientation is not used (as the auxiliary
point of an industrial controller's circular move). The path has a linear move's interface
(``length_m``: the arc length, ``angle_rad``: the slerp angle, ``poses``), so it is timed by
``time_linear_move``: jerk-limited on the arc length, within the joint limits.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from hexa_check.timing.path import LinearPath

FloatArray = NDArray[np.float64]

COINCIDENT_M = 1e-6  #: two of the three points closer than this [m] are one point
COLLINEAR_SIN = 1e-6  #: |u x v| / (|u| |v|) below this: the three points lie on a line


class Circle(NamedTuple):
    """The circle through three points: centre [m], radius [m], unit axes, arc angles [rad]."""

    centre: FloatArray  #: shape (3,) [m]
    radius_m: float
    e1: FloatArray  #: unit vector from the centre to the start, shape (3,)
    e2: FloatArray  #: normal x e1: the direction of travel at the start, shape (3,)
    via_angle_rad: float  #: arc angle from the start to ``via`` [rad], in (0, sweep)
    sweep_rad: float  #: arc angle from the start to ``to`` [rad], in (0, 2 pi)


def circle_through(start: FloatArray, via: FloatArray, end: FloatArray) -> Circle | str:
    """The circle from ``start`` through ``via`` to ``end`` (positions [m], shape (3,)), or why there is none.

    The reason names the fault: ``"coincident:start-via"`` (or ``start-end``, ``via-end``), ``"collinear"``.
    """
    p0, p1, p2 = (np.asarray(p, dtype=float) for p in (start, via, end))
    for name, a, b in (("start-via", p0, p1), ("start-end", p0, p2), ("via-end", p1, p2)):
        if np.linalg.norm(a - b) < COINCIDENT_M:
            return f"coincident:{name}"
    u, v = p1 - p0, p2 - p0
    w = np.cross(u, v)
    if np.linalg.norm(w) < COLLINEAR_SIN * np.linalg.norm(u) * np.linalg.norm(v):
        return "collinear"
    ww = float(w @ w)
    centre = p0 + (float(u @ u) * np.cross(v, w) + float(v @ v) * np.cross(w, u)) / (2.0 * ww)
    radius = float(np.linalg.norm(p0 - centre))
    e1 = (p0 - centre) / radius
    normal = w / np.sqrt(ww)
    e2 = np.cross(normal, e1)

    def angle(p: FloatArray) -> float:
        d = p - centre
        return float(np.arctan2(d @ e2, d @ e1) % (2.0 * np.pi))

    return Circle(centre, radius, e1, e2, angle(p1), angle(p2))


@dataclass(frozen=True)
class CircularPath(LinearPath):
    """Arc from ``start`` through ``via`` to ``end`` [m, rad] (positions), slerp of the orientation."""

    via: FloatArray  #: [x y z roll pitch yaw] [m, rad]; only the position is used

    @cached_property
    def circle(self) -> Circle:
        """The circle through the three positions (the loader has checked that one exists)."""
        circle = circle_through(self.start[:3], self.via[:3], self.end[:3])
        assert isinstance(circle, Circle), circle  # checked at load
        return circle

    @property
    def length_m(self) -> float:
        """Arc length [m]."""
        return self.circle.radius_m * self.circle.sweep_rad

    @property
    def via_s(self) -> float:
        """Path parameter s at which the arc passes ``via``."""
        return self.circle.via_angle_rad / self.circle.sweep_rad

    def poses(self, s: FloatArray) -> FloatArray:
        """Poses (M, 6) at path parameters s (M,): position on the arc, orientation by slerp."""
        s = np.ascontiguousarray(s, dtype=np.float64)
        out = super().poses(s)
        c = self.circle
        phi = (s * c.sweep_rad)[:, None]
        out[:, :3] = c.centre + c.radius_m * (np.cos(phi) * c.e1 + np.sin(phi) * c.e2)
        return out
