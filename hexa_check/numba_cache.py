"""Where numba caches compiled kernels: a folder versioned by the kernels' sources.

Numba keys a cached build on the source file of the function it compiles, but an ``inline``
helper (``leg``, ``gramian``, ``FAST`` ...) lives in another file, and its code ends up inside its
callers' builds: a change of ``leg_ik.py`` left ``direct_kernel``'s cached build stale.
:func:`ensure_cache_dir` (run on import of :mod:`hexa_check`, before numba is imported) therefore
points ``NUMBA_CACHE_DIR`` at ``<base>/hexa-check-<hash>``, where the hash covers the source of every
module in :data:`KERNEL_MODULES`: a change of any kernel source starts a fresh cache.

The base is the folder the user set in ``NUMBA_CACHE_DIR``, else ``__pycache__/numba`` next to the
package, else the user's cache (``~/.cache/numba``), else a private folder under the temp dir (a
read-only install without HOME got "cannot cache function '_rotation': no locator available").
"""

from __future__ import annotations

import hashlib
import os
import sys
import tempfile
from pathlib import Path

_PACKAGE = Path(__file__).parent

#: every module (relative to the package) that numba compiles or inlines code from; a test checks
#: that it names each module that uses numba
KERNEL_MODULES = (
    "braking/closed_form.py",
    "braking/path_pieces.py",
    "braking/path_profile.py",
    "braking/path_refine.py",
    "braking/path_stop.py",
    "braking/windows.py",
    "kinematics/bounds_kernel.py",
    "kinematics/derivative_kernels.py",
    "kinematics/direct_kernel.py",
    "kinematics/eigen3.py",
    "kinematics/gramian.py",
    "kinematics/index_kernels.py",
    "kinematics/jit.py",
    "kinematics/leg_ik.py",
    "kinematics/limit_kernels.py",
    "kinematics/pus_bounds_kernel.py",
    "kinematics/pus_direct_kernel.py",
    "kinematics/pus_kernels.py",
    "kinematics/status.py",
    "kinematics/ups_bounds_kernel.py",
    "kinematics/ups_direct_kernel.py",
    "kinematics/ups_kernels.py",
    "timing/compiled.py",
)


def kernel_version(package: Path = _PACKAGE) -> str:
    """A hash (16 hex digits) of the names and sources of :data:`KERNEL_MODULES` under ``package``."""
    digest = hashlib.sha256()
    for name in KERNEL_MODULES:
        digest.update(name.encode() + b"\0")
        try:
            digest.update((package / name).read_bytes())
        except OSError:
            digest.update(b"\0missing\0")
        digest.update(b"\0")
    return digest.hexdigest()[:16]


def _writable_folder(folder: Path) -> bool:
    """Whether ``folder`` exists and is writable, or could be created (its nearest existing parent is)."""
    for candidate in (folder, *folder.parents):
        if candidate.exists():
            return candidate.is_dir() and os.access(candidate, os.W_OK | os.X_OK)
    return False


def _temp_folder() -> str:
    """A private folder under the temp dir (owned by this user), created if need be."""
    folder = os.path.join(tempfile.gettempdir(), f"hexa-check-numba-{os.getuid() if hasattr(os, 'getuid') else 0}")
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
        if not os.access(folder, os.W_OK) or os.stat(folder).st_uid != os.getuid():
            raise PermissionError(folder)
    except OSError:
        folder = tempfile.mkdtemp(prefix="hexa-check-numba-")
    return folder


def ensure_cache_dir() -> str | None:
    """Set ``NUMBA_CACHE_DIR`` to the versioned cache folder; return it (None when already set so)."""
    version = f"hexa-check-{kernel_version()}"
    current = os.environ.get("NUMBA_CACHE_DIR")
    if current and Path(current).name == version:  # set by this function (a worker process)
        return None
    if current:
        base = current
    elif _writable_folder(_PACKAGE / "__pycache__" / "numba"):
        base = str(_PACKAGE / "__pycache__" / "numba")
    else:
        home = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        if home.startswith(os.sep) and _writable_folder(Path(home) / "numba"):
            base = os.path.join(home, "numba")
        else:
            base = _temp_folder()
    folder = os.path.join(base, version)
    os.environ["NUMBA_CACHE_DIR"] = folder
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba already imported: tell it too
        config.CACHE_DIR = folder  # type: ignore[attr-defined]  # a ModuleType has no declared attributes
    return folder
