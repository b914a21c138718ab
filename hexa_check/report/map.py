"""The singularity map: I over a slice of the workspace (two pose axes varied, four fixed).

Each grid cell is one pose; I and the limit state come from the vectorised kernels
(:func:`hexa_check.index.measure.index_with_status`, :func:`hexa_check.kinematics.inverse.leg_limits`).
Contours of I come from contourpy (marching squares) on the grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import InputError
from hexa_check.robot.model import POSE_AXES, Robot

FloatArray = NDArray[np.float64]

INSIDE = 0  #: reachable and inside every joint limit
OUTSIDE_LIMITS = 1  #: reachable, but an active or passive joint is outside its limits
UNREACHABLE = 2  #: a leg cannot close, or sits on a leg (inverse) singularity

ANGULAR = (False, False, False, True, True, True)  #: per pose axis: an angle [rad] (else a length [m])


@dataclass(frozen=True)
class SliceMap:
    """I on a grid over two pose axes, the other four fixed (SI)."""

    axes: tuple[int, int]  #: indices into POSE_AXES: (horizontal, vertical)
    fixed_pose: FloatArray  #: (6,) [m, rad]; the two map axes are overwritten per cell
    u: FloatArray  #: (nu,) values of the horizontal axis [m or rad]
    v: FloatArray  #: (nv,) values of the vertical axis [m or rad]
    index: FloatArray  #: (nv, nu) I [m]; NaN where unreachable
    category: NDArray[np.int8]  #: (nv, nu) INSIDE, OUTSIDE_LIMITS or UNREACHABLE
    stop_threshold_m: float
    release_threshold_m: float

    @property
    def axis_names(self) -> tuple[str, str]:
        """Names of the two map axes, e.g. ("x", "z")."""
        return POSE_AXES[self.axes[0]], POSE_AXES[self.axes[1]]

    def fraction(self, category: int) -> float:
        """Share of the grid cells in ``category``."""
        return float(np.mean(self.category == category))

    def singular_fraction(self) -> float:
        """Share of all the grid's cells that are inside the limits with I below the stop threshold."""
        with np.errstate(invalid="ignore"):
            return float(np.mean((self.category == INSIDE) & (self.index < self.stop_threshold_m)))


def parse_axes(text: str) -> tuple[int, int]:
    """``"x,z"`` -> (0, 2): two different pose axes."""
    names = [a.strip() for a in text.split(",") if a.strip()]
    if len(names) != 2 or any(n not in POSE_AXES for n in names) or names[0] == names[1]:
        raise InputError(f"--axes {text!r}: expected two different axes of {', '.join(POSE_AXES)}, e.g. 'x,z'")
    return POSE_AXES.index(names[0]), POSE_AXES.index(names[1])


def slice_map(
    robot: Robot,
    axes: tuple[int, int],
    fixed_pose: FloatArray,
    u_range: tuple[float, float],
    v_range: tuple[float, float],
    resolution: tuple[int, int] = (121, 121),
) -> SliceMap:
    """I over ``u_range`` x ``v_range`` (SI) of ``axes``, the other axes at ``fixed_pose``.

    ``resolution`` is the number of cells along (u, v).
    """
    from hexa_check.index.measure import index_with_status
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import leg_limits

    u = np.linspace(u_range[0], u_range[1], resolution[0])
    v = np.linspace(v_range[0], v_range[1], resolution[1])
    poses = np.tile(np.asarray(fixed_pose, dtype=float), (v.size * u.size, 1))
    grid_u, grid_v = np.meshgrid(u, v)  # rows: v, columns: u
    poses[:, axes[0]] = grid_u.ravel()
    poses[:, axes[1]] = grid_v.ravel()
    index, status = index_with_status(robot, poses)
    within = leg_limits(robot, poses).within_limits
    evaluable = (status == kernels.STATUS_OK) | (status == kernels.STATUS_TRANSLATIONAL)
    category = np.where(~evaluable, UNREACHABLE, np.where(within, INSIDE, OUTSIDE_LIMITS)).astype(np.int8)
    index = np.where(evaluable, index, np.nan)
    return SliceMap(
        axes=axes,
        fixed_pose=np.asarray(fixed_pose, dtype=float).copy(),
        u=u,
        v=v,
        index=index.reshape(v.size, u.size),
        category=category.reshape(v.size, u.size),
        stop_threshold_m=robot.stop_threshold_m,
        release_threshold_m=robot.release_threshold_m,
    )


def slice_around(
    robot: Robot, pose: FloatArray, path: FloatArray, axes: tuple[int, int], resolution: int = 81
) -> SliceMap:
    """A slice through ``pose`` wide enough for the projection of ``path`` (M, 6) plus a margin:
    40 mm (at least 200 mm in all) for lengths, 8 deg (at least 40 deg in all) for angles."""
    ranges = []
    for axis in axes:
        margin, least = (np.radians(8.0), np.radians(40.0)) if ANGULAR[axis] else (0.04, 0.2)
        values = path[:, axis][np.isfinite(path[:, axis])]
        lo = min(float(values.min()) if values.size else pose[axis], pose[axis]) - margin
        hi = max(float(values.max()) if values.size else pose[axis], pose[axis]) + margin
        if hi - lo < least:
            mid = 0.5 * (lo + hi)
            lo, hi = mid - least / 2, mid + least / 2
        ranges.append((lo, hi))
    return slice_map(robot, axes, pose, ranges[0], ranges[1], (resolution, resolution))


def contour_segments(smap: SliceMap, level_m: float) -> FloatArray:
    """Line segments (K, 4) [u0, v0, u1, v1] (SI) where I crosses ``level_m``.

    Drawn by contourpy (marching squares, the algorithm matplotlib uses too), so the SVG, HTML
    and PNG maps show the same lines. Cells with an unreachable (NaN) corner draw nothing.
    """
    import contourpy

    index = np.ma.masked_invalid(smap.index)
    generator = contourpy.contour_generator(
        smap.u, smap.v, index, line_type=contourpy.LineType.Separate, corner_mask=False
    )
    lines = [np.asarray(line, dtype=float) for line in generator.lines(level_m) if len(line) > 1]
    if not lines:
        return np.empty((0, 4))
    return np.concatenate([np.hstack([line[:-1], line[1:]]) for line in lines])
