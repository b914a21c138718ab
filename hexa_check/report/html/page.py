"""One trajectory's page: summary, findings with file:line, escapes and proposals, plots."""

from __future__ import annotations

from html import escape
from pathlib import Path

from hexa_check.findings import CAUSE_TEXT
from hexa_check.report.html.jsonable import script_json
from hexa_check.report.html.markup import badge, mm, seconds, shell
from hexa_check.report.html.page_data import MAX_ESCAPE_PLOTS, page_data
from hexa_check.robot.model import POSE_AXES
from hexa_check.validation import TrajectoryResult


def file_link(path: str, line: int | None = None) -> str:
    """``path:line`` as a link to the file (file:// URI; the line is shown, not linked)."""
    text = escape(path + (f":{line}" if line is not None else ""))
    try:
        uri = Path(path).resolve().as_uri()
    except ValueError:
        return f"<code>{text}</code>"
    return f'<a class="file" href="{escape(uri)}"><code>{text}</code></a>'


def render_page(result: TrajectoryResult) -> str:
    """The HTML of ``result``'s page (assets and data as the shell embeds them)."""
    title = result.name or Path(result.file).stem
    head = f'<nav><a href="index.html">&larr; all trajectories</a></nav>\n<h1>{badge(result.status)} {escape(title)}</h1>\n'
    if result.status == "error":
        body = head + f'<p class="file">{file_link(result.file, result.error_line)}</p>\n<p class="error">{escape(result.error or "")}</p>'
        return shell(f"hexa-check: {title}", body)
    data = page_data(result)
    parts = [head, _summary(result), _findings(result), _escapes(result), _plots(result, data)]
    return shell(f"hexa-check: {title}", "\n".join(parts), script_json(data))


def _summary(result: TrajectoryResult) -> str:
    rows = [
        ("file", file_link(result.file)),
        ("robot", escape(result.robot)),
        ("duration", f"{result.duration_s:.3f} s, {result.samples} samples at {result.rate_hz:g} Hz"),
        ("lowest I", f"{mm(result.index_min, 2)} mm" + (f" at t = {result.index_min_s:.3f} s" if result.index_min_s is not None else "")),
        ("thresholds", f"stop {mm(result.stop_threshold_m, 1)} mm, release {mm(result.release_threshold_m, 1)} mm"),
        ("stop model", escape(result.stop_model)),
        ("findings", str(len(result.findings))),
    ]
    if getattr(result, "kind", "validate") != "validate":
        rows.insert(0, ("run", escape(str(result.kind))))
    if result.proposal_file:
        rows.append(("proposal", f"{file_link(result.proposal_file)} (re-validated: {badge(result.proposal_status or 'error')})"))
    if result.seconds:
        rows.append(("wall time", ", ".join(f"{escape(k)} {v:.2f} s" for k, v in result.seconds.items())))
    items = "".join(f"<dt>{k}</dt><dd>{v}</dd>" for k, v in rows)
    return f'<section class="summary"><dl>{items}</dl></section>'


def _findings(result: TrajectoryResult) -> str:
    if not result.findings:
        return '<section><h2>Findings</h2><p class="ok">None: every sample is clear, and so is a stop started from it.</p></section>'
    head = (
        "<tr><th>#</th><th>where</th><th>cause</th><th>from [s]</th><th>to [s]</th><th>min I [mm]</th>"
        "<th>stop min I [mm]</th><th>latest safe trip [s]</th><th>stop [ms / mm]</th><th>what</th></tr>"
    )
    rows = []
    for n, f in enumerate(result.findings):
        stop = "-" if f.latest_safe_stop_time_s is None else f"{f.latest_safe_stop_time_s * 1e3:.0f} / {mm(f.latest_safe_stop_distance_m)}"
        rows.append(
            f'<tr data-t0="{f.start_s}" data-t1="{f.end_s}" id="finding-{n + 1}"><td>{n + 1}</td><td>{file_link(result.file, f.line)}</td>'
            f'<td><span class="cause" title="{escape(CAUSE_TEXT.get(f.cause, ""))}">{escape(f.cause)}</span></td>'
            f"<td>{seconds(f.start_s)}</td><td>{seconds(f.end_s)}</td><td>{mm(f.index_min, 2)}</td><td>{mm(f.stop_index_min, 2)}</td>"
            f"<td>{seconds(f.latest_safe_trip_s)}</td><td>{stop}</td><td>{escape(f.message)}</td></tr>"
        )
    return (
        '<section><h2>Findings</h2><p class="hint">Click a row to zoom the time plots to it.</p>'
        f'<div class="scroll"><table class="findings"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table></div></section>'
    )


