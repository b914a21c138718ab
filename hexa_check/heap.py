"""The process's heap: one malloc arena for every thread (set by the command line, first)."""

from __future__ import annotations

import ctypes
import sys

_M_ARENA_MAX = -8  #: glibc's mallopt parameter: the most malloc arenas


def share_one_heap() -> bool:
    """Have every thread allocate from the one main heap (glibc: a single malloc arena); True
    where that was set.

    By default each worker thread gets an arena of its own and keeps in it the blocks it frees,
    unusable by the other threads: with the stop checks' chunks on two threads, the 10-minute
    benchmark's peak RSS grew by about 90 MiB (706 against 646-654 MiB, measured). Large
    arrays dominate the allocations, so sharing costs no measurable lock time. Call it before any
    thread starts (the command line does, first: before the row kernels'
    threads of hexa_check.kinematics.threads); elsewhere than glibc on Linux it does nothing.
    """
    if not sys.platform.startswith("linux"):
        return False
    try:
        mallopt = ctypes.CDLL(None).mallopt
    except (OSError, AttributeError):  # not glibc (e.g. no mallopt): the allocator's default
        return False
    return bool(mallopt(_M_ARENA_MAX, 1))
