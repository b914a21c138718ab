"""braking/screen.py: the Hermite screen against a dense evaluation of the same cubic, and its margin.

Focused for mutation testing (``make mutation``, docs/mutation.md); moved from test_mutation_targets.py.
"""

from __future__ import annotations

import numpy as np
import pytest

from hexa_check.braking.screen import SCREEN_MARGIN_M, SCREEN_RELATIVE, hermite_minimum, needs_full_stop

THRESHOLD_M = 0.029
CLOSE = 1e-12


def _dense_hermite_min(i0: float, slope0: float, i1: float, duration: float) -> float:
    x = np.linspace(0.0, 1.0, 200_001)
    m0 = slope0 * duration
    h = (2 * x**3 - 3 * x**2 + 1) * i0 + (x**3 - 2 * x**2 + x) * m0 + (-2 * x**3 + 3 * x**2) * i1
    return float(h.min())


def test_screen_hermite_minimum_against_dense_evaluation() -> None:
    rng = np.random.default_rng(7)
    i0 = rng.uniform(0.02, 0.08, 300)
    i1 = rng.uniform(0.02, 0.08, 300)
    slope0 = rng.uniform(-2.0, 2.0, 300)
    duration = rng.uniform(0.005, 0.2, 300)
    estimate = hermite_minimum(i0, slope0, i1, duration)
    dense = np.array([_dense_hermite_min(*row) for row in zip(i0, slope0, i1, duration, strict=True)])
    np.testing.assert_allclose(estimate, dense, rtol=0, atol=1e-11)
    assert (estimate < np.minimum(i0, i1) - 1e-6).sum() > 50  # many stops dip below both ends


@pytest.mark.parametrize(
    ("i0", "slope0", "i1", "duration", "expected"),
    [
        (0.05, 0.0, 0.04, 0.1, 0.04),  # no slope: monotone, the lower end
        (0.04, 0.0, 0.05, 0.1, 0.04),
        (0.05, -1.0, 0.05, 0.1, None),  # dips inside
        (0.05, 1.0, 0.03, 0.1, 0.03),  # rising first, ends lower
        (0.05, -0.2, 0.04, 0.1, 0.04),  # qa = 6 i0 + 3 m0 - 6 i1 = 0: the linear root, at x = 1
        (0.05, 0.0, 0.05, 0.1, 0.05),  # constant
    ],
)
def test_screen_hermite_minimum_cases(
    i0: float, slope0: float, i1: float, duration: float, expected: float | None
) -> None:
    value = float(hermite_minimum(np.array([i0]), np.array([slope0]), np.array([i1]), np.array([duration]))[0])
    reference = _dense_hermite_min(i0, slope0, i1, duration)
    assert value == pytest.approx(reference, abs=1e-11)
    if expected is not None:
        assert value == pytest.approx(expected, abs=CLOSE)
    else:
        assert value < min(i0, i1) - 1e-4


def test_screen_hermite_minimum_of_a_stop_that_does_not_move() -> None:
    value = hermite_minimum(np.array([0.05]), np.array([-1.0]), np.array([0.05]), np.array([0.0]))
    assert value.tolist() == [0.05]


def test_screen_hermite_minimum_keeps_nan_ends() -> None:
    value = hermite_minimum(
        np.array([np.nan, 0.05]), np.array([0.0, 0.0]), np.array([0.05, np.nan]), np.array([0.1, 0.1])
    )
    assert np.isnan(value).all()


def test_screen_needs_full_stop_margin_is_exact() -> None:
    i0, i1 = np.array([0.06]), np.array([0.04])
    margin = SCREEN_MARGIN_M + SCREEN_RELATIVE * np.abs(i0 - i1)  # as the screen computes it, to the last bit
    assert SCREEN_MARGIN_M == 2e-3 and SCREEN_RELATIVE == 0.5
    exactly = THRESHOLD_M + margin
    assert needs_full_stop(exactly, i0, i1, THRESHOLD_M).tolist() == [False]  # "comes within": strictly below
    just_inside = THRESHOLD_M + margin - 1e-9
    just_outside = THRESHOLD_M + margin + 1e-9
    assert needs_full_stop(just_inside, i0, i1, THRESHOLD_M).tolist() == [True]
    assert needs_full_stop(just_outside, i0, i1, THRESHOLD_M).tolist() == [False]
    assert needs_full_stop(just_outside, i1, i0, THRESHOLD_M).tolist() == [False]  # |i0 - i1| either way
    same = np.array([0.05])
    assert needs_full_stop(np.array([THRESHOLD_M + SCREEN_MARGIN_M - 1e-9]), same, same, THRESHOLD_M).tolist() == [True]
    assert needs_full_stop(np.array([THRESHOLD_M + SCREEN_MARGIN_M + 1e-9]), same, same, THRESHOLD_M).tolist() == [
        False
    ]


def test_screen_needs_full_stop_for_non_finite_estimates() -> None:
    estimate = np.array([np.nan, np.inf, -np.inf, 1.0])
    ends = np.full(4, 0.05)
    assert needs_full_stop(estimate, ends, ends, THRESHOLD_M).tolist() == [True, True, True, False]
