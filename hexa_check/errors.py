"""The one exception family of hexa-check.

Every error a user can cause (a bad file, a bad option) is a :class:`HexaCheckError`;
``main()`` catches only this family and prints one line. Anything else escaping is an
internal error and is reported as such.
"""

from __future__ import annotations

from pathlib import Path


class HexaCheckError(Exception):
    """Base class of all errors hexa-check reports to the user (exit code 2)."""


class InputError(HexaCheckError):
    """A problem in an input file or option, located at ``file:line``.

    Args:
        message: what is wrong and what was expected, one sentence.
        file: the input file, or None for command-line input.
        line: 1-based line in ``file``, or None when unknown.
    """

    def __init__(self, message: str, file: str | Path | None = None, line: int | None = None):
        self.message = message
        self.file = str(file) if file is not None else None
        self.line = line
        super().__init__(self.__str__())

    def __str__(self) -> str:
        where = self.file or "<command line>"
        if self.line is not None:
            where = f"{where}:{self.line}"
        return f"{where}: {self.message}"


class SolverError(HexaCheckError):
    """A numerical solver could not produce a trusted answer (reported, never passed)."""
