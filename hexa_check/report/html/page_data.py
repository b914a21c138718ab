"""The data one trajectory page embeds (JSON), in display units: mm, deg, s; I in mm.

Computed from the validation result before reporting (:func:`with_page_data`, in the worker
that validated the file), so the page itself only reads it. Long trajectories are decimated by
:mod:`hexa_check.report.html.downsample`, so a page stays small however long the programme.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.report.html.downsample import display_indices, spatial_indices
from hexa_check.report.html.jsonable import numbers, packed
from hexa_check.report.html.map_data import map_style
from hexa_check.report.index_colours import index_stops
from hexa_check.report.map_display import INDEX_TOP_M
from hexa_check.results import TrajectoryResult
from hexa_check.robot.model import POSE_AXES

FloatArray = NDArray[np.float64]

DATA_VERSION = 1
SERIES_POINTS = 2400  #: display points per time series outside findings (min/max pairs)
PATH_POINTS = 1600  #: 3D path points drawn as a line (decimated), up to LINE_SAMPLES samples
LINE_SAMPLES = 8 * PATH_POINTS  #: longer programmes draw their path as dots, one per occupied cell
PATH_CELLS = 240  #: cells per axis of that dot grid (coarsened to at most DOT_POINTS dots)
DOT_POINTS = 5000
ESCAPE_POINTS = 800  #: points per escape plot
MAX_ESCAPE_PLOTS = 12  #: escapes drawn per page (the first findings)
MAP_RESOLUTION = 81  #: cells per map axis
MAP_AXES = ((0, 2), (3, 4))  #: the slices drawn: x-z and roll-pitch
MM, DEG = 1e3, 180.0 / math.pi


def time_digits(rate_hz: float) -> int:
    """Decimals that resolve one controller period [s]."""
    return max(3, math.ceil(math.log10(max(rate_hz, 1.0))) + 1)


def with_page_data(result: TrajectoryResult) -> TrajectoryResult:
    """``result`` holding its page's data (``html_data``; index slices, decimated traces), from
    its printable texts as the page shows them. An error result has no plots: returned as is."""
    from hexa_check.safe_text import clean_texts

    if result.status == "error" or result.html_data is not None:
        return result
    return replace(result, html_data=page_data(clean_texts(result)))


def page_data(result: TrajectoryResult) -> dict[str, Any]:
    """Everything the plots of ``result``'s page draw; plots without data are left out."""
    data: dict[str, Any] = {
        "version": DATA_VERSION,
        "units": {"time": "s", "length": "mm", "angle": "deg", "index": "mm"},
        "thresholds": {"stop": result.stop_threshold_m * MM, "release": result.release_threshold_m * MM},
        "colormap": [
            [round(v * MM, 4), c]
            for v, c in index_stops(result.stop_threshold_m, result.release_threshold_m, INDEX_TOP_M)
        ],
        "map_style": map_style(),
        "spans": [[f.start_s, f.end_s, f.cause, f.line] for f in result.findings],
    }
    samples, braking = result.sampled, result.braking
    if samples is not None and getattr(samples, "times", np.empty(0)).size:
        windows = [(f.start_sample, f.end_sample) for f in result.findings]
        digits = time_digits(result.rate_hz or 1000.0)
        data["index"] = _index_plot(samples, braking, windows, digits)
        data["index"]["trips"] = [  # where an online supervisor must trip by, for each braking finding
            [f.latest_safe_trip_s, f"latest safe trip {f.latest_safe_trip_s:.3f} s (line {f.line})"]
            for f in result.findings
            if f.cause == "braking" and f.latest_safe_trip_s is not None
        ]
        data["joints"] = _joint_plot(samples, windows, digits)
        data["path3d"] = _path_plot(samples, _path_rows(samples, windows, samples.poses[:, :3]), digits)
        data["maps"] = _maps(samples, windows, _slice_pose(result))
    data["escapes"] = _escapes(result)
    return data


def _time_plot(
    times: FloatArray, columns: list[tuple[dict[str, Any], FloatArray]], windows: list[tuple[int, int]], digits: int
) -> dict[str, Any]:
    """Series sharing one decimated time base: per bucket the extremes of every column [display units]."""
    values = np.column_stack([v for _, v in columns])
    rows = display_indices(values, SERIES_POINTS, windows)
    series = [{**style, "y": packed(v[rows], style.pop("digits"))} for style, v in columns]
    return {"t": packed(times[rows], digits), "series": series}


def _index_plot(samples: Any, braking: Any, windows: list[tuple[int, int]], digits: int) -> dict[str, Any]:
    t, index = samples.times, samples.index
    columns = [({"name": "I on the path", "color": "#1f5fa8", "width": 1.6, "digits": 3}, index * MM)]
    if braking is not None:
        stop: dict[str, Any] = {"name": "min I of a stop from here", "color": "#c0392b", "width": 1.2, "digits": 3}
        estimate = {**stop, "name": stop["name"] + " (estimate)", "width": 1.0, "dash": [4, 3]}
        columns.append((stop, np.where(braking.evaluated, braking.index_min, np.nan) * MM))
        columns.append((estimate, np.where(braking.evaluated, np.nan, braking.index_min) * MM))
    finite = np.isfinite(index)
    worst = int(np.nanargmin(index)) if finite.any() else None
    return {
        **_time_plot(t, columns, windows, digits),
        "ylabel": "I [mm]",
        "minimum": None if worst is None else [round(float(t[worst]), digits), round(float(index[worst]) * MM, 6)],
    }


