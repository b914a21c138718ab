"""The index page of a run: one row per trajectory with its status, lowest I, findings, link."""

from __future__ import annotations

from collections.abc import Sequence
from html import escape

from hexa_check.report.html.markup import badge, display_path, mm, shell
from hexa_check.report.summary import summary_line
from hexa_check.results import TrajectoryResult

COLUMNS = (
    "status",
    "trajectory",
    "duration [s]",
    "samples",
    "lowest I [mm]",
    "findings",
    "proposal re-validated",
    "error",
)


NONE = "–"  #: a figure a file in error does not have


def _row(result: TrajectoryResult, page: str) -> str:
    worst = NONE if result.index_min is None else mm(result.index_min, 2)
    if result.index_min_s is not None:
        worst += f" <small>at {result.index_min_s:.3f} s</small>"
    below = result.index_min is not None and result.index_min < result.stop_threshold_m
    link = f'<a href="{escape(page)}">{escape(result.name or result.file)}</a>'
    name = f"{link}<br><small><code>{escape(display_path(result.file))}</code></small>"
    checked = result.status != "error"
    cells = [
        badge(result.status),
        name,
        f"{result.duration_s:.2f}" if checked else NONE,
        str(result.samples) if checked else NONE,
        f'<span class="bad">{worst}</span>' if below else worst,
        str(len(result.findings)) if checked else NONE,
        badge(result.proposal_status or "error") if result.proposal_file else NONE,
        escape(result.error or ""),
    ]
    return f'<tr class="{escape(result.status)}">' + "".join(f"<td>{c}</td>" for c in cells) + "</tr>"


def render_index(results: Sequence[TrajectoryResult], pages: Sequence[str]) -> str:
    """The index page; ``pages`` holds each result's page file name (same order)."""
    rows = "".join(_row(result, page) for result, page in zip(results, pages, strict=True))
    head = "<tr>" + "".join(f"<th>{c}</th>" for c in COLUMNS) + "</tr>"
    first = next((r for r in results if r.status != "error"), None)
    thresholds = ""
    if first is not None:
        thresholds = f" Stop threshold {mm(first.stop_threshold_m)} mm, release {mm(first.release_threshold_m)} mm."
    body = (
        "<h1>hexa-check report</h1>\n"
        f'<p class="summary-line">{escape(summary_line(results))}.{thresholds}</p>\n'
        f'<div class="scroll"><table class="runs"><thead>{head}</thead><tbody>{rows}</tbody></table></div>'
    )
    return shell("hexa-check report", body)
