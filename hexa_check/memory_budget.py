"""How many samples one file may hold, so that ``--jobs`` files at once stay inside the machine's memory.

The peak of a validation grows with its sample count: measured with ``/usr/bin/time`` on safe
programmes, 295 MB for 200,000 samples and 606 MB for 800,000 (518 bytes per sample above about
190 MB); the budget counts :data:`BYTES_PER_SAMPLE` (findings, escapes and stops on top) plus
:data:`BASE_BYTES` per process. The run's budget is half the physical memory, or
``HEXA_CHECK_MAX_MEMORY_MB``; each of the ``jobs`` processes gets its share, and a file whose
sample count (known before any sample is computed) does not fit is refused with a message that
says so.
"""

from __future__ import annotations

import os

from hexa_check.errors import InputError

BYTES_PER_SAMPLE = 1200  #: peak memory per sample [bytes] (518 measured on a safe programme, x2.3 margin)
BASE_BYTES = 250 * 2**20  #: peak memory of a process before its first sample [bytes]
ENV = "HEXA_CHECK_MAX_MEMORY_MB"  #: the run's memory budget [MiB], overriding half the physical memory

_jobs = 1  #: processes working at once in this run (set in each worker)


def set_jobs(jobs: int) -> None:
    """Tell this process how many files are checked at once (the budget is shared)."""
    global _jobs
    _jobs = max(1, int(jobs))


def budget_bytes() -> int:
    """The memory budget of the whole run [bytes]."""
    value = os.environ.get(ENV, "").strip()
    if value:
        try:
            return max(1, int(float(value) * 2**20))
        except ValueError:
            raise InputError(f"{ENV}={value!r}: expected a number of MiB") from None
    try:
        return int(os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")) // 2
    except (ValueError, OSError, AttributeError):  # pragma: no cover - no sysconf
        return 4 * 2**30


def max_samples_per_file() -> int:
    """The most samples one file may have with this run's jobs and budget."""
    share = budget_bytes() // _jobs
    return max(0, (share - BASE_BYTES) // BYTES_PER_SAMPLE)


def check_sample_count(count: float, rate_hz: float, file: str | None, line: int | None) -> None:
    """Raise :class:`InputError` before sampling when ``count`` samples would not fit this file's share."""
    limit = max_samples_per_file()
    if count <= limit:
        return
    need = BASE_BYTES + count * BYTES_PER_SAMPLE
    budget = budget_bytes()
    jobs = f"with {_jobs} files checked at once (--jobs) " if _jobs > 1 else ""
    raise InputError(
        f"{count:.3g} samples at {rate_hz:g} Hz need about {need / 2**30:.1f} GiB; {jobs}one file may use "
        f"{budget // _jobs / 2**30:.1f} GiB of the {budget / 2**30:.1f} GiB budget ({ENV}): expected at most "
        f"{limit:,} samples (split the programme, lower --rate{' or --jobs' if _jobs > 1 else ''})",
        file,
        line,
    )
