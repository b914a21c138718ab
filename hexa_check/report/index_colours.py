"""One colour scale for the index I, shared by every picture (HTML canvas, SVG, PNG).

Red below the stop threshold (darker towards I = 0), light amber between the stop and the release
threshold, blue above (darker = more margin). Edges at the thresholds are hard, so the
singular region reads as a region, not a gradient.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

UNREACHABLE_RGB = (77, 77, 77)  #: dark grey: some leg cannot close (or a leg singularity)
OUTSIDE_LIMITS_RGB = (214, 214, 214)  #: reachable but outside a joint limit: the colour mixed with this grey
OUTSIDE_LIMITS_BLEND = 0.75  #: share of that grey
STOP_CONTOUR = "#111111"  #: the line I = stop threshold
RELEASE_CONTOUR = "#6b6b6b"  #: the line I = release threshold (thinner)


def index_stops(stop_m: float, release_m: float, top_m: float) -> list[tuple[float, str]]:
    """Colour stops (I [m], "#rrggbb"), non-decreasing in I; a repeated I is a hard edge."""
    top = max(top_m, release_m * 1.5)
    return [  # red and amber differ in hue and lightness at the stop edge (was salmon against orange)
        (0.0, "#67000d"),
        (stop_m, "#e31a1c"),
        (stop_m, "#fec44f"),
        (release_m, "#fee391"),
        (release_m, "#c6dbef"),
        (top, "#08306b"),
    ]


def _rgb(hex_colour: str) -> tuple[int, int, int]:
    return int(hex_colour[1:3], 16), int(hex_colour[3:5], 16), int(hex_colour[5:7], 16)


def index_rgb(index_m: FloatArray, stops: list[tuple[float, str]]) -> NDArray[np.uint8]:
    """RGB (..., 3) of I values [m] on ``stops``; NaN gives UNREACHABLE_RGB."""
    values = np.asarray(index_m, dtype=float)
    at = np.array([s[0] for s in stops])
    colours = np.array([_rgb(s[1]) for s in stops], dtype=float)
    flat = values.ravel()
    clipped = np.clip(np.nan_to_num(flat, nan=0.0), at[0], at[-1])
    upper = np.clip(np.searchsorted(at, clipped, side="right"), 1, len(at) - 1)
    lower = upper - 1
    span = at[upper] - at[lower]
    weight = np.where(span > 0, (clipped - at[lower]) / np.where(span > 0, span, 1.0), 0.0)
    rgb = colours[lower] + (colours[upper] - colours[lower]) * weight[:, None]
    rgb[~np.isfinite(flat)] = UNREACHABLE_RGB
    return np.round(rgb).astype(np.uint8).reshape((*values.shape, 3))


def map_rgb(index_m: FloatArray, category: NDArray[np.int8], stops: list[tuple[float, str]]) -> NDArray[np.uint8]:
    """RGB of a map grid: I colours, greyed outside the joint limits, dark grey where unreachable."""
    from hexa_check.report.map import OUTSIDE_LIMITS, UNREACHABLE

    rgb = index_rgb(index_m, stops).astype(float)
    outside = category == OUTSIDE_LIMITS
    rgb[outside] = rgb[outside] * (1 - OUTSIDE_LIMITS_BLEND) + np.array(OUTSIDE_LIMITS_RGB) * OUTSIDE_LIMITS_BLEND
    rgb[category == UNREACHABLE] = UNREACHABLE_RGB
    return np.round(rgb).astype(np.uint8)
