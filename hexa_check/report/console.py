"""Terminal output: rich with colour on a terminal (or with FORCE_COLOR), never with NO_COLOR."""

from __future__ import annotations

import os
import sys
from typing import Any


def colour_forced() -> bool:
    """``FORCE_COLOR`` set to anything but "" or "0" (and ``NO_COLOR`` unset): colour even when piped (CI logs)."""
    return os.environ.get("FORCE_COLOR", "") not in ("", "0") and not os.environ.get("NO_COLOR")


def make_console(stderr: bool = False) -> Any:
    """A rich Console writing to stdout (or stderr); plain text when not a terminal, unless FORCE_COLOR."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout
    is_tty = stream.isatty()
    forced = colour_forced()
    return Console(
        file=stream,
        force_terminal=None if is_tty else forced,
        no_color=bool(os.environ.get("NO_COLOR")) or not (is_tty or forced),
        highlight=False,
        width=None if is_tty else 110,
        soft_wrap=not is_tty,
    )
