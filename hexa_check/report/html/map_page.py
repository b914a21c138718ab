"""A standalone HTML page of one singularity map (``hexa-check map -o map.html``): assets inline."""

from __future__ import annotations

from html import escape

from hexa_check.report.html.assets import inline_assets
from hexa_check.report.html.jsonable import script_json
from hexa_check.report.html.map_data import map_json, map_style
from hexa_check.report.html.markup import shell
from hexa_check.report.index_colours import index_stops
from hexa_check.report.map import SliceMap
from hexa_check.report.map_display import INDEX_TOP_M, fixed_text
from hexa_check.units import Units


def render_map_page(smap: SliceMap, units: Units, title: str, robot: str = "") -> str:
    """One self-contained HTML file: the map of ``smap`` with hover readout, axes in ``units``."""
    entry = map_json(smap, None, units)
    data = {
        "version": 1,
        "thresholds": {"stop": smap.stop_threshold_m * 1e3, "release": smap.release_threshold_m * 1e3},
        "colormap": [
            [round(v * 1e3, 4), c] for v, c in index_stops(smap.stop_threshold_m, smap.release_threshold_m, INDEX_TOP_M)
        ],
        "map_style": map_style(),
        "maps": [entry],
    }
    body = (
        f"<h1>{escape(title)}</h1>\n"
        f'<p class="hint">robot {escape(robot)}; {escape(fixed_text(smap, units))}; '
        f"{smap.u.size} x {smap.v.size} poses. Red: I below the stop threshold; amber: below release; "
        "light grey: outside the joint limits; dark grey: unreachable. Hover for I.</p>\n"
        '<figure class="wide"><div class="plot" data-hc-plot="map" data-map="0"></div></figure>'
    )
    return shell(title, body, script_json(data), inline_assets=inline_assets())
