"""Terminal output: rich with colour on a terminal only (and never with NO_COLOR)."""

from __future__ import annotations

import os
import sys
from typing import Any


def make_console(stderr: bool = False) -> Any:
    """A rich Console writing to stdout (or stderr); plain text when not a terminal."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout
    is_tty = stream.isatty()
    return Console(
        file=stream,
        force_terminal=None if is_tty else False,
        no_color=bool(os.environ.get("NO_COLOR")) or not is_tty,
        highlight=False,
        width=None if is_tty else 110,
        soft_wrap=not is_tty,
    )
