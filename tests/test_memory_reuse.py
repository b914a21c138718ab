"""The validation reuses the stop results' arrays in place (a long programme's memory peak):
the reaction shift and the combination of stop models give what their copying forms give.

Each test compares the in-place form with the copying one, which is the reference (the form
the code had before): row by row, field by field.
"""

from __future__ import annotations

from dataclasses import fields
from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking import reaction
from hexa_check.braking.check import STOP_CLEAR, STOP_INDEX, STOP_UNCERTIFIED, BrakingResult, check_braking
from hexa_check.braking.combine import combine_stops, failing_models, verdicts
from hexa_check.braking.reaction import with_reaction
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("rows", [1, 7, 1000])
@pytest.mark.parametrize("r", [1, 3, 8, 19, 40])
def test_shift_in_place_equals_the_copy(monkeypatch: pytest.MonkeyPatch, rows: int, r: int) -> None:
    monkeypatch.setattr(reaction, "SHIFT_ROWS", rows)  # chunks shorter and longer than the shift
    rng = np.random.default_rng(r * 31 + rows)
    for shape in [(20,), (20, 6), (1,), (2, 6)]:
        values = rng.normal(size=shape)
        values.flat[0] = np.nan
        expected = reaction._ahead(values, r)
        shifted = reaction._shift_ahead(values.copy(), r)
        np.testing.assert_array_equal(shifted, expected)
    flags = rng.random(20) < 0.5
    np.testing.assert_array_equal(reaction._shift_ahead(flags.copy(), r), reaction._ahead(flags, r))


def _random_result(model: str, n: int, rng: np.random.Generator) -> BrakingResult:
    index = rng.uniform(0.02, 0.06, n)
    index[rng.random(n) < 0.1] = np.nan
    bound = index - rng.uniform(0.0, 0.01, n)
    bound[rng.random(n) < 0.1] = -np.inf
    bound[rng.random(n) < 0.05] = np.nan
    return BrakingResult(
        model=model,
        duration_s=rng.uniform(0, 0.2, n),
        end_joints=rng.normal(size=(n, 6)),
        end_poses=rng.normal(size=(n, 6)),
        end_index=rng.uniform(0.02, 0.06, n),
        index_min=index,
        index_min_time_s=rng.uniform(0, 0.2, n),
        evaluated=rng.random(n) < 0.5,
        reason=rng.choice([STOP_CLEAR, STOP_INDEX, STOP_UNCERTIFIED], n).astype(np.int8),
        distance_m=rng.uniform(0, 0.01, n),
        joint_travel_rad=rng.uniform(0, 0.1, n),
        index_bound=bound,
        stop_start=rng.integers(0, n, n),
    )


@pytest.mark.parametrize("models", [2, 3])
def test_combining_in_place_equals_the_copy(models: int) -> None:
    rng = np.random.default_rng(models)
    results = [_random_result(f"m{k}", 200, rng) for k in range(models)]
    copies = [
        BrakingResult(**{f.name: np.copy(getattr(r, f.name)) if f.name != "model" else r.model for f in fields(r)})
        for r in results
    ]
    expected, choice = combine_stops(copies)
    kept = verdicts(results)
    combined, choice_in_place = combine_stops(results, consume=True)
    np.testing.assert_array_equal(choice_in_place, choice)
    for f in fields(expected):
        np.testing.assert_array_equal(getattr(combined, f.name), getattr(expected, f.name), err_msg=f.name)
    # the proven bound is every model's lowest (NaN: not proven, stays NaN)
    with np.errstate(invalid="ignore"):
        lowest = np.min(np.stack([c.index_bound for c in copies]), axis=0)
    np.testing.assert_array_equal(combined.index_bound, lowest)
    # the verdicts taken before combining name the same failing models as the results did
    for start in range(0, 200, 17):
        assert failing_models(kept, start, start + 5) == failing_models(copies, start, start + 5)


def test_reaction_in_place_equals_the_copy_on_a_programme() -> None:
    robot = load_robot("hexa")
    samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml"))
    threshold = robot.stop_threshold_m
    for r in (1, 5):
        expected = with_reaction(check_braking(samples), samples, threshold, r)
        consumed = with_reaction(check_braking(samples), samples, threshold, r, consume=True)
        for f in fields(expected):
            a, b = getattr(consumed, f.name), getattr(expected, f.name)
            if isinstance(b, np.ndarray):
                np.testing.assert_array_equal(a, b, err_msg=f.name)
            else:
                assert a == b, f.name
        # travel from the trip pose, against the literal (N, k) forms
        literal = np.linalg.norm(consumed.end_poses[:, :3] - samples.poses[:, :3], axis=1)
        np.testing.assert_allclose(consumed.distance_m, literal, rtol=1e-12, atol=0)
        travel = np.abs(consumed.end_joints - samples.joints).max(axis=1)
        np.testing.assert_array_equal(consumed.joint_travel_rad, travel)


def test_the_checked_stops_keep_no_standstill_joints_and_their_travel_is_the_literal_one() -> None:
    """check_samples drops each model's (N, 6) standstill joints once the reaction time is applied
    (the travel from the trip pose is their only reader); the combined result's joint travel is
    still the literal max |standstill joints of the stop begun r samples later - trip joints|
    of the worst model per sample."""
    from hexa_check.check import validate_trajectory

    robot = load_robot("hexa")
    trajectory = load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml")
    result = validate_trajectory(robot, trajectory)
    assert result.braking is not None and result.sampled is not None
    assert result.braking.end_joints is None
    samples = result.sampled
    r = result.policy.reaction_samples if result.policy is not None else 0
    assert r >= 1
    per_model = [
        with_reaction(check_braking(samples, m), samples, robot.stop_threshold_m, r) for m in ("path", "independent")
    ]
    combined, choice = combine_stops(per_model)
    assert combined.end_joints is not None
    literal = np.abs(combined.end_joints - samples.joints).max(axis=1)
    np.testing.assert_array_equal(result.braking.joint_travel_rad, literal)
    assert (choice == 0).any() and (choice == 1).any()  # both models decide some samples
