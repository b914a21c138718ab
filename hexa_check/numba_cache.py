"""Where numba caches compiled kernels: next to the package, else the user's cache, else a temp folder.

Numba looks for a writable ``__pycache__`` beside the sources, then ``~/.cache``; a user who can
write neither (a read-only install, no HOME) got "cannot cache function '_rotation': no locator
available" from every command. :func:`ensure_cache_dir` (run on import of :mod:`hexa_check`, before
numba is imported) then points ``NUMBA_CACHE_DIR`` at a private folder under the temp dir.
"""

from __future__ import annotations

import os
import sys
import tempfile
from pathlib import Path

_KERNEL_FOLDER = Path(__file__).parent / "kinematics"  #: where the first cached kernel lives


def _writable_folder(folder: Path) -> bool:
    """Whether ``folder`` exists and is writable, or could be created (its nearest existing parent is)."""
    for candidate in (folder, *folder.parents):
        if candidate.exists():
            return candidate.is_dir() and os.access(candidate, os.W_OK | os.X_OK)
    return False


def ensure_cache_dir() -> str | None:
    """Set ``NUMBA_CACHE_DIR`` when numba would find no writable cache; return the folder chosen (or None)."""
    if os.environ.get("NUMBA_CACHE_DIR"):
        return None
    if _writable_folder(_KERNEL_FOLDER / "__pycache__"):
        return None
    home = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    if home.startswith(os.sep) and _writable_folder(Path(home) / "numba"):
        return None
    folder = os.path.join(tempfile.gettempdir(), f"hexa-check-numba-{os.getuid() if hasattr(os, 'getuid') else 0}")
    try:
        os.makedirs(folder, mode=0o700, exist_ok=True)
        if not os.access(folder, os.W_OK) or os.stat(folder).st_uid != os.getuid():
            raise PermissionError(folder)
    except OSError:
        folder = tempfile.mkdtemp(prefix="hexa-check-numba-")
    os.environ["NUMBA_CACHE_DIR"] = folder
    config = sys.modules.get("numba.core.config")
    if config is not None:  # numba already imported: tell it too
        config.CACHE_DIR = folder  # type: ignore[attr-defined]  # a ModuleType has no declared attributes
    return folder
