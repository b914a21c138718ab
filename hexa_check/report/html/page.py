"""One trajectory's page: summary, findings with file:line, escapes and proposals, plots."""

from __future__ import annotations

import math
from html import escape
from pathlib import Path
from typing import Any

from hexa_check.report.html.jsonable import script_json
from hexa_check.report.html.markup import badge, display_path, lengths_in_mm, mm, relative_href, seconds, shell
from hexa_check.report.html.page_data import MAX_ESCAPE_PLOTS, page_data
from hexa_check.report.terminal import certified_text
from hexa_check.results import CAUSE_TEXT, TrajectoryResult
from hexa_check.robot.model import POSE_AXES

FINDING_COLUMNS = (
    "#", "where", "cause", "from<br>[s]", "to<br>[s]", "min I<br>[mm]", "stop min I<br>[mm]",
    "latest safe<br>trip [s]", "stop<br>[ms / mm]", "what",
)  # fmt: skip
MAP_CAPTION = (
    "I over two pose axes, the other four fixed at the pose the title names (+): the lowest I on the path, or for "
    "braking findings the worst pose of the most critical stop; the path is projected on the "
    "slice (its other axes vary). Red: below the stop threshold; amber: below release; light grey: outside the "
    "joint limits; dark grey: unreachable."
)
INDEX_CAPTION = (
    "I(t) on the programmed path, and from each sample the lowest I a stop started there reaches (solid: followed "
    "cycle by cycle; dashed: the screen's estimate). Lines: stop and release thresholds; shaded: the findings; "
    "dotted vertical: the latest safe trip of each braking finding. "
    "Drag to zoom, double-click to reset."
)


def file_link(path: str, line: int | None = None, page_dir: str | Path | None = None) -> str:
    """``path:line`` as a link relative to the page's folder ``page_dir`` (the line is shown, not
    linked); plain text without ``page_dir``. The text is the path relative to the current folder."""
    text = escape(display_path(path, page_dir) + (f":{line}" if line is not None else ""))
    href = relative_href(path, page_dir)
    if href is None:
        return f"<code>{text}</code>"
    return f'<a class="file" href="{escape(href)}"><code>{text}</code></a>'


def render_page(result: TrajectoryResult, page_dir: str | Path | None = None) -> str:
    """The HTML of ``result``'s page (assets and data as the shell embeds them); links to the
    trajectory and proposal files are relative to ``page_dir``, the folder the page is written to."""
    from hexa_check.safe_text import clean_texts

    result = clean_texts(result)  # printable names and messages (a worker renders pages too)
    title = result.name or Path(result.file).stem
    head = (
        f'<nav><a href="index.html">&larr; all trajectories</a></nav>\n<h1>{badge(result.status)} {escape(title)}</h1>'
    )
    if result.status == "error":
        where = f'<p class="file">{file_link(result.error_file or result.file, result.error_line, page_dir)}</p>'
        return shell(f"hexa-check: {title}", f'{head}\n{where}\n<p class="error">{escape(result.error or "")}</p>')
    data = result.html_data if result.html_data is not None else page_data(result)  # else: computed here
    parts = [head, _summary(result, page_dir), _findings(result, page_dir), _escapes(result, page_dir)]
    parts.append(_plots(result, data))
    return shell(f"hexa-check: {title}", "\n".join(parts), script_json(data))


