"""The words hexa-check's files, options and reports share: verdicts, causes, stop models.

One list each, read by the loaders, the configuration, the CLI's choices and the reports. Each
is a ``StrEnum``: a member is its word (``Status.SAFE == "safe"``, in JSON and f-strings alike).
"""

from __future__ import annotations

import sys
from enum import Enum

if sys.version_info >= (3, 11):
    from enum import StrEnum
else:  # pragma: no cover - Python 3.10

    class StrEnum(str, Enum):
        """A str whose members format as their value (enum.StrEnum, Python 3.11)."""

        def __str__(self) -> str:
            return str.__str__(self)

        def __format__(self, format_spec: str) -> str:
            return str.__format__(self, format_spec)


class Status(StrEnum):
    """The verdict on one trajectory file."""

    SAFE = "safe"
    UNSAFE = "unsafe"
    ERROR = "error"


class Cause(StrEnum):
    """Why a segment is unsafe, in order of precedence (a run is named after the first present)."""

    UNREACHABLE = "unreachable"
    JOINT_LIMIT = "joint_limit"
    INDEX = "index"
    LIMITS = "limits"
    BRAKING = "braking"
    UNCERTIFIED = "uncertified"
    TORQUE = "torque"  #: simulate and replay
    TRACKING = "tracking"  #: simulate and replay


class StopModel(StrEnum):
    """How the actuators brake when a stop is tripped (docs/domain.md, "Braking")."""

    INDEPENDENT = "independent"  #: each actuator to rest on its own, time-optimal
    PHASE = "phase"  #: every actuator synchronised in phase (Ruckig)
    PATH = "path"  #: a controlled stop along the programmed path


#: the words as plain strings, in order (for messages and choices: a tuple of members would print as enums)
STATUSES: tuple[str, ...] = tuple(m.value for m in Status)
CAUSES: tuple[str, ...] = tuple(m.value for m in Cause)
STOP_MODELS: tuple[str, ...] = tuple(m.value for m in StopModel)
#: the report formats of ``--format`` and the configuration's ``format`` (report/core.py renders each)
FORMATS: tuple[str, ...] = ("terminal", "json", "junit", "github", "sarif", "gitlab", "markdown")
