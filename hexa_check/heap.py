"""How this process takes memory from the system: set by the command line first, before numpy
is imported and before any worker thread starts (measured on the 10-minute benchmark, 2 cores in
a virtual machine; README, "Benchmarks").

- **Small pages for numpy's arrays.** numpy asks Linux for transparent huge pages (2 MiB) for
  every array of 4 MiB and more. Where the system grants them on request ("madvise"), each first
  touch of such an array faults in, zeroes and possibly compacts 2 MiB at once: the benchmark
  spent 2-6 s of system time there in a 9-15 s run (sampling 2.4 s instead of 0.55 s, the path
  stop model 4.5 s instead of 1.6 s). ``NUMPY_MADVISE_HUGEPAGE=0`` (numpy's documented switch,
  read when numpy is imported) keeps ordinary pages; a value the user set is kept.
- **One malloc arena.** Each worker thread otherwise allocates from an arena of its own and keeps
  there the blocks it frees, unusable by the other threads: with the stop checks' chunks on two
  threads the benchmark's peak RSS grew by about 90 MiB (706 against 646-654 MiB).
"""

from __future__ import annotations

import ctypes
import os
import sys

_M_ARENA_MAX = -8  #: glibc's mallopt parameter: the most malloc arenas


def tune_process_memory() -> tuple[bool, bool]:
    """Both settings of this module; whether each was applied (small pages, one arena)."""
    return prefer_small_pages(), share_one_heap()


def prefer_small_pages() -> bool:
    """Ordinary pages for numpy's large arrays (``NUMPY_MADVISE_HUGEPAGE=0`` unless the user set
    it); False where numpy is imported already (the flag is read at its import) or the user chose."""
    if "numpy" in sys.modules or "NUMPY_MADVISE_HUGEPAGE" in os.environ:
        return False
    os.environ["NUMPY_MADVISE_HUGEPAGE"] = "0"
    return True


def share_one_heap() -> bool:
    """Have every thread allocate from the one main heap (glibc: a single malloc arena); True
    where that was set. Large arrays dominate the allocations, so sharing costs no measurable
    lock time. Elsewhere than glibc on Linux it does nothing."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):  # not glibc (e.g. no mallopt): the allocator's default
        return False
    return bool(mallopt(_M_ARENA_MAX, 1))
