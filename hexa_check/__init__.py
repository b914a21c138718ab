"""hexa-check: offline trajectory validator for parallel robots (Hexa, Gough-Stewart hexapods, linear Hexas).

Public API (SI units: m, rad, s; docs/api.md)::

    import hexa_check
    robot = hexa_check.load_robot("hexa")            # or a path to a robot file
    I = hexa_check.singularity_index(robot, poses)   # poses (N, 6) -> I (N,) [m]
    result = hexa_check.validate("prog.yaml")        # TrajectoryResult: status, findings, ...
    hexa_check.as_dict(result)                       # plain data (the JSON report's entry)

Also ``load_trajectory``, ``sample``, ``escape_from``, ``simulate``, ``as_arrays`` (hexa_check.api).

Heavy modules (numba kernels, Pinocchio, TOPP-RA) load on first use, not on import.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from hexa_check.version import __version__ as __version__

if TYPE_CHECKING:
    import numpy as np
    from numpy.typing import ArrayLike, NDArray

    from hexa_check.robot.model import Robot

__all__ = [
    "__version__",
    "as_arrays",
    "as_dict",
    "escape_from",
    "load_robot",
    "load_trajectory",
    "sample",
    "simulate",
    "singularity_index",
    "validate",
]
#: the names hexa_check.api defines
_API = ("as_arrays", "as_dict", "escape_from", "load_trajectory", "sample", "simulate", "validate")


def _numba_cache() -> None:
    from hexa_check.numba_blas import install
    from hexa_check.numba_cache import ensure_cache_dir

    ensure_cache_dir()  # a read-only install without HOME still runs (cache under the temp dir)
    install()  # numba's BLAS check without importing all of scipy.linalg (numba_blas.py)


_numba_cache()


def load_robot(name_or_path: str) -> "Robot":
    """A built-in robot by name (``"hexa"``) or a robot YAML file by path."""
    from hexa_check.robot.loader import load_robot as _load

    return _load(name_or_path)


def singularity_index(robot: "Robot", poses: "ArrayLike") -> "NDArray[np.float64]":
    """I = sqrt(lambda_min) [m], shape (N,), at SI poses [x y z roll pitch yaw] of shape (N, 6).

    NaN where a pose is unreachable; 0 at a translational singularity.
    """
    from hexa_check.index.measure import singularity_index as _index

    return _index(robot, poses)


def __getattr__(name: str) -> Any:
    if name in _API:  # imported on first use: `import hexa_check` stays light
        from hexa_check import api

        return getattr(api, name)
    raise AttributeError(f"module 'hexa_check' has no attribute {name!r}")
