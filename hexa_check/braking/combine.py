"""Several stop models checked together: a sample is safe only if every model's stop is.

The robot's stop models are always checked, and a programme or a configuration may add more
(see :mod:`hexa_check.policy`). :func:`combine_stops` keeps, per sample, the row of the model
whose stop is worst there (an unsafe one first, then the lowest I), so that the findings and
the latest safe trip read one :class:`BrakingResult` as before.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import fields, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.result import BrakingResult


def combine_stops(results: Sequence[BrakingResult]) -> tuple[BrakingResult, NDArray[np.intp]]:
    """One result from the stops of several models, and which model decides each sample, (N,)."""
    if len(results) == 1:
        return results[0], np.zeros(results[0].reason.size, dtype=np.intp)
    n = results[0].reason.size
    unsafe = np.stack([~r.safe for r in results])
    low = np.stack([np.where(np.isfinite(r.index_min), r.index_min, -np.inf) for r in results])
    # an unsafe stop first (the lowest I among the unsafe ones), else the lowest I
    worst_unsafe = np.argmin(np.where(unsafe, low, np.inf), axis=0)
    choice = np.where(unsafe.any(axis=0), worst_unsafe, np.argmin(low, axis=0)).astype(np.intp)
    rows = np.arange(n)
    values: dict[str, Any] = {}
    for f in fields(results[0]):
        first = getattr(results[0], f.name)
        if isinstance(first, np.ndarray) and first.shape[:1] == (n,):
            values[f.name] = np.stack([getattr(r, f.name) for r in results])[choice, rows]
    # the proven bound holds for every model only at the lowest of their bounds
    values["index_bound"] = np.min(np.stack([r.index_bound for r in results]), axis=0)
    combined = replace(results[0], **values, model="+".join(r.model for r in results))
    return combined, choice


def failing_models(results: Sequence[BrakingResult], start: int, end: int) -> tuple[str, ...]:
    """The models whose stop fails at some sample ``start`` .. ``end`` (inclusive)."""
    return tuple(r.model for r in results if (~r.safe[start : end + 1]).any())
