"""Terminal output for the commands: :func:`hexa_check.report.console.make_console` (re-exported here)."""

from __future__ import annotations

from hexa_check.report.console import make_console

__all__ = ["make_console"]
