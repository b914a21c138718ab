"""braking/closed_form.py: the constant-jerk phase helper and the special states against Ruckig.

Focused for mutation testing (``make mutation``, docs/mutation.md); moved from test_mutation_targets.py
(the other closed-form tests are in tests/test_braking.py).
"""

from __future__ import annotations

import numpy as np
import pytest


@pytest.mark.parametrize(
    ("v", "a", "j", "t"),
    [
        (1.0, -2.0, 0.0, 1.0),  # constant deceleration through v = 0 at t = 0.5: a turning point
        (-1.0, 2.0, 0.0, 1.0),
        (1.0, -2.0, 0.0, 0.4),  # stops before the turning point
        (0.5, 0.0, 0.0, 1.0),  # constant velocity
        (0.3, 1.0, -8.0, 1.0),  # jerk phase with two turning points
        (-0.2, -0.5, 6.0, 0.9),
        (0.0, 0.0, 3.0, 0.5),
        (2.0, -1.0, 2.0, 0.2),  # no turning point inside
    ],
)
def test_closed_form_phase_tracks_the_farthest_points(v: float, a: float, j: float, t: float) -> None:
    from hexa_check.braking.closed_form import _phase

    tau = np.linspace(0.0, t, 400_001)
    x = 0.1 + v * tau + 0.5 * a * tau**2 + j * tau**3 / 6.0
    start_low, start_high = 0.1, 0.1
    x_end, v_end, a_end, low, high = _phase(0.1, v, a, j, t, start_low, start_high)
    assert x_end == pytest.approx(x[-1], abs=1e-12)
    assert v_end == pytest.approx(v + a * t + 0.5 * j * t * t, abs=1e-12)
    assert a_end == pytest.approx(a + j * t, abs=1e-12)
    assert low == pytest.approx(min(start_low, x.min()), abs=1e-9)
    assert high == pytest.approx(max(start_high, x.max()), abs=1e-9)


def test_closed_form_phase_keeps_earlier_extremes() -> None:
    from hexa_check.braking.closed_form import _phase

    _, _, _, low, high = _phase(0.0, 1.0, -2.0, 0.0, 1.0, -5.0, 7.0)
    assert (low, high) == (-5.0, 7.0)


def _ruckig_axis_stops(v0: np.ndarray, a0: np.ndarray, a_max: np.ndarray, j_max: np.ndarray) -> tuple[np.ndarray, ...]:
    """Ruckig's per-axis stop (velocity interface, Synchronization.No): durations, ends, extrema, each (N, 6)."""
    from hexa_check.braking.ruckig_stop import RuckigStopper
    from hexa_check.robot.model import AxisLimits

    stopper = RuckigStopper(AxisLimits(np.full(6, 1e3), a_max, j_max), "independent")
    rows = [stopper.calculate(np.zeros(6), v, a) for v, a in zip(v0, a0, strict=True)]
    return (
        np.array([t.independent_min_durations for t in rows]),
        np.array([t.at_time(t.duration)[0] for t in rows]),
        np.array([[e.min for e in t.position_extrema] for t in rows]),
        np.array([[e.max for e in t.position_extrema] for t in rows]),
    )


@pytest.mark.parametrize(
    ("a_max", "j_max", "states"),
    [
        # exact special states: at rest in velocity or acceleration, and unit values
        (62.8, 2094.0, [(1.0, 0.0), (0.0, 1.0), (0.0, -1.0), (-1.0, 0.0), (1.0, 1.0), (0.0, 0.0)]),
        # acceleration limits below 1 rad/s^2: a0 between a_max and 1 needs the brake pre-phase
        (0.5, 2.0, [(0.3, 0.7), (-0.3, 0.7), (0.3, -0.7), (0.0, 0.9), (2.0, 0.6), (-0.05, -0.55)]),
    ],
)
def test_closed_form_special_states_equal_ruckig(a_max: float, j_max: float, states: list[tuple[float, float]]) -> None:
    from hexa_check.braking.closed_form import independent_stops

    v0 = np.array([[v for v, _ in states]])
    a0 = np.array([[a for _, a in states]])
    limits = np.full(6, a_max), np.full(6, j_max)
    got = independent_stops(v0, a0, *limits)
    expected = _ruckig_axis_stops(v0, a0, *limits)
    for mine, reference in zip(got, expected, strict=True):
        np.testing.assert_allclose(mine, reference, rtol=0, atol=1e-10)
    assert got[0][0, 0] > 0.0 if states[0] != (0.0, 0.0) else got[0][0, 0] == 0.0
