"""Checking arrays of poses at the API boundary."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.errors import HexaCheckError


def as_pose_array(poses: ArrayLike) -> NDArray[np.float64]:
    """Poses as a C-contiguous float64 array of shape (N, 6); a single pose (6,) becomes (1, 6)."""
    array = np.ascontiguousarray(poses, dtype=np.float64)
    if array.ndim == 1:
        array = array.reshape(1, -1)
    if array.ndim != 2 or array.shape[1] != 6:
        raise HexaCheckError(f"poses: expected shape (N, 6) [m, rad], got {np.shape(poses)}")
    return array
