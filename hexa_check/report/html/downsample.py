"""Fewer samples for display that keep what matters: extremes, findings, gaps.

Per bucket of consecutive samples the lowest and the highest value of every column are kept
(min/max decimation), plus: the first and last sample, the global minimum of the first
column, both neighbours of every change between finite and NaN (so gaps stay gaps), and
every sample inside the ``windows`` (the findings). When the windows together hold more than
``window_cap`` samples, they are decimated the same way at a finer bucket size, always
keeping their first and last samples.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IndexArray = NDArray[np.intp]

WINDOW_CAP = 20_000  #: most samples kept inside findings' windows, all windows together


def minmax_indices(values: FloatArray, lo: int, hi: int, buckets: int) -> IndexArray:
    """Index of the lowest and highest finite value of each column in each of ``buckets``
    equal buckets of rows ``lo:hi`` of ``values`` (N,) or (N, k)."""
    block = np.asarray(values, dtype=float)[lo:hi]
    block = block.reshape(block.shape[0], -1)
    n = block.shape[0]
    if n == 0:
        return np.empty(0, dtype=np.intp)
    if n <= 2 * buckets:
        return np.arange(lo, hi, dtype=np.intp)
    size = -(-n // buckets)
    count = -(-n // size)
    padded = np.full((count * size, block.shape[1]), np.nan)
    padded[:n] = block
    shaped = padded.reshape(count, size, block.shape[1])
    finite = np.isfinite(shaped)
    low = np.where(finite, shaped, np.inf).argmin(axis=1)  # (count, k); an all-NaN bucket gives 0
    high = np.where(finite, shaped, -np.inf).argmax(axis=1)
    starts = (np.arange(count) * size)[:, None]
    picked = np.concatenate([(starts + low).ravel(), (starts + high).ravel()])
    return lo + picked[picked < n].astype(np.intp)


def display_indices(
    values: FloatArray,
    max_points: int,
    windows: list[tuple[int, int]] | tuple[tuple[int, int], ...] = (),
    window_cap: int = WINDOW_CAP,
) -> IndexArray:
    """Sorted sample indices to draw for ``values`` (N,) or (N, k), about ``max_points`` per
    column outside the windows. ``windows`` are (first, last) sample pairs, inclusive."""
    data = np.asarray(values, dtype=float)
    n = data.shape[0]
    if n == 0:
        return np.empty(0, dtype=np.intp)
    columns = data.reshape(n, -1)
    parts = [np.array([0, n - 1]), minmax_indices(columns, 0, n, max(1, max_points // 2))]
    first = columns[:, 0]
    if np.isfinite(first).any():
        parts.append(np.array([int(np.nanargmin(first))]))
    changes = np.flatnonzero(np.diff(np.isfinite(columns).all(axis=1).astype(np.int8)))
    parts.extend([changes, changes + 1])
    spans = [(max(0, int(a)), min(n - 1, int(b))) for a, b in windows if b >= 0 and a < n]
    total = sum(b - a + 1 for a, b in spans)
    for a, b in spans:
        parts.append(np.array([a, b]))
        if total <= window_cap:
            parts.append(np.arange(a, b + 1))
        else:
            share = max(1, int(window_cap * (b - a + 1) / total) // 2)
            parts.append(minmax_indices(columns, a, b + 1, share))
    return np.unique(np.concatenate(parts).astype(np.intp))
