"""One place that renders a report to stdout or to a file (written whole or not at all)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

from hexa_check.report.summary import summary_line
from hexa_check.validation import TrajectoryResult

__all__ = ["FORMATS", "render_report", "renderer", "summary_line"]  # summary_line: re-exported

FORMATS = ("terminal", "json", "junit", "github")


def renderer(fmt: str) -> Callable[[Sequence[TrajectoryResult]], str]:
    """The function that turns results into the text of format ``fmt``."""
    if fmt == "json":
        from hexa_check.report.json_report import render_json

        return render_json
    if fmt == "junit":
        from hexa_check.report.junit import render_junit

        return render_junit
    if fmt == "github":
        from hexa_check.report.github import render_github

        return render_github
    raise ValueError(f"unknown format {fmt!r}")


def render_report(results: Sequence[TrajectoryResult], fmt: str, output: str | None) -> None:
    """Write the report of ``results`` in ``fmt`` to ``output`` (a file) or stdout.

    Every text of the results is made printable first (:func:`hexa_check.safe_text.clean_texts`):
    a file name with control or undecodable characters cannot break any format.
    """
    from hexa_check.safe_text import clean_texts

    results = clean_texts(tuple(results))
    if fmt == "terminal":
        from hexa_check.report.terminal import render_terminal

        text = render_terminal(results, plain=bool(output))  # colour only on a terminal, never in a file
    else:
        text = renderer(fmt)(results)
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()
