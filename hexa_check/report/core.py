"""One place that renders a report to stdout or to a file (written whole or not at all).

Every format is a :class:`Reporter`: ``render(results) -> str``, reading the results only; the
text is then written here, to a file or to stdout (the terminal's in colour when stdout is one).
"""

from __future__ import annotations

import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Protocol

from hexa_check.report.summary import summary_line
from hexa_check.results import TrajectoryResult
from hexa_check.vocabulary import FORMATS

__all__ = ["FORMATS", "Reporter", "render_report", "renderer", "reporter", "summary_line"]  # summary_line: re-exported


class Reporter(Protocol):
    """One output format."""

    def render(self, results: Sequence[TrajectoryResult]) -> str:
        """The report's text (reads ``results``, computes nothing they do not hold)."""
        ...


@dataclass(frozen=True)
class TextReporter:
    """A format whose text is one function of the results (json, junit, github)."""

    function: Callable[[Sequence[TrajectoryResult]], str]

    def render(self, results: Sequence[TrajectoryResult]) -> str:
        """The report's text."""
        return self.function(results)


def reporter(fmt: str, plain: bool = True) -> Reporter:
    """The reporter of format ``fmt``; the terminal's as stdout's console prints it unless ``plain``."""
    if fmt == "terminal":
        from hexa_check.report.terminal import TerminalReporter

        return TerminalReporter(plain=plain)
    return TextReporter(renderer(fmt))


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

        return getattr(import_module(f"hexa_check.report.{fmt}"), f"render_{fmt}")
    raise ValueError(f"unknown format {fmt!r}")


def render_report(results: Sequence[TrajectoryResult], fmt: str, output: str | None) -> None:
    """Write the report of ``results`` in ``fmt`` to ``output`` (a file) or stdout.

    Every text of the results is made printable first (:func:`hexa_check.safe_text.clean_texts`):
    a file name with control or undecodable characters cannot break any format.
    """
    from hexa_check.safe_text import clean_texts

    results = clean_texts(tuple(results))
    text = reporter(fmt, plain=bool(output)).render(results)  # colour only on a terminal, never in a file
    if output:
        from hexa_check.atomic import write_text_atomic

        write_text_atomic(output, text)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()
