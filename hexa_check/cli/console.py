"""The CLI's console (kept importable here; it lives in hexa_check.report.console)."""

from __future__ import annotations

from hexa_check.report.console import colour_forced, make_console

__all__ = ["colour_forced", "make_console"]
