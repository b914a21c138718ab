"""Numbers and JSON for the pages: rounded, NaN as null, safe inside a <script> element."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np


def numbers(values: Any, digits: int) -> list[float | None]:
    """A flat list rounded to ``digits`` decimals, NaN and infinity as None (JSON null)."""
    array = np.round(np.asarray(values, dtype=float).ravel(), digits)
    out: list[Any] = array.tolist()
    if not np.isfinite(array).all():
        out = [v if math.isfinite(v) else None for v in out]
    return out


def script_json(data: Any) -> str:
    """Compact JSON that can sit inside ``<script type="application/json">`` (no ``</``)."""
    text = json.dumps(data, separators=(",", ":"), allow_nan=False, ensure_ascii=False)
    return text.replace("</", "<\\/").replace("\u2028", "\\u2028").replace("\u2029", "\\u2029")


def packed(values: Any, digits: int) -> dict[str, Any]:
    """A compact series: values rounded to ``digits`` decimals as integer steps from the
    previous value (the first, and the first after a gap, absolute); NaN as null; a run of
    ``RUN`` or more equal steps as ``[step, count]`` (uniform times, constant joints).

    ``{"p": [steps], "s": 10**-digits}``; hexa-check.js unpacks it to plain numbers.
    """
    scaled = np.round(np.asarray(values, dtype=float).ravel() * 10.0**digits)
    finite = np.isfinite(scaled)
    whole = np.where(finite, scaled, 0.0).astype(np.int64)
    steps = whole.copy()
    steps[1:] -= np.where(finite[:-1], whole[:-1], 0)
    return {"p": _runs(steps, finite), "s": 10.0**-digits}


RUN = 4  #: equal steps from which a run is written as [step, count]


def _runs(steps: np.ndarray, finite: np.ndarray) -> list[Any]:
    """Steps with gaps as None and runs of equal steps collapsed."""
    if steps.size == 0:
        return []
    key = np.where(finite, steps, np.iinfo(np.int64).min)
    edges = np.flatnonzero(np.diff(key)) + 1
    starts = np.concatenate([[0], edges])
    lengths = np.diff(np.concatenate([starts, [steps.size]]))
    out: list[Any] = []
    for start, length in zip(starts.tolist(), lengths.tolist(), strict=True):
        value = int(steps[start]) if finite[start] else None
        if value is not None and length >= RUN:
            out.append([value, length])
        else:
            out.extend([value] * length)
    return out
