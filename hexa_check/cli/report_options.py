"""The report options every checking command shares, and how a run ends (report, summary, gate)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import click


def report_options(func: Callable[..., Any]) -> Callable[..., Any]:
    """``--format`` and ``-o/--output``."""
    func = click.option("-o", "--output", type=click.Path(dir_okay=False), help="Write the report to FILE (whole or not at all).")(func)
    return click.option(
        "--format",
        "fmt",
        type=click.Choice(["terminal", "json", "junit", "github"]),
        default="terminal",
        show_default=True,
        help="Report format (machine formats are never coloured).",
    )(func)


def finish_report(results: Sequence[Any], fmt: str, output: str | None) -> int:
    """Render the report, print the summary line (stderr for machine formats), return the exit code."""
    from hexa_check.gate import exit_code
    from hexa_check.report.core import render_report, summary_line

    render_report(results, fmt, output)
    if fmt != "terminal" or output:
        click.echo(summary_line(results), err=True)
    return int(exit_code(r.status for r in results))
