"""Run a compiled row kernel on several threads, one chunk of rows each.

The kernels release the GIL (numba ``nogil``), so chunks of a long array run in parallel on
Python threads with nothing extra to compile. Rows are independent, so results do not depend
on the number of threads. ``HEXA_CHECK_THREADS`` sets the count (default: the cores this
process may use); below ``MIN_ROWS`` rows a kernel runs on the calling thread.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Callable, Sequence
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache
from typing import Any

import numpy as np

MIN_ROWS = 40_000


def thread_count() -> int:
    """Threads for row kernels: HEXA_CHECK_THREADS, else the usable cores."""
    env = os.environ.get("HEXA_CHECK_THREADS")
    if env and env.isdigit() and int(env) > 0:
        return int(env)
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not on Linux
        return max(1, os.cpu_count() or 1)


@lru_cache(maxsize=1)
def _pool(workers: int) -> ThreadPoolExecutor:
    return ThreadPoolExecutor(max_workers=workers, thread_name_prefix="hexa-check")


# A forked child (``validate -j``'s worker processes) inherits the pool object but not its
# threads: submitting to it would wait forever. The child starts a pool of its own.
os.register_at_fork(after_in_child=_pool.cache_clear)


def run_rows(
    kernel: Callable[..., Any],
    rows_in: Sequence[np.ndarray],
    args: Sequence[Any],
    rows_out: Sequence[np.ndarray],
    restart: np.ndarray | None = None,
    min_rows: int = MIN_ROWS,
    whole_sequences: bool = False,
) -> None:
    """Call ``kernel(*rows_in, *args, *rows_out)`` over row chunks (in parallel when long).

    ``restart`` (a row flag among ``rows_in`` for sequential kernels) is set at every chunk
    start, so a warm-started sequence begins afresh there; with ``whole_sequences`` each chunk
    edge moves on to the next row that already begins a sequence (when there is one before the
    next edge), so that no sequence is cut and the results do not depend on the thread count.
    ``min_rows``: the row count below which the kernel runs on the calling thread (lower for
    kernels whose rows are costly).
    """
    n = rows_in[0].shape[0]
    workers = thread_count()
    if workers == 1 or n < min_rows:
        kernel(*rows_in, *args, *rows_out)
        return
    edges = np.linspace(0, n, workers + 1).astype(int)
    if restart is not None and whole_sequences:
        starts = np.flatnonzero(restart)
        for j in range(1, workers):
            at = starts[np.searchsorted(starts, edges[j]) :]
            if at.size and at[0] < edges[j + 1]:
                edges[j] = at[0]
        edges = np.unique(edges)
    if restart is not None:
        restart[edges[:-1]] = True
    futures = [
        _pool(workers).submit(kernel, *(a[lo:hi] for a in rows_in), *args, *(o[lo:hi] for o in rows_out))
        for lo, hi in itertools.pairwise(edges)
    ]
    for future in futures:
        future.result()


def map_concurrent(function: Callable[[Any], Any], items: Sequence[Any], at_once: int | None = None) -> list[Any]:
    """``[function(x) for x in items]``, the items on threads of their own when there are several
    items and cores (independent checks, e.g. one per stop model or per chunk of samples: their
    Python and small-kernel stretches, which run on one thread, then overlap the others' compiled
    kernels). ``at_once``: at most this many items in flight (bounds the working memory; default:
    all). The results come in the order of ``items`` and do not depend on the threads; the first
    exception raised is re-raised."""
    workers = len(items) if at_once is None else min(at_once, len(items))
    if workers < 2 or thread_count() == 1:
        return [function(x) for x in items]
    with ThreadPoolExecutor(max_workers=workers, thread_name_prefix="hexa-check-each") as pool:
        return list(pool.map(function, items))
