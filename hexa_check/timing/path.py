"""Geometry of the programmed moves: pose as a function of one path parameter u.

- linear: position on the straight line, orientation by slerp, u = s in [0, 1];
- samples: a cubic spline through explicit timed poses (rpy unwrapped), clamped to rest at
  its ends, u = time [s];
- hold (dwell): one pose.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.rotation import rotvec_of, rpy_to_matrix

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LinearPath:
    """Straight line in position, slerp in orientation, from ``start`` to ``end`` [m, rad]."""

    start: FloatArray
    end: FloatArray

    @property
    def length_m(self) -> float:
        """Length of the position path [m]."""
        return float(np.linalg.norm(self.end[:3] - self.start[:3]))

    @cached_property
    def rotvec(self) -> FloatArray:
        """Rotation vector of R_start^T R_end (body frame) [rad]."""
        return rotvec_of(rpy_to_matrix(self.start[3:]).T @ rpy_to_matrix(self.end[3:]))

    @property
    def angle_rad(self) -> float:
        """Slerp angle [rad]."""
        return float(np.linalg.norm(self.rotvec))

    def poses(self, s: FloatArray) -> FloatArray:
        """Poses (M, 6) at path parameters s (M,) (extrapolates outside [0, 1])."""
        from hexa_check.timing.compiled import linear_poses_kernel

        s = np.ascontiguousarray(s, dtype=np.float64)
        out = np.empty((s.size, 6))
        linear_poses_kernel(s, self.start, self.end, self._start_matrix, self.rotvec, out)
        return out

    @cached_property
    def _start_matrix(self) -> FloatArray:
        """R at the start (3, 3)."""
        return rpy_to_matrix(self.start[3:])


@dataclass(frozen=True)
class SplinePath:
    """Cubic spline through timed poses; u is the time from the step's start [s].

    Consecutive ``samples`` steps share one spline (their knots on one clock, ``offset_s`` the
    clock time of this step's u = 0). ``bc`` "clamped" (trajectories): the robot is at rest
    before the first knot and after the last (a dwell, a linear move or the programme's end is
    rest), so the spline starts and ends with zero velocity and a sample that moves away from
    rest at speed shows as acceleration; before the first knot and after the last the pose is
    held. "not-a-knot" (replayed logs, which may start and end under way).
    """

    times: FloatArray  #: (M,) knot times on the spline's clock [s]
    poses_at_knots: FloatArray  #: (M, 6) [m, rad], angles unwrapped
    offset_s: float = 0.0  #: spline-clock time of u = 0 [s]
    bc: str = "clamped"  #: "clamped" (zero velocity at both ends) or "not-a-knot"

    @cached_property
    def spline(self) -> Any:
        """The scipy ``CubicSpline`` (a PPoly: ``.x`` knots, ``.c`` shape (4, M - 1, 6))."""
        from scipy.interpolate import CubicSpline

        if self.bc == "clamped":
            return CubicSpline(self.times, self.poses_at_knots, axis=0, bc_type="clamped")
        if self.times.size < 3:
            return CubicSpline(self.times, self.poses_at_knots, axis=0, bc_type="natural")
        return CubicSpline(self.times, self.poses_at_knots, axis=0)

    def poses(self, t: FloatArray) -> FloatArray:
        """Poses (K, 6) at times t (K,) [s] from the step's start (held outside the knots)."""
        clock = np.clip(np.asarray(t, dtype=float) + self.offset_s, self.times[0], self.times[-1])
        return np.asarray(self.spline(clock))

    @classmethod
    def through(cls, times: FloatArray, poses: FloatArray, offset_s: float = 0.0, bc: str = "clamped") -> SplinePath:
        """A spline through ``poses`` (M, 6) at ``times`` (M,), unwrapping the angles."""
        unwrapped = poses.copy()
        unwrapped[:, 3:] = np.unwrap(poses[:, 3:], axis=0)
        return cls(np.asarray(times, dtype=float), unwrapped, offset_s, bc)


@dataclass(frozen=True)
class HoldPath:
    """One pose held (dwell)."""

    pose: FloatArray

    def poses(self, u: FloatArray) -> FloatArray:
        """The held pose repeated, (M, 6)."""
        return np.repeat(self.pose[None, :], np.size(u), axis=0)
