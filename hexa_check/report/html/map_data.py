"""A singularity map as JSON for the pages' heatmap plot (display units: mm, deg; I in mm)."""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.report.html.jsonable import numbers, packed
from hexa_check.report.map import ANGULAR, SliceMap, contour_segments
from hexa_check.robot.model import POSE_AXES

FloatArray = NDArray[np.float64]


def display_factor(axis: int) -> tuple[float, str]:
    """SI -> display unit of a pose axis on the pages: mm for lengths, deg for angles."""
    return (180.0 / np.pi, "deg") if ANGULAR[axis] else (1e3, "mm")


def map_json(smap: SliceMap, path: FloatArray | None = None) -> dict[str, Any]:
    """``smap`` as the heatmap plot reads it; ``path`` (M, 6) [m, rad] is drawn projected."""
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
        "centre": [round(float(smap.fixed_pose[smap.axes[0]] * ku), 3), round(float(smap.fixed_pose[smap.axes[1]] * kv), 3)],
        "contours": [
            numbers(contour_segments(smap, level) * np.array([ku, kv, ku, kv]), 3)
            for level in (smap.stop_threshold_m, smap.release_threshold_m)
        ],
    }
    if path is not None:
        out["path"] = [packed(path[:, smap.axes[0]] * ku, 2), packed(path[:, smap.axes[1]] * kv, 2)]
    return out