def _escapes(result: TrajectoryResult) -> str:
    items = []
    for n, f in enumerate(result.findings):
        way_out = result.escapes[n] if n < len(result.escapes) else None
        proposal = result.proposals[n] if n < len(result.proposals) else None
        if way_out is None and proposal is None:
            continue
        lines = []
        if way_out is not None:
            moved = ", ".join(
                f"{axis} {value * (1e3 if i < 3 else 57.29577951308232):+.1f} {'mm' if i < 3 else 'deg'}"
                for i, (axis, value) in enumerate(zip(POSE_AXES, way_out.displacement))  # type: ignore[attr-defined]
            )
            verdict = "escape" if way_out.ok else '<span class="bad">no escape</span>'  # type: ignore[attr-defined]
            lines.append(
                f"{verdict} in {way_out.duration_s:.2f} s to I = {mm(way_out.final_index, 2)} mm: {moved}"  # type: ignore[attr-defined]
                f"<br><small>{escape(way_out.message)}</small>"  # type: ignore[attr-defined]
            )
        if proposal is not None:
            where = f" in {file_link(proposal.file)}" if getattr(proposal, "file", None) else ""  # type: ignore[attr-defined]
            lines.append(f"proposal ({escape(proposal.kind)}){where}: {escape(proposal.summary)}")  # type: ignore[attr-defined]
        items.append(f'<li><a href="#finding-{n + 1}">finding {n + 1}</a> ({escape(f.cause)}, line {f.line}): ' + "<br>".join(lines) + "</li>")
    if not items:
        return ""
    return f'<section><h2>Escapes and proposals</h2><ul class="escapes">{"".join(items)}</ul></section>'


def _figure(title: str, plot: str, caption: str, extra: str = "") -> str:
    return (
        f'<figure><h3>{escape(title)}</h3><div class="plot" data-hc-plot="{plot}"{extra}></div>'
        f"<figcaption>{caption}</figcaption></figure>"
    )


def _plots(result: TrajectoryResult, data: dict[str, object]) -> str:
    figures = []
    if "index" in data:
        figures.append(
            _figure(
                "Index along the path",
                "index",
                "I(t) on the programmed path, and from each sample the lowest I a stop started there reaches "
                "(solid: followed cycle by cycle; dashed: the screen's estimate). Lines: stop and release thresholds; "
                "shaded: the findings. Drag to zoom, double-click to reset.",
            )
        )
        figures.append(_figure("Joint angles", "joints", "Active joint angles q1..q6 against time; dashed lines: the joint limits."))
        figures.append(
            _figure("Path in 3D", "path3d", "Platform position coloured by I (same colours as the maps). Drag to rotate, wheel to zoom.")
        )
        maps = data.get("maps") or []
        figures.extend(
            _figure(
                str(m["title"]),  # type: ignore[index]
                "map",
                "I over two pose axes, the other four fixed at the pose of the lowest I (+); the path is projected on the slice "
                "(its other axes vary). Red: below the stop threshold; amber: below release; pale: outside the joint limits; grey: unreachable.",
                f' data-map="{k}"',
            )
            for k, m in enumerate(maps)  # type: ignore[arg-type]
        )
    escapes = data.get("escapes") or []
    for k, entry in enumerate(escapes):  # type: ignore[arg-type]
        n = entry["finding"]  # type: ignore[index]
        start = ", ".join(f"{a} {v}" for a, v in zip(POSE_AXES, entry["start"]))  # type: ignore[index]
        figures.append(
            '<figure class="escape"><h3>'
            f"Escape for finding {n + 1} (as the paper's Fig. 3)</h3>"
            + "".join(f'<div class="plot small" data-hc-plot="escape" data-escape="{k}" data-panel="{p}"></div>' for p in ("position", "orientation", "index"))
            + f"<figcaption>Pose components relative to the escape's start pose ({escape(start)} [mm, deg]) and I, against time from the start of the escape.</figcaption></figure>"
        )
    if len(result.escapes) > MAX_ESCAPE_PLOTS:
        figures.append(f'<p class="hint">Escapes of findings after the first {MAX_ESCAPE_PLOTS} are listed above, not drawn.</p>')
    if not figures:
        return ""
    return '<section class="plots"><h2>Plots</h2>' + "\n".join(figures) + "</section>"
