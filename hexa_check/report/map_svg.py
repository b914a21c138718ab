"""The singularity map as a standalone SVG: a PNG raster of I, vector contours, axes, legend."""

from __future__ import annotations

import base64
from html import escape

import numpy as np

from hexa_check.report.index_colours import (
    RELEASE_CONTOUR,
    STOP_CONTOUR,
    UNREACHABLE_RGB,
    index_rgb,
    index_stops,
    map_rgb,
)
from hexa_check.report.map import OUTSIDE_LIMITS, SliceMap, contour_segments
from hexa_check.report.map_display import INDEX_TOP_M, axis_label, axis_scale, fixed_text, nice_ticks
from hexa_check.report.png import encode_png
from hexa_check.units import Units

LEFT, TOP, PLOT_W, PLOT_H, BAR_X = 70, 44, 480, 400, 580  #: layout [px]
WIDTH, HEIGHT = 720, 510


def render_map_svg(smap: SliceMap, units: Units, title: str = "") -> str:
    """SVG text of ``smap``, axes in ``units`` (lengths and angles)."""
    stops = index_stops(smap.stop_threshold_m, smap.release_threshold_m, INDEX_TOP_M)
    image = _png_uri(map_rgb(smap.index, smap.category, stops)[::-1])  # row 0 at the top: largest v
    (u_k, _), (v_k, _) = axis_scale(smap.axes[0], units), axis_scale(smap.axes[1], units)
    u_lo, u_hi, v_lo, v_hi = smap.u[0], smap.u[-1], smap.v[0], smap.v[-1]

    def px(u: float) -> float:
        return LEFT + (u - u_lo) / (u_hi - u_lo) * PLOT_W

    def py(v: float) -> float:
        return TOP + PLOT_H - (v - v_lo) / (v_hi - v_lo) * PLOT_H

    heading = title or "I over " + "-".join(smap.axis_names)
    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" '
        'font-family="system-ui, sans-serif" font-size="12">',
        f'<rect width="{WIDTH}" height="{HEIGHT}" fill="#fff"/>',
        f'<text x="{LEFT}" y="18" font-size="14" font-weight="600">{escape(heading)}</text>',
        f'<text x="{LEFT}" y="34" fill="#555">{escape(fixed_text(smap, units))}</text>',
        f'<image x="{LEFT}" y="{TOP}" width="{PLOT_W}" height="{PLOT_H}" preserveAspectRatio="none" '
        f'style="image-rendering:pixelated" href="{image}"/>',
    ]
    for level, colour, width in (
        (smap.release_threshold_m, RELEASE_CONTOUR, 0.8),
        (smap.stop_threshold_m, STOP_CONTOUR, 1.3),
    ):
        segs = contour_segments(smap, level)
        if segs.size:
            d = "".join(f"M{px(a):.1f} {py(b):.1f}L{px(c):.1f} {py(e):.1f}" for a, b, c, e in segs)
            out.append(f'<path d="{d}" fill="none" stroke="{colour}" stroke-width="{width}" stroke-linecap="round"/>')
    fu, fv = smap.fixed_pose[smap.axes[0]], smap.fixed_pose[smap.axes[1]]
    if u_lo <= fu <= u_hi and v_lo <= fv <= v_hi:
        x, y = px(fu), py(fv)
        out.append(f'<path d="M{x - 6:.1f} {y:.1f}h12M{x:.1f} {y - 6:.1f}v12" stroke="#000" stroke-width="2"/>')
    out.append(f'<rect x="{LEFT}" y="{TOP}" width="{PLOT_W}" height="{PLOT_H}" fill="none" stroke="#333"/>')
    bottom = TOP + PLOT_H
    for t in nice_ticks(u_lo * u_k, u_hi * u_k):
        x = px(t / u_k)
        out.append(f'<path d="M{x:.1f} {bottom}v5" stroke="#333"/>')
        out.append(f'<text x="{x:.1f}" y="{bottom + 18}" text-anchor="middle">{t:g}</text>')
    for t in nice_ticks(v_lo * v_k, v_hi * v_k):
        y = py(t / v_k)
        out.append(f'<path d="M{LEFT - 5} {y:.1f}h5" stroke="#333"/>')
        out.append(f'<text x="{LEFT - 8}" y="{y + 4:.1f}" text-anchor="end">{t:g}</text>')
    middle = f'text-anchor="middle">{escape(axis_label(smap, 0, units))}</text>'
    out.append(f'<text x="{LEFT + PLOT_W / 2}" y="{bottom + 38}" {middle}')
    turned = f'transform="translate({LEFT - 48} {TOP + PLOT_H / 2}) rotate(-90)"'
    out.append(f'<text {turned} text-anchor="middle">{escape(axis_label(smap, 1, units))}</text>')
    out.extend(_legend(smap, stops))
    out.append("</svg>")
    return "\n".join(out) + "\n"


def _png_uri(rgb: np.ndarray) -> str:
    """A data: URI of an (H, W, 3) uint8 image."""
    return "data:image/png;base64," + base64.b64encode(encode_png(np.ascontiguousarray(rgb))).decode("ascii")


def _legend(smap: SliceMap, stops: list[tuple[float, str]]) -> list[str]:
    """Colour bar of I [mm] with the thresholds, the limit swatches and the contour lines."""
    top = stops[-1][0]
    height = PLOT_H * 0.7
    levels = np.linspace(top, 0.0, 200)[:, None]
    bar = _png_uri(np.repeat(index_rgb(levels, stops), 16, axis=1))
    out = [
        f'<text x="{BAR_X}" y="{TOP - 12}">I [mm]</text>',
        f'<image x="{BAR_X}" y="{TOP}" width="16" height="{height:.0f}" preserveAspectRatio="none" href="{bar}"/>',
    ]

    def by(value: float) -> float:
        return TOP + height * (1 - value / top)

    # the two thresholds sit close together: stop's label below its tick, release's above
    for value, label, shift in (
        (0.0, "0", 4),
        (top, f"{top * 1e3:g}", 4),
        (smap.stop_threshold_m, f"{smap.stop_threshold_m * 1e3:g} stop", 10),
        (smap.release_threshold_m, f"{smap.release_threshold_m * 1e3:g} release", -3),
    ):
        out.append(f'<path d="M{BAR_X + 16} {by(value):.1f}h5" stroke="#333"/>')
        out.append(f'<text x="{BAR_X + 24}" y="{by(value) + shift:.1f}">{label}</text>')
    outside = map_rgb(np.array([smap.release_threshold_m]), np.array([OUTSIDE_LIMITS], dtype=np.int8), stops)[0]
    y = TOP + height + 24
    for rgb, label in ((tuple(int(c) for c in outside), "outside joint limits"), (UNREACHABLE_RGB, "unreachable")):
        out.append(f'<rect x="{BAR_X}" y="{y:.0f}" width="16" height="12" fill="rgb{rgb}" stroke="#999"/>')
        out.append(f'<text x="{BAR_X + 22}" y="{y + 10:.0f}">{label}</text>')
        y += 20
    for colour, width, label in ((STOP_CONTOUR, 1.3, "I = stop"), (RELEASE_CONTOUR, 0.8, "I = release")):
        out.append(f'<path d="M{BAR_X} {y + 6:.0f}h16" stroke="{colour}" stroke-width="{width}"/>')
        out.append(f'<text x="{BAR_X + 22}" y="{y + 10:.0f}">{label}</text>')
        y += 20
    return out
