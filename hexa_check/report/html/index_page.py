"""The index page of a run: one row per trajectory with its status, lowest I, findings, link."""

from __future__ import annotations

from collections.abc import Sequence
from html import escape

from hexa_check.report.core import summary_line
from hexa_check.report.html.markup import badge, mm, shell
from hexa_check.validation import TrajectoryResult


def render_index(results: Sequence[TrajectoryResult], pages: Sequence[str]) -> str:
    """The index page; ``pages`` holds each result's page file name (same order)."""
    rows = []
    for result, page in zip(results, pages):
        worst = "-" if result.index_min is None else f"{mm(result.index_min, 2)}" + (
            f" <small>at {result.index_min_s:.3f} s</small>" if result.index_min_s is not None else ""
        )
        below = result.index_min is not None and result.index_min < result.stop_threshold_m
        proposal = "-" if not result.proposal_file else badge(result.proposal_status or "error")
        rows.append(
            f'<tr class="{escape(result.status)}"><td>{badge(result.status)}</td>'
            f'<td><a href="{escape(page)}">{escape(result.name or result.file)}</a><br><small><code>{escape(result.file)}</code></small></td>'
            f"<td>{result.duration_s:.2f}</td><td>{result.samples}</td>"
            f'<td class="{"bad" if below else ""}">{worst}</td><td>{len(result.findings)}</td><td>{proposal}</td>'
            f"<td>{escape(result.error or '')}</td></tr>"
        )
    head = "<tr><th>status</th><th>trajectory</th><th>duration [s]</th><th>samples</th><th>lowest I [mm]</th><th>findings</th><th>proposal</th><th>error</th></tr>"
    thresholds = ""
    if results:
        first = next((r for r in results if r.status != "error"), None)
        if first is not None:
            thresholds = f" Stop threshold {mm(first.stop_threshold_m)} mm, release {mm(first.release_threshold_m)} mm."
    body = (
        "<h1>hexa-check report</h1>\n"
        f'<p class="summary-line">{escape(summary_line(results))}.{thresholds}</p>\n'
        f'<div class="scroll"><table class="runs"><thead>{head}</thead><tbody>{"".join(rows)}</tbody></table></div>'
    )
    return shell("hexa-check report", body)
