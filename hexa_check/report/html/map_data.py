"""A singularity map as JSON for the pages' heatmap plot (display units: mm, deg; I in mm)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.report.html.jsonable import numbers, packed
from hexa_check.report.index_colours import (
    OUTSIDE_LIMITS_BLEND,
    OUTSIDE_LIMITS_RGB,
    RELEASE_CONTOUR,
    STOP_CONTOUR,
    UNREACHABLE_RGB,
)
from hexa_check.report.map import SliceMap, contour_segments
from hexa_check.report.map_display import axis_scale
from hexa_check.robot.model import POSE_AXES
from hexa_check.units import Units

FloatArray = NDArray[np.float64]


PAGE_UNITS = Units("mm", "deg")  #: the report pages' display units


def map_style() -> dict[str, Any]:
    """How hexa-check.js shades cells outside the limits and draws the contours (index_colours)."""
    return {
        "outside_blend": OUTSIDE_LIMITS_BLEND,
        "outside_rgb": list(OUTSIDE_LIMITS_RGB),
        "unreachable": list(UNREACHABLE_RGB),
        "contours": [STOP_CONTOUR, RELEASE_CONTOUR],
    }


def map_json(smap: SliceMap, path: FloatArray | None = None, units: Units = PAGE_UNITS) -> dict[str, Any]:
    """``smap`` as the heatmap plot reads it, axes in ``units``; ``path`` (M, 6) [m, rad] is
    drawn projected on the slice."""

    def display_factor(axis: int) -> tuple[float, str]:
        return axis_scale(axis, units)

    (ku, unit_u), (kv, unit_v) = display_factor(smap.axes[0]), display_factor(smap.axes[1])
    fixed = [
        [POSE_AXES[a], round(float(smap.fixed_pose[a] * display_factor(a)[0]), 3), display_factor(a)[1]]
        for a in range(6)
        if a not in smap.axes
    ]
    out: dict[str, Any] = {
        "axes": [POSE_AXES[smap.axes[0]], POSE_AXES[smap.axes[1]]],
        "units": [unit_u, unit_v],
        "u": [round(float(smap.u[0] * ku), 4), round(float(smap.u[-1] * ku), 4), int(smap.u.size)],
        "v": [round(float(smap.v[0] * kv), 4), round(float(smap.v[-1] * kv), 4), int(smap.v.size)],
        "index": packed(smap.index * 1e3, 2),  #: I [mm], row-major, row 0 = lowest v; null = unreachable
        "cells": "".join(map(str, smap.category.ravel().tolist())),  #: 0 inside, 1 outside joint limits, 2 unreachable
        "fixed": fixed,
        "centre": [
            round(float(smap.fixed_pose[smap.axes[0]] * ku), 3),
            round(float(smap.fixed_pose[smap.axes[1]] * kv), 3),
        ],
        "contours": [
            numbers(contour_segments(smap, level) * np.array([ku, kv, ku, kv]), 3)
            for level in (smap.stop_threshold_m, smap.release_threshold_m)
        ],
    }
    if path is not None:
        out["path"] = [packed(path[:, smap.axes[0]] * ku, 2), packed(path[:, smap.axes[1]] * kv, 2)]
    return out
