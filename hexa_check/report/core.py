"""One place that renders a report to stdout or to a file (written whole or not at all)."""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence

from hexa_check.validation import TrajectoryResult

FORMATS = ("terminal", "json", "junit", "github", "sarif", "gitlab", "markdown")


def summary_line(results: Sequence[TrajectoryResult]) -> str:
    """'3 trajectories: 1 safe, 1 unsafe (2 findings), 1 error'."""
    safe = sum(r.status == "safe" for r in results)
    unsafe = sum(r.status == "unsafe" for r in results)
    errors = sum(r.status == "error" for r in results)
    findings = sum(len(r.findings) for r in results)
    noun = "trajectory" if len(results) == 1 else "trajectories"
    return (
        f"{len(results)} {noun}: {safe} safe, {unsafe} unsafe ({findings} finding{'s' if findings != 1 else ''}), "
        f"{errors} error{'s' if errors != 1 else ''}"
    )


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
    if fmt in ("sarif", "gitlab", "markdown"):  # one module each: render_<format>(results) -> str
        from importlib import import_module

        return getattr(import_module(f"hexa_check.report.{fmt}"), f"render_{fmt}")  # type: ignore[no-any-return]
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

        if output:
            from hexa_check.atomic import write_text_atomic

            write_text_atomic(output, render_terminal(results, plain=True))
        else:
            render_terminal(results, plain=False)
        return
    text = renderer(fmt)(results)
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()
