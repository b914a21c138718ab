"""true_runs against a plain loop over the mask."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from hexa_check.runs import true_runs


def _loop(mask: list[bool]) -> list[tuple[int, int]]:
    runs, start = [], None
    for k, value in enumerate([*mask, False]):
        if value and start is None:
            start = k
        elif not value and start is not None:
            runs.append((start, k))
            start = None
    return runs


@given(st.lists(st.booleans(), max_size=60))
def test_runs_match_a_plain_loop(mask: list[bool]) -> None:
    assert true_runs(np.array(mask, dtype=np.bool_)) == _loop(mask)


def test_edges() -> None:
    assert true_runs(np.zeros(0, dtype=np.bool_)) == []
    assert true_runs(np.array([True, True, False, True])) == [(0, 2), (3, 4)]
