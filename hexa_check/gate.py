"""The CI gate: results in, exit code out (a pure function)."""

from __future__ import annotations

from collections.abc import Iterable

from hexa_check.exit_codes import ExitCode
from hexa_check.vocabulary import Status


def exit_code(statuses: Iterable[str]) -> ExitCode:
    """2 if any result is an error (or there is none), else 1 if any is unsafe, else 0."""
    statuses = list(statuses)
    if not statuses or Status.ERROR in statuses:
        return ExitCode.ERROR
    if Status.UNSAFE in statuses:
        return ExitCode.FINDINGS
    if all(s == Status.SAFE for s in statuses):
        return ExitCode.SAFE
    return ExitCode.ERROR
