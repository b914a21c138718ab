"""Maximal runs of True in a boolean mask: unsafe segments, torque spans."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray


def true_runs(mask: NDArray[np.bool_]) -> list[tuple[int, int]]:
    """[start, stop) index ranges of the maximal runs of True in the 1-D ``mask``."""
    padded = np.concatenate([[False], np.asarray(mask, dtype=np.bool_), [False]]).astype(np.int8)
    edges = np.flatnonzero(np.diff(padded))
    return list(zip(edges[::2].tolist(), edges[1::2].tolist(), strict=True))