def _joint_plot(samples: Any, windows: list[tuple[int, int]], digits: int) -> dict[str, Any]:
    colours = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b")
    prismatic = samples.robot.prismatic  # 6-UPS: the actuators are leg lengths
    scale = MM if prismatic else DEG
    columns = [
        ({"name": f"q{i + 1}", "color": colours[i], "width": 1.2, "digits": 2}, samples.joints[:, i] * scale)
        for i in range(samples.joints.shape[1])
    ]
    limits = np.asarray(samples.robot.joint_limits) * scale
    return {
        **_time_plot(samples.times, columns, windows, digits),
        "ylabel": f"{samples.robot.joint_name} [{'mm' if prismatic else 'deg'}]",
        "limits": [numbers(row, 2) for row in limits],
    }


def _path_rows(samples: Any, windows: list[tuple[int, int]], points: FloatArray) -> NDArray[np.intp]:
    """Samples to draw a path with: decimated in time (a line) or one per cell of ``points``
    (dots, in order of descending I so the lowest is drawn on top)."""
    n = samples.times.size
    if n <= LINE_SAMPLES:
        stride = np.linspace(0, n - 1, min(n, PATH_POINTS // 2)).astype(np.intp)
        return np.union1d(display_indices(samples.index, PATH_POINTS // 2, windows), stride)
    return spatial_indices(points, samples.index, PATH_CELLS, DOT_POINTS)


def _path_plot(samples: Any, rows: NDArray[np.intp], digits: int) -> dict[str, Any]:
    poses = samples.poses[rows]
    return {
        "mode": "line" if samples.times.size <= LINE_SAMPLES else "dots",
        "t": packed(samples.times[rows], digits),
        "x": packed(poses[:, 0] * MM, 2),
        "y": packed(poses[:, 1] * MM, 2),
        "z": packed(poses[:, 2] * MM, 2),
        "i": packed(samples.index[rows] * MM, 3),
    }


def _slice_pose(result: TrajectoryResult) -> tuple[FloatArray, str] | None:
    """For a page whose path never dips (braking findings only): the worst pose of its most critical
    stop, and the slice title's words for it; None: slice through the lowest I on the path."""
    from hexa_check.braking.worst_pose import stop_worst_pose

    samples, braking = result.sampled, result.braking
    braking_findings = [f for f in result.findings if f.cause == "braking" and f.stop_index_min_from_s is not None]
    if samples is None or braking is None or not braking_findings or any(f.cause == "index" for f in result.findings):
        return None
    critical = min(braking_findings, key=lambda f: math.inf if f.stop_index_min is None else f.stop_index_min)
    trip_s = float(critical.stop_index_min_from_s or 0.0)  # (braking findings above all have it)
    trip = int(np.clip(np.searchsorted(samples.times, trip_s), 0, samples.times.size - 1))
    begin = trip if braking.stop_start is None else int(braking.stop_start[trip])
    worst = stop_worst_pose(samples, tuple(braking.model.split("+")), begin)
    if worst is None:
        return None
    words = (
        f"the worst pose of the stop from t = {samples.times[trip]:.3f} s ({worst.model}, "
        f"{worst.into_s * 1e3:.0f} ms into it, I = {worst.index * MM:.2f} mm)"
    )
    return worst.pose, words


def _maps(
    samples: Any, windows: list[tuple[int, int]], through: tuple[FloatArray, str] | None = None
) -> list[dict[str, Any]]:
    """The two slices, through the lowest I on the path, or through ``through`` (pose, words)."""
    from hexa_check.report.html.map_data import map_json
    from hexa_check.report.map import slice_around

    index = samples.index
    worst = int(np.nanargmin(index)) if np.isfinite(index).any() else index.size // 2
    pose = samples.poses[worst] if through is None else through[0]
    where = f"the lowest I (t = {samples.times[worst]:.3f} s)" if through is None else through[1]
    maps = []
    for axes in MAP_AXES:
        path = samples.poses[_path_rows(samples, windows, samples.poses[:, list(axes)])]
        smap = slice_around(samples.robot, pose, path, axes, MAP_RESOLUTION)
        entry = map_json(smap, path)
        entry["path_mode"] = "line" if samples.times.size <= LINE_SAMPLES else "dots"
        entry["title"] = f"{POSE_AXES[axes[0]]}-{POSE_AXES[axes[1]]} slice through {where}"
        maps.append(entry)
    return maps


def _escapes(result: TrajectoryResult) -> list[dict[str, Any]]:
    """Each escape (EscapeResult) as the paper's Fig. 3: pose change from its start [mm, deg] and I [mm]."""
    out = []
    digits = time_digits(result.rate_hz or 1000.0)
    for n, way_out in enumerate(result.escapes[:MAX_ESCAPE_PLOTS]):
        escape: Any = way_out
        if escape is None or not escape.times.size or not escape.needed:
            continue
        times, poses = escape.times, escape.poses
        keep = np.unique(np.linspace(0, times.size - 1, min(times.size, ESCAPE_POINTS)).astype(int))
        delta = poses[keep] - poses[0]
        out.append(
            {
                "finding": n,
                "ok": bool(escape.ok),
                "message": str(escape.message),
                "start": numbers(np.concatenate([poses[0, :3] * MM, poses[0, 3:] * DEG]), 2),
                "t": packed(times[keep], digits),
                "position": [{"name": f"Δ{a}", "y": packed(delta[:, i] * MM, 3)} for i, a in enumerate(POSE_AXES[:3])],
                "orientation": [
                    {"name": f"Δ{a}", "y": packed(delta[:, 3 + i] * DEG, 3)} for i, a in enumerate(POSE_AXES[3:])
                ],
                "index": [{"name": "I", "y": packed(escape.index[keep] * MM, 3)}],
                "release": float(escape.release_threshold_m) * MM,
            }
        )
    return out
