"""The report options every checking command shares, and how a run ends (report, summary, gate)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import click

from hexa_check.vocabulary import FORMATS, Status

QUIET = "hexa_check.quiet"  #: click context meta key set by ``--quiet``


def _note_quiet(ctx: click.Context, param: click.Parameter, value: bool) -> bool:
    ctx.meta[QUIET] = value
    return value


def report_options(func: Callable[..., Any]) -> Callable[..., Any]:
    """``--format``, ``-o/--output`` and ``-q/--quiet``."""
    func = click.option(
        "-q",
        "--quiet",
        is_flag=True,
        expose_value=False,
        callback=_note_quiet,
        help="Terminal: only a file:line line per finding or bad file, and the summary; no summary on stderr.",
    )(func)
    func = click.option(
        "-o", "--output", type=click.Path(dir_okay=False), help="Write the report to FILE (whole or not at all)."
    )(func)
    return click.option(
        "--format",
        "fmt",
        type=click.Choice(FORMATS),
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
    if not click.get_current_context().meta.get(QUIET):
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
        append_step_summary(results)
        return int(ExitCode.ERROR)
    quiet = bool(click.get_current_context().meta.get(QUIET))
    if quiet and fmt == "terminal":
        from hexa_check.report.quiet import render_quiet
        from hexa_check.safe_text import clean_texts

        text = render_quiet(clean_texts(tuple(results)))
        if output:  # the short report into the file, whole or not at all
            from hexa_check.atomic import write_text_atomic

            write_text_atomic(output, text)
        else:
            click.echo(text, nl=False)
    else:
        render_report(results, fmt, output)
    if (fmt != "terminal" or output) and not quiet:
        click.echo(summary_line(results), err=True)
    append_step_summary(results)
    return int(exit_code(r.status for r in results))


def append_step_summary(results: Sequence[Any]) -> None:
    """With ``GITHUB_STEP_SUMMARY`` set (GitHub Actions), append the Markdown report to that file."""
    import os

    path = os.environ.get("GITHUB_STEP_SUMMARY")
    if not path:
        return
    from hexa_check.report.markdown import render_markdown
    from hexa_check.safe_text import clean_texts

    text = render_markdown(clean_texts(tuple(results)))
    try:
        with open(path, "a", encoding="utf-8") as summary:  # GitHub's protocol: append, one file per step
            summary.write(text + "\n")
    except OSError as exc:
        click.echo(f"hexa-check: warning: could not append to GITHUB_STEP_SUMMARY {path}: {exc.strerror}", err=True)
