"""The report options every checking command shares, and how a run ends (report, summary, gate)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import click

from hexa_check.vocabulary import Status


def report_options(func: Callable[..., Any]) -> Callable[..., Any]:
    """``--format`` and ``-o/--output``."""
    func = click.option(
        "-o", "--output", type=click.Path(dir_okay=False), help="Write the report to FILE (whole or not at all)."
    )(func)
    return click.option(
        "--format",
        "fmt",
        type=click.Choice(["terminal", "json", "junit", "github"]),
        default="terminal",
        show_default=True,
        help="Report format (machine formats are never coloured).",
    )(func)


def html_option(func: Callable[..., Any]) -> Callable[..., Any]:
    """``--html DIR``: an offline HTML report with plots."""
    return click.option(
        "--html",
        "html_dir",
        type=click.Path(file_okay=False),
        metavar="DIR",
        help="Also write an HTML report into DIR (e.g. reports/): index.html and a page of plots per trajectory.",
    )(func)


def write_html(results: Sequence[Any], html_dir: str | None) -> None:
    """Write the HTML report when asked (not when every input is in error: nothing to show)."""
    if not html_dir or not results or all(r.status == Status.ERROR for r in results):
        return
    from hexa_check.cli.progress import progress_steps
    from hexa_check.report.html import write_html_report
    from hexa_check.report.html.page_data import with_page_data

    results = [with_page_data(r) for r in results]  # what the pages draw, before they are rendered
    with progress_steps("writing HTML", len(results)) as step:
        index = write_html_report(results, html_dir, progress=lambda done, total, name: step(name))
    click.echo(f"HTML report: {index}", err=True)


def finish_report(results: Sequence[Any], fmt: str, output: str | None) -> int:
    """Render the report, print the summary line (stderr for machine formats), return the exit code.

    When every input is in error there is nothing to report: each error goes to stderr as one
    ``file:line: message`` line, nothing is written, and the exit code is 2.
    """
    from hexa_check.exit_codes import ExitCode
    from hexa_check.gate import exit_code
    from hexa_check.report.core import render_report, summary_line

    if results and all(r.status == Status.ERROR for r in results):
        from hexa_check.safe_text import printable

        for result in results:
            click.echo(printable(result.error or ""), err=True)
        return int(ExitCode.ERROR)
    render_report(results, fmt, output)
    if fmt != "terminal" or output:
        click.echo(summary_line(results), err=True)
    return int(exit_code(r.status for r in results))
