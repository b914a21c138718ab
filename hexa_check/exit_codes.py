"""Process exit codes (ruff's convention)."""

from __future__ import annotations

from enum import IntEnum


class ExitCode(IntEnum):
    """Exit status of every hexa-check command."""

    SAFE = 0  #: everything checked and nothing found
    FINDINGS = 1  #: at least one trajectory or pose is unsafe
    ERROR = 2  #: usage, input, configuration or internal error
