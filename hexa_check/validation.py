"""Where the validation API was before 0.2 (kept importable): the result types are in
:mod:`hexa_check.results`, the options in :mod:`hexa_check.options`, the pure check in
:mod:`hexa_check.check`, the file-to-result pipeline in :mod:`hexa_check.pipeline`.
"""

from __future__ import annotations

from hexa_check.check import validate_trajectory
from hexa_check.options import ValidationOptions
from hexa_check.pipeline import validate_file
from hexa_check.results import STATUSES, Finding, TrajectoryResult, checked_result, lowest_index

__all__ = [
    "STATUSES",
    "Finding",
    "TrajectoryResult",
    "ValidationOptions",
    "checked_result",
    "lowest_index",
    "validate_file",
    "validate_trajectory",
]
