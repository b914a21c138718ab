"""numba's BLAS check without ``scipy.linalg``: its two Cython modules, loaded by themselves.

The first time numba loads any compiled function (cached builds too) it imports its linear
algebra, which checks that SciPy's BLAS is there: ``import scipy.linalg.cython_blas``
(``numba.np.linalg.ensure_blas``). That import runs ``scipy.linalg``'s ``__init__`` first, which
imports all of ``scipy.linalg`` and, through SciPy's array-API layer, ``numpy.f2py`` and
``numpy.testing``: about 0.1 s and 9 MiB of every cold run, for nothing hexa-check's kernels use
(they call no BLAS).

:func:`install` (run on import of :mod:`hexa_check`, costs nothing by itself) puts a finder on
``sys.meta_path`` that, when numba is about to import ``numba.np.linalg``, first loads the
extension modules ``scipy.linalg.cython_blas`` and ``cython_lapack`` from their files, as the
import system would, and registers them under their names; numba's import then finds them.
``scipy.linalg`` itself is imported, whole, only when something asks for it; the finder then
binds the two modules as its attributes, as a normal import of them would have.
"""

from __future__ import annotations

import importlib.abc
import importlib.machinery
import importlib.util
import os
import sys
from collections.abc import Sequence
from types import ModuleType

_NAMES = ("scipy.linalg.cython_blas", "scipy.linalg.cython_lapack")
_TRIGGER = "numba.np.linalg"  #: imported by numba before its BLAS check (numba.core.cpu, arraymath)


def preload_cython_blas() -> bool:
    """Load SciPy's ``cython_blas`` and ``cython_lapack`` without ``scipy.linalg``.

    Returns whether both are loaded. Does nothing (False) when ``scipy.linalg`` or numba's
    linear algebra is already imported, or SciPy or those files are not found: numba then
    imports them its own way, as before.
    """
    if "scipy.linalg" in sys.modules or _TRIGGER in sys.modules:
        return all(name in sys.modules for name in _NAMES)
    try:
        spec = importlib.util.find_spec("scipy")
    except (ImportError, ValueError):
        return False
    if spec is None or not spec.submodule_search_locations:
        return False
    folder = os.path.join(next(iter(spec.submodule_search_locations)), "linalg")
    files = {}
    for name in _NAMES:
        leaf = name.rsplit(".", 1)[1]
        found = [
            os.path.join(folder, leaf + suffix)
            for suffix in importlib.machinery.EXTENSION_SUFFIXES
            if os.path.isfile(os.path.join(folder, leaf + suffix))
        ]
        if not found:
            return False
        files[name] = found[0]
    for name, path in files.items():
        if name in sys.modules:
            continue
        loader = importlib.machinery.ExtensionFileLoader(name, path)
        module_spec = importlib.util.spec_from_file_location(name, path, loader=loader)
        if module_spec is None:
            return False
        module = importlib.util.module_from_spec(module_spec)
        sys.modules[name] = module
        try:
            loader.exec_module(module)
        except Exception:  # not loadable this way: leave it to the normal import
            del sys.modules[name]
            return False
    return True


class _Finder(importlib.abc.MetaPathFinder):
    """Preloads before ``numba.np.linalg``; binds the preloaded modules into ``scipy.linalg``."""

    def find_spec(
        self, fullname: str, path: Sequence[str] | None, target: ModuleType | None = None
    ) -> importlib.machinery.ModuleSpec | None:
        if fullname == _TRIGGER:
            preload_cython_blas()
        elif fullname == "scipy.linalg":
            sys.meta_path.remove(self)  # once scipy.linalg is imported, nothing is left to do
            spec = importlib.machinery.PathFinder.find_spec(fullname, path, target)
            loader = spec.loader if spec is not None else None
            if loader is not None and hasattr(loader, "exec_module"):
                run = loader.exec_module

                def exec_module(module: ModuleType) -> None:
                    run(module)
                    for name in _NAMES:
                        if name in sys.modules and not hasattr(module, name.rsplit(".", 1)[1]):
                            setattr(module, name.rsplit(".", 1)[1], sys.modules[name])

                loader.exec_module = exec_module  # type: ignore[method-assign]  # this spec's loader only
            return spec
        return None


def install() -> None:
    """Put the finder on ``sys.meta_path`` (once), unless numba's linear algebra or scipy.linalg is loaded."""
    if _TRIGGER in sys.modules or "scipy.linalg" in sys.modules:
        return
    if not any(isinstance(finder, _Finder) for finder in sys.meta_path):
        sys.meta_path.insert(0, _Finder())
