"""Markdown report: a table of trajectories and one of findings (GitHub step summaries, PR comments).

One unit per quantity: I in millimetres, times in seconds.
"""

from __future__ import annotations

from collections.abc import Sequence

from hexa_check.report.core import summary_line
from hexa_check.report.issues import relative_path, without_location
from hexa_check.results import TrajectoryResult

STATUS_MARK = {"safe": "✅ safe", "unsafe": "❌ unsafe", "error": "⚠️ error"}


def cell(text: str) -> str:
    """``text`` safe inside a table cell: pipes escaped, no line breaks, no HTML."""
    text = text.replace("\\", "\\\\").replace("|", "\\|").replace("\n", " ")
    return text.replace("<", "&lt;").replace(">", "&gt;")


def _mm(value: float | None) -> str:
    return "–" if value is None else f"{value * 1e3:.2f}"


def _s(value: float | None) -> str:
    return "–" if value is None else f"{value:.3f}"


def render_markdown(results: Sequence[TrajectoryResult], root: str | None = None) -> str:
    """The Markdown text; paths relative to ``root`` (default: the current folder)."""
    out = [
        "## hexa-check",
        "",
        summary_line(results),
        "",
        "| status | trajectory | duration [s] | samples | lowest I [mm] | certified | findings |",
        "|---|---|--:|--:|--:|---|--:|",
    ]
    for r in results:
        path = cell(relative_path(r.file, root))
        if r.status == "error":
            out.append(f"| {STATUS_MARK[r.status]} | `{path}` | – | – | – | – | – |")
            continue
        certified = "–" if r.certified is None else ("yes" if r.certified else "no")
        out.append(
            f"| {STATUS_MARK[r.status]} | `{path}` | {r.duration_s:.2f} | {r.samples} | {_mm(r.index_min)} | "
            f"{certified} | {len(r.findings)} |"
        )
    findings = [(r, f) for r in results for f in r.findings]
    if findings:
        out += [
            "",
            "### Findings",
            "",
            "| where | cause | from [s] | to [s] | min I [mm] | stop min I [mm] | latest safe trip [s] | message |",
            "|---|---|--:|--:|--:|--:|--:|---|",
        ]
        for r, f in findings:
            where = cell(f"{relative_path(f.file or r.file, root)}:{f.line}")
            named = f" {cell(f.step_name)}" if f.step_name else ""
            out.append(
                f"| `{where}`{named} | {f.cause} | {f.start_s:.3f} | {f.end_s:.3f} | {_mm(f.index_min)} | "
                f"{_mm(f.stop_index_min)} | {_s(f.latest_safe_trip_s)} | {cell(f.message + f.models_text)} |"
            )
    errors = [r for r in results if r.status == "error"]
    if errors:
        out += ["", "### Input errors", "", "| where | error |", "|---|---|"]
        for r in errors:
            at = r.error_file or r.file
            where = cell(relative_path(at, root) + (f":{r.error_line}" if r.error_line else ""))
            out.append(f"| `{where}` | {cell(without_location(r.error or 'error', at, r.error_line))} |")
    warnings = [(r, w) for r in results if r.policy is not None for w in r.policy.warnings]
    if warnings:
        out += ["", "### Policy warnings", "", "| trajectory | warning |", "|---|---|"]
        out += [f"| `{cell(relative_path(r.file, root))}` | {cell(w)} |" for r, w in warnings]
    return "\n".join(out) + "\n"
