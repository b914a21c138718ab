"""The singularity map as a PNG, drawn by matplotlib (imported here only: it is slow to import)."""

from __future__ import annotations

import io

import numpy as np

from hexa_check.report.index_colours import RELEASE_CONTOUR, STOP_CONTOUR, index_stops, map_rgb
from hexa_check.report.map import OUTSIDE_LIMITS, SliceMap, contour_segments
from hexa_check.report.map_display import INDEX_TOP_M, axis_label, axis_scale, fixed_text
from hexa_check.units import Units


def render_map_png(smap: SliceMap, units: Units, title: str = "") -> bytes:
    """PNG bytes of ``smap`` (same colours as the SVG and HTML maps), axes in ``units``."""
    import matplotlib

    matplotlib.use("Agg", force=True)
    from matplotlib.cm import ScalarMappable
    from matplotlib.collections import LineCollection
    from matplotlib.colors import ListedColormap, Normalize
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch

    stops = index_stops(smap.stop_threshold_m, smap.release_threshold_m, INDEX_TOP_M)
    (u_k, _), (v_k, _) = axis_scale(smap.axes[0], units), axis_scale(smap.axes[1], units)
    extent = (smap.u[0] * u_k, smap.u[-1] * u_k, smap.v[0] * v_k, smap.v[-1] * v_k)
    figure = Figure(figsize=(7.2, 5.2), dpi=100)
    axes = figure.add_subplot()
    axes.imshow(
        map_rgb(smap.index, smap.category, stops), origin="lower", extent=extent, aspect="auto", interpolation="nearest"
    )
    for level, colour, width in (
        (smap.release_threshold_m, RELEASE_CONTOUR, 0.8),
        (smap.stop_threshold_m, STOP_CONTOUR, 1.3),
    ):
        segments = contour_segments(smap, level) * np.array([u_k, v_k, u_k, v_k])
        if segments.size:  # the same lines as the SVG and HTML maps
            axes.add_collection(LineCollection(segments.reshape(-1, 2, 2), colors=colour, linewidths=width))
    fu, fv = smap.fixed_pose[smap.axes[0]] * u_k, smap.fixed_pose[smap.axes[1]] * v_k
    if extent[0] <= fu <= extent[1] and extent[2] <= fv <= extent[3]:
        axes.plot([fu], [fv], marker="+", color="black", markersize=12, mew=2)
    axes.set_xlabel(axis_label(smap, 0, units))
    axes.set_ylabel(axis_label(smap, 1, units))
    axes.set_title((title or "I over " + "-".join(smap.axis_names)) + "\n" + fixed_text(smap, units), fontsize=10)
    top = stops[-1][0]
    bar = np.linspace(0.0, top, 256)
    colours = ListedColormap(map_rgb(bar, np.zeros(bar.size, dtype=np.int8), stops) / 255.0)
    scale = ScalarMappable(norm=Normalize(0.0, top * 1e3), cmap=colours)
    colour_bar = figure.colorbar(scale, ax=axes, label="I [mm]")
    colour_bar.set_ticks([0, smap.stop_threshold_m * 1e3, smap.release_threshold_m * 1e3, top * 1e3])
    outside = map_rgb(np.array([smap.release_threshold_m]), np.array([OUTSIDE_LIMITS], dtype=np.int8), stops)[0] / 255.0
    axes.legend(
        handles=[Patch(color=outside, label="outside joint limits"), Patch(color=(0.3, 0.3, 0.3), label="unreachable")],
        loc="upper right",
        fontsize=8,
        framealpha=0.9,
    )
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png")
    return buffer.getvalue()