def _summary(result: TrajectoryResult, page_dir: str | Path | None) -> str:
    lowest = f"{mm(result.index_min, 2)} mm"
    if result.index_min_s is not None:
        lowest += f" at t = {result.index_min_s:.3f} s"
    rows = [
        ("file", file_link(result.file, None, page_dir)),
        ("robot", escape(display_path(result.robot, page_dir))),
        ("duration", f"{result.duration_s:.3f} s, {result.samples} samples at {result.rate_hz:g} Hz"),
        ("lowest I", lowest),
        ("thresholds", f"stop {mm(result.stop_threshold_m, 1)} mm, release {mm(result.release_threshold_m, 1)} mm"),
        ("stop model", escape(result.stop_model)),
        *(
            [("certified", escape(certified_text(result).removeprefix("certified: ")))]
            if result.certified is not None
            else []
        ),
        *(
            [("certificate assumes", escape(result.certificate_assumption))]
            if result.certificate_assumption is not None
            else []
        ),
        ("findings", str(len(result.findings))),
    ]
    if result.policy is not None and result.policy.warnings:  # a check weaker than the robot's: say so first
        warnings = "<br>".join(escape(w) for w in result.policy.warnings)
        rows.insert(0, ("policy warning", f'<span class="warning">{warnings}</span>'))
    kind = getattr(result, "kind", "validate")
    if kind != "validate":
        rows.insert(0, ("run", escape(str(kind))))
        rows.insert(1, ("backend", escape(result.backend)))
    if kind != "validate" and result.backend != "kinematic" and result.physics:
        from hexa_check.report.terminal import physics_lines

        rows.append(("physics", "<br>".join(escape(lengths_in_mm(text)) for text in physics_lines(result))))
    if result.proposal_file:
        status = badge(result.proposal_status or "error")
        rows.append(("proposal", f"{file_link(result.proposal_file, None, page_dir)} (re-validated: {status})"))
    items = "".join(f"<dt>{k}</dt><dd>{v}</dd>" for k, v in rows)
    return f'<section class="summary"><dl>{items}</dl></section>'


def _findings(result: TrajectoryResult, page_dir: str | Path | None) -> str:
    if not result.findings:
        clear = "None: every sample is clear, and so is a stop started from it."
        return f'<section><h2>Findings</h2><p class="ok">{clear}</p></section>'
    head = "<tr>" + "".join(f"<th>{c}</th>" for c in FINDING_COLUMNS) + "</tr>"
    rows = []
    for n, f in enumerate(result.findings):
        stop = "-"
        if f.latest_safe_stop_time_s is not None:
            stop = f"{f.latest_safe_stop_time_s * 1e3:.0f} / {mm(f.latest_safe_stop_distance_m)}"
        cause = f'<span class="cause" title="{escape(CAUSE_TEXT.get(f.cause, ""))}">{escape(f.cause)}</span>'
        named = f"<br><small>{escape(f.step_name)}</small>" if f.step_name else ""
        cells = [
            str(n + 1),
            file_link(f.file or result.file, f.line, page_dir) + named,
            cause,
            seconds(f.start_s),
            seconds(f.end_s),
            mm(f.index_min, 2),
            mm(f.stop_index_min, 2),
            seconds(f.latest_safe_trip_s),
            stop,
            escape(lengths_in_mm(f.message) + f.models_text),
        ]
        row = "".join(f"<td>{c}</td>" for c in cells)
        rows.append(f'<tr data-t0="{f.start_s}" data-t1="{f.end_s}" id="finding-{n + 1}">{row}</tr>')
    table = f'<table class="findings"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table>'
    hint = '<p class="hint">Click a row to zoom the time plots to it.</p>'
    return f'<section><h2>Findings</h2>{hint}<div class="scroll">{table}</div></section>'


def _escape_text(way_out: Any) -> str:
    """One escape (an EscapeResult): verdict, time, final I, displacement [mm, deg], message."""
    if not way_out.needed:
        return (
            f"no escape needed: the robot stops at I = {mm(way_out.index[0], 2)} mm, at or above the release "
            f"threshold ({mm(way_out.release_threshold_m, 1)} mm)"
        )
    moved = ", ".join(
        f"{axis} {value * (1e3 if i < 3 else 180 / math.pi):+.1f} {'mm' if i < 3 else 'deg'}"
        for i, (axis, value) in enumerate(zip(POSE_AXES, way_out.displacement, strict=True))
    )
    verdict = "escape" if way_out.ok else '<span class="bad">no escape</span>'
    return (
        f"{verdict} in {way_out.duration_s:.2f} s to I = {mm(way_out.final_index, 2)} mm: {moved}"
        f"<br><small>{escape(lengths_in_mm(way_out.message))}</small>"
    )


