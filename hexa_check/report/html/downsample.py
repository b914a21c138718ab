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
    changes = np.flatnonzero((np.diff(np.isfinite(columns).astype(np.int8), axis=0) != 0).any(axis=1))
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


def spatial_indices(points: FloatArray, priority: FloatArray, cells: int, max_points: int) -> IndexArray:
    """One sample per occupied cell of a grid over the bounding box of ``points`` (N, k): the
    one with the lowest ``priority`` (NaN first, so unreachable samples are never hidden).

    For long, repetitive programmes, whose path is the same loop many times: the path drawn
    as dots, one per ``cells``-th of its extent. The grid is coarsened until at most
    ``max_points`` cells are occupied. Sorted by descending priority (draw the lowest last).
    """
    data = np.asarray(points, dtype=float)
    finite = np.isfinite(data).all(axis=1)
    rows = np.flatnonzero(finite)
    if rows.size == 0:
        return rows.astype(np.intp)
    data = data[rows]
    lo, hi = data.min(axis=0), data.max(axis=0)
    span = np.where(hi - lo > 0, hi - lo, 1.0)
    rank = np.where(np.isnan(priority[rows]), -np.inf, priority[rows])
    while True:
        cell = np.minimum((data - lo) / span * cells, cells - 1).astype(np.int64)
        key = np.zeros(rows.size, dtype=np.int64)
        for column in range(cell.shape[1]):
            key = key * (cells + 1) + cell[:, column]
        order = np.lexsort((rank, key))
        first = order[np.concatenate([[True], np.diff(key[order]) != 0])]
        if first.size <= max_points or cells <= 8:
            break
        cells = max(8, int(cells / 1.4))
    return rows[first[np.argsort(-rank[first], kind="stable")]].astype(np.intp)
