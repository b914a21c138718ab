"""How every compiled kernel is built: numba's ``njit`` with cached builds and a few fast-math licences.

``kernel`` makes a top-level kernel (releases the GIL, so row chunks run on several threads);
``inline`` a helper that numba inlines into its callers at the IR level. An inlined helper's code
ends up in the caller's cached build, which numba keys on the caller's file only:
:mod:`hexa_check.numba_cache` therefore versions the cache folder by a hash of every kernel
module's source, so a change in a helper's file invalidates the builds that inline it.
"""

from __future__ import annotations

from numba import njit

# Floating-point licences: fused multiply-add, reciprocals and reassociation only. NaN and
# infinity keep their IEEE meaning (no "nnan"/"ninf"), so the fail-closed checks stay real.
FAST = {"contract", "arcp", "reassoc"}


def kernel(func):
    """A compiled kernel; it releases the GIL, so row chunks can run on several threads."""
    return njit(cache=True, error_model="numpy", fastmath=FAST, nogil=True)(func)


def inline(func):
    """A helper numba inlines into its compiled callers (always)."""
    return njit(cache=True, error_model="numpy", fastmath=FAST, inline="always")(func)
