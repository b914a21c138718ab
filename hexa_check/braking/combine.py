"""Several stop models checked together: a sample is safe only if every model's stop is.

The robot's stop models are always checked, and a programme or a configuration may add more
(see :mod:`hexa_check.policy`). :func:`combine_stops` keeps, per sample, the row of the model
whose stop is worst there (an unsafe one first, then the lowest I), so that the findings and
the latest safe trip read one :class:`BrakingResult` as before.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, fields, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from hexa_check.braking.result import BrakingResult


def combine_stops(results: Sequence[BrakingResult], *, consume: bool = False) -> tuple[BrakingResult, NDArray[np.intp]]:
    """One result from the stops of several models, and which model decides each sample, (N,).

    ``consume``: the results are not used afterwards, so the first one's arrays are reused for
    the combined result (written in place) rather than copied."""
    if len(results) == 1:
        return results[0], np.zeros(results[0].reason.size, dtype=np.intp)
    n = results[0].reason.size
    unsafe = np.stack([~r.safe for r in results])
    low = np.stack([np.where(np.isfinite(r.index_min), r.index_min, -np.inf) for r in results])
    # an unsafe stop first (the lowest I among the unsafe ones), else the lowest I
    worst_unsafe = np.argmin(np.where(unsafe, low, np.inf), axis=0)
    choice = np.where(unsafe.any(axis=0), worst_unsafe, np.argmin(low, axis=0)).astype(np.intp)
    del unsafe, low
    values: dict[str, Any] = {}
    for f in fields(results[0]):
        first = getattr(results[0], f.name)
        if f.name != "index_bound" and isinstance(first, np.ndarray) and first.shape[:1] == (n,):
            # model by model into one array (a stack of every model's (N, 6) arrays would be
            # the run's memory peak): row k from results[choice[k]]
            picked = first if consume else first.copy()
            for m in range(1, len(results)):
                take = choice == m
                picked[take] = getattr(results[m], f.name)[take]
            values[f.name] = picked
    # the proven bound holds for every model only at the lowest of their bounds
    lowest = results[0].index_bound if consume else results[0].index_bound.copy()
    for r in results[1:]:
        np.minimum(lowest, r.index_bound, out=lowest)
    values["index_bound"] = lowest
    combined = replace(results[0], **values, model="+".join(r.model for r in results))
    return combined, choice


@dataclass(frozen=True)
class StopVerdict:
    """What :func:`failing_models` reads of one model's BrakingResult: kept after combining in
    place of the whole result (whose (N, 6) arrays are a long programme's memory peak)."""

    model: str
    safe: NDArray[np.bool_]  #: (N,) the stop from each sample stays clear


def verdicts(results: Sequence[BrakingResult]) -> list[StopVerdict]:
    """Each model's name and per-sample verdict."""
    return [StopVerdict(r.model, r.safe) for r in results]


def failing_models(results: Sequence[BrakingResult | StopVerdict], start: int, end: int) -> tuple[str, ...]:
    """The models whose stop fails at some sample ``start`` .. ``end`` (inclusive)."""
    return tuple(r.model for r in results if (~r.safe[start : end + 1]).any())
