"""A progress bar on stderr for long work: only on a terminal (or when forced for tests).

``HEXA_CHECK_PROGRESS=1`` forces the bar even when stderr is not a terminal, ``=0`` hides it.
The bar is transient: it disappears when the work is done, leaving the report alone.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

PROGRESS_ENV = "HEXA_CHECK_PROGRESS"

#: step(label): one unit of work is done; ``label`` names the next (or the last) one
Step = Callable[[str], None]


def progress_mode() -> str:
    """ "off", "tty" (stderr is a terminal) or "forced" (HEXA_CHECK_PROGRESS=1)."""
    value = os.environ.get(PROGRESS_ENV, "").strip().lower()
    if value in ("0", "no", "false", "off"):
        return "off"
    if value in ("1", "yes", "true", "on"):
        return "forced"
    return "tty" if sys.stderr.isatty() else "off"


@contextmanager
def progress_steps(description: str, total: int, first: str = "") -> Iterator[Step]:
    """A bar of ``total`` steps titled ``description``; yields ``step(label)``.

    Off (a no-op ``step``) unless :func:`progress_mode` says otherwise.
    """
    mode = progress_mode()
    if mode == "off" or total <= 0:
        yield lambda label: None
        return
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, SpinnerColumn, TextColumn, TimeElapsedColumn

    console = Console(
        file=sys.stderr, force_terminal=True if mode == "forced" else None, no_color=bool(os.environ.get("NO_COLOR"))
    )
    columns = (
        SpinnerColumn(),
        TextColumn("{task.description}"),
        BarColumn(),
        MofNCompleteColumn(),
        TimeElapsedColumn(),
        TextColumn("{task.fields[label]}"),
    )
    from rich.markup import escape

    from hexa_check.safe_text import printable

    with Progress(*columns, console=console, transient=True, refresh_per_second=8) as bar:
        task = bar.add_task(description, total=total, label=escape(printable(first)))

        def step(label: str) -> None:  # a file name: no control characters, no rich markup
            bar.update(task, advance=1, label=escape(printable(label)))

        yield step
