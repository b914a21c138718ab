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

    The message is capped (:data:`hexa_check.safe_text.MAX_MESSAGE_CHARS`) and, like the file
    name, shown with control and undecodable characters escaped: the line is safe for every sink.
    """

    def __init__(self, message: str, file: str | Path | None = None, line: int | None = None):
        from hexa_check.safe_text import cap, printable

        self.message = cap(printable(message))
        self.file = str(file) if file is not None else None
        self.line = line
        super().__init__(self.__str__())

    def __str__(self) -> str:
        from hexa_check.safe_text import printable

        where = printable(self.file) if self.file else "<command line>"
        if self.line is not None:
            where = f"{where}:{self.line}"
        return f"{where}: {self.message}"


class SolverError(HexaCheckError):
    """A numerical solver could not produce a trusted answer (reported, never passed)."""


def internal_error_line(exc: BaseException, file: str) -> str:
    """The one-line error of one file hit by an unexpected exception (our bug, said so).

    The other files of the run are still checked and reported; the run exits 2. With
    ``HEXA_CHECK_DEBUG`` set, the exception is raised again for its traceback.
    """
    import os

    if os.environ.get("HEXA_CHECK_DEBUG"):
        raise exc
    from hexa_check.safe_text import cap

    return cap(
        f"{file}: internal error: {type(exc).__name__}: {exc}; this file could not be checked "
        "(set HEXA_CHECK_DEBUG=1 for a traceback)"
    )
