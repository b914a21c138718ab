"""The data one trajectory page embeds (JSON), in display units: mm, deg, s; I in mm.

Only reads the validation result. Long trajectories are decimated by
:mod:`hexa_check.report.html.downsample`, so a page stays small however long the programme.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.report.html.downsample import display_indices
from hexa_check.report.html.jsonable import numbers, packed
from hexa_check.report.index_colours import OUTSIDE_LIMITS_BLEND, UNREACHABLE_RGB, index_stops
from hexa_check.report.map_display import INDEX_TOP_M
from hexa_check.robot.model import POSE_AXES
from hexa_check.validation import TrajectoryResult

FloatArray = NDArray[np.float64]

DATA_VERSION = 1
SERIES_POINTS = 2400  #: display points per time series outside findings (min/max pairs)
PATH_POINTS = 1600  #: 3D path points outside findings
ESCAPE_POINTS = 800  #: points per escape plot
MAX_ESCAPE_PLOTS = 12  #: escapes drawn per page (the first findings)
MAP_RESOLUTION = 81  #: cells per map axis
MAP_AXES = ((0, 2), (3, 4))  #: the slices drawn: x-z and roll-pitch
MM, DEG = 1e3, 180.0 / math.pi


def time_digits(rate_hz: float) -> int:
    """Decimals that resolve one controller period [s]."""
    return max(3, math.ceil(math.log10(max(rate_hz, 1.0))) + 1)


def page_data(result: TrajectoryResult) -> dict[str, Any]:
    """Everything the plots of ``result``'s page draw; plots without data are left out."""
    data: dict[str, Any] = {
        "version": DATA_VERSION,
        "units": {"time": "s", "length": "mm", "angle": "deg", "index": "mm"},
        "thresholds": {"stop": result.stop_threshold_m * MM, "release": result.release_threshold_m * MM},
        "colormap": [[round(v * MM, 4), c] for v, c in index_stops(result.stop_threshold_m, result.release_threshold_m, INDEX_TOP_M)],
        "map_style": {"outside_blend": OUTSIDE_LIMITS_BLEND, "unreachable": list(UNREACHABLE_RGB)},
        "spans": [[f.start_s, f.end_s, f.cause, f.line] for f in result.findings],
    }
    samples, braking = result.sampled, result.braking
    if samples is not None and getattr(samples, "times", np.empty(0)).size:
        windows = [(f.start_sample, f.end_sample) for f in result.findings]
        digits = time_digits(result.rate_hz or 1000.0)
        data["index"] = _index_plot(samples, braking, windows, digits)
        data["joints"] = _joint_plot(samples, windows, digits)
        stride = np.linspace(0, samples.times.size - 1, min(samples.times.size, PATH_POINTS // 2)).astype(np.intp)
        path_rows = np.union1d(display_indices(samples.index, PATH_POINTS // 2, windows), stride)
        data["path3d"] = _path_plot(samples, path_rows, digits)
        data["maps"] = _maps(samples, path_rows)
    data["escapes"] = _escapes(result)
    return data


def _series(name: str, times: FloatArray, values: FloatArray, windows: list[tuple[int, int]], digits: int, scale: float, value_digits: int, **extra: Any) -> dict[str, Any]:
    rows = display_indices(values, SERIES_POINTS, windows)
    return {"name": name, "t": packed(times[rows], digits), "y": packed(values[rows] * scale, value_digits), **extra}


def _index_plot(samples: Any, braking: Any, windows: list[tuple[int, int]], digits: int) -> dict[str, Any]:
    t, index = samples.times, samples.index
    series = [_series("I on the path", t, index, windows, digits, MM, 3, color="#1f5fa8", width=1.6)]
    if braking is not None:
        followed = np.where(braking.evaluated, braking.index_min, np.nan)
        estimated = np.where(braking.evaluated, np.nan, braking.index_min)
        series.append(_series("min I of a stop from here", t, followed, windows, digits, MM, 3, color="#c0392b", width=1.2))
        series.append(
            _series("min I of a stop from here (estimate)", t, estimated, windows, digits, MM, 3, color="#c0392b", width=1.0, dash=[4, 3])
        )
    finite = np.isfinite(index)
    worst = int(np.nanargmin(index)) if finite.any() else None
    return {
        "series": series,
        "ylabel": "I [mm]",
        "minimum": None if worst is None else [round(float(t[worst]), digits), round(float(index[worst]) * MM, 3)],
    }


def _joint_plot(samples: Any, windows: list[tuple[int, int]], digits: int) -> dict[str, Any]:
    colours = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
    series = [
        _series(f"q{i + 1}", samples.times, samples.joints[:, i], windows, digits, DEG, 2, color=colours[i], width=1.2)
        for i in range(samples.joints.shape[1])
    ]
    limits = np.asarray(samples.robot.joint_limits) * DEG
    return {"series": series, "ylabel": "joint angle [deg]", "limits": [numbers(row, 2) for row in limits]}


def _path_plot(samples: Any, rows: NDArray[np.intp], digits: int) -> dict[str, Any]:
    poses = samples.poses[rows]
    return {
        "t": packed(samples.times[rows], digits),
        "x": packed(poses[:, 0] * MM, 2),
        "y": packed(poses[:, 1] * MM, 2),
        "z": packed(poses[:, 2] * MM, 2),
        "i": packed(samples.index[rows] * MM, 3),
    }


def _maps(samples: Any, rows: NDArray[np.intp]) -> list[dict[str, Any]]:
    from hexa_check.report.html.map_data import map_json
    from hexa_check.report.map import slice_around

    index = samples.index
    worst = int(np.nanargmin(index)) if np.isfinite(index).any() else index.size // 2
    pose = samples.poses[worst]
    path = samples.poses[rows]
    maps = []
    for axes in MAP_AXES:
        smap = slice_around(samples.robot, pose, path, axes, MAP_RESOLUTION)
        entry = map_json(smap, path)
        entry["title"] = f"{POSE_AXES[axes[0]]}-{POSE_AXES[axes[1]]} slice through the lowest I (t = {samples.times[worst]:.3f} s)"
        maps.append(entry)
    return maps


def _escapes(result: TrajectoryResult) -> list[dict[str, Any]]:
    out = []
    for n, way_out in enumerate(result.escapes[:MAX_ESCAPE_PLOTS]):
        if way_out is None or not getattr(way_out, "times", np.empty(0)).size:
            continue
        times, poses, index = way_out.times, way_out.poses, way_out.index  # type: ignore[attr-defined]
        keep = np.unique(np.append(np.linspace(0, times.size - 1, min(times.size, ESCAPE_POINTS)).astype(int), times.size - 1))
        delta = poses[keep] - poses[0]
        digits = time_digits(result.rate_hz or 1000.0)
        t = packed(times[keep], digits)
        out.append(
            {
                "finding": n,
                "ok": bool(way_out.ok),  # type: ignore[attr-defined]
                "message": str(way_out.message),  # type: ignore[attr-defined]
                "start": numbers(np.concatenate([poses[0, :3] * MM, poses[0, 3:] * DEG]), 2),
                "position": [{"name": f"Δ{a}", "t": t, "y": packed(delta[:, i] * MM, 3)} for i, a in enumerate(POSE_AXES[:3])],
                "orientation": [{"name": f"Δ{a}", "t": t, "y": packed(delta[:, 3 + i] * DEG, 3)} for i, a in enumerate(POSE_AXES[3:])],
                "index": [{"name": "I", "t": t, "y": packed(index[keep] * MM, 3)}],
                "release": float(way_out.release_threshold_m) * MM,  # type: ignore[attr-defined]
            }
        )
    return out