def _proposal_text(proposal: Any, page_dir: str | Path | None) -> str:
    """One proposal (a Proposal): kind, the adjusted file, what changed."""
    where = f" in {file_link(proposal.file, None, page_dir)}" if proposal.file else ""
    return f"proposal ({escape(proposal.kind)}){where}: {escape(lengths_in_mm(proposal.summary))}"


def _escapes(result: TrajectoryResult, page_dir: str | Path | None) -> str:
    items = []
    for n, f in enumerate(result.findings):
        way_out = result.escapes[n] if n < len(result.escapes) else None
        proposal = result.proposals[n] if n < len(result.proposals) else None
        lines = [_escape_text(way_out)] if way_out is not None else []
        lines += [_proposal_text(proposal, page_dir)] if proposal is not None else []
        if lines:
            what = f'<a href="#finding-{n + 1}">finding {n + 1}</a> ({escape(f.cause)}, line {f.line}{escape(f.label)})'
            items.append(f"<li>{what}: " + "<br>".join(lines) + "</li>")
    if not items:
        return ""
    return f'<section><h2>Escapes and proposals</h2><ul class="escapes">{"".join(items)}</ul></section>'


def _figure(title: str, plot: str, caption: str, extra: str = "", wide: bool = False) -> str:
    css = ' class="wide"' if wide else ""
    return (
        f'<figure{css}><h3>{escape(title)}</h3><div class="plot" data-hc-plot="{plot}"{extra}></div>'
        f"<figcaption>{caption}</figcaption></figure>"
    )


def _escape_figure(k: int, entry: dict[str, Any]) -> str:
    start = ", ".join(f"{a} {v}" for a, v in zip(POSE_AXES, entry["start"], strict=True))
    panels = "".join(
        f'<div class="plot small" data-hc-plot="escape" data-escape="{k}" data-panel="{p}"></div>'
        for p in ("position", "orientation", "index")
    )
    caption = (
        f"Pose components relative to the escape's start pose ({escape(start)} [mm, deg]) and I, "
        "against time from the start of the escape."
    )
    title = f"Escape for finding {entry['finding'] + 1} (as the paper's Fig. 3)"
    return f'<figure class="escape"><h3>{title}</h3>{panels}<figcaption>{caption}</figcaption></figure>'


def _plots(result: TrajectoryResult, data: dict[str, Any]) -> str:
    figures = []
    if "index" in data:
        title, joints = "Joint angles", "Active joint angles q1..q6 against time; dashed lines: the joint limits."
        if data.get("joints", {}).get("ylabel", "").startswith("leg length"):
            title, joints = "Leg lengths", "Leg lengths q1..q6 against time; dashed lines: the stroke ends."
        elif data.get("joints", {}).get("ylabel", "").startswith("slider"):
            title, joints = "Slider positions", "Slider positions q1..q6 against time; dashed lines: the slider limits."
        path = "Platform position coloured by I (same colours as the maps). Drag to rotate, wheel to zoom."
        figures.append(_figure("Index along the path", "index", INDEX_CAPTION, wide=True))
        figures.append(_figure(title, "joints", joints, wide=True))
        figures.append(_figure("Path in 3D", "path3d", path))
        figures.extend(
            _figure(str(m["title"]), "map", MAP_CAPTION, f' data-map="{k}"') for k, m in enumerate(data["maps"])
        )
    figures.extend(_escape_figure(k, entry) for k, entry in enumerate(data["escapes"]))
    if len(result.escapes) > MAX_ESCAPE_PLOTS:
        more = f"Escapes of findings after the first {MAX_ESCAPE_PLOTS} are listed above, not drawn."
        figures.append(f'<p class="hint">{more}</p>')
    if not figures:
        return ""
    return '<section class="plots"><h2>Plots</h2>' + "\n".join(figures) + "</section>"
