"""Braking: the closed-form stop against Ruckig and docs/domain.md, Ruckig stops sampled, the screen.

References: Ruckig's velocity interface with ``Synchronization.No`` (the fastest per-axis stop),
docs/domain.md's 1-DOF formula for a0 = 0, v0 >= a_max^2 / j_max, and ``--exhaustive`` (every stop
followed cycle by cycle) for the screen.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.errors import SolverError
from hexa_check.robot.loader import load_robot
from hexa_check.validation import ValidationOptions, validate_file

CLOSE = 1e-12
STATES_PER_KIND = 100  #: rows of 6 axis states each: 600 axis states per kind
ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "trajectories").glob("*.yaml"))


@pytest.fixture(scope="module")
def limits():  # type: ignore[no-untyped-def]
    """The built-in robot's braking limits (acceleration, jerk per joint)."""
    return load_robot("hexa").braking_limits


def _states(kind: str, a_max: float, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(v0, a0), each (STATES_PER_KIND, 6) [rad/s, rad/s^2], of one kind, fixed seed."""
    rng = np.random.default_rng(seed)
    shape = (STATES_PER_KIND, 6)
    v0 = rng.uniform(-4.0, 4.0, shape)
    a0 = rng.uniform(-a_max, a_max, shape)
    if kind == "a0_zero":
        a0[:] = 0.0
    elif kind == "v0_zero":
        v0[:] = 0.0
    elif kind == "a0_beyond":
        a0 = rng.uniform(1.01 * a_max, 2.0 * a_max, shape) * rng.choice([-1.0, 1.0], shape)
    elif kind == "small":  # short stops that never reach the acceleration plateau
        v0 = rng.uniform(-0.05, 0.05, shape)
        a0 = rng.uniform(-0.3 * a_max, 0.3 * a_max, shape)
    return v0, a0


def _ruckig_stops(limits, v0: np.ndarray, a0: np.ndarray) -> tuple[np.ndarray, ...]:  # type: ignore[no-untyped-def]
    """Ruckig's per-axis durations, end displacements and (min, max) excursions, each (N, 6)."""
    stopper = RuckigStopper(limits, "independent")
    n = v0.shape[0]
    duration, displacement, low, high = (np.empty((n, 6)) for _ in range(4))
    for k in range(n):
        traj = stopper.calculate(np.zeros(6), v0[k], a0[k])
        duration[k] = traj.independent_min_durations
        displacement[k] = traj.at_time(traj.duration)[0]
        low[k] = [e.min for e in traj.position_extrema]
        high[k] = [e.max for e in traj.position_extrema]
    return duration, displacement, low, high


def _compare(limits, kind: str, seed: int) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Largest |closed form - Ruckig| of duration [s], displacement and both position extrema [rad]."""
    v0, a0 = _states(kind, float(limits.acceleration[0]), seed)
    duration, displacement, low, high = independent_stops(v0, a0, limits.acceleration, limits.jerk)
    r_duration, r_displacement, r_low, r_high = _ruckig_stops(limits, v0, a0)
    return {
        "duration": float(np.abs(duration - r_duration).max()),
        "displacement": float(np.abs(displacement - r_displacement).max()),
        "low": float(np.abs(low - r_low).max()),
        "high": float(np.abs(high - r_high).max()),
    }


@pytest.mark.parametrize(("kind", "seed"), [("general", 1), ("a0_zero", 2), ("v0_zero", 3), ("small", 4)])
def test_closed_form_equals_ruckig_within_limits(limits, kind: str, seed: int) -> None:  # type: ignore[no-untyped-def]
    errors = _compare(limits, kind, seed)
    assert errors == pytest.approx(dict.fromkeys(errors, 0.0), abs=CLOSE), errors


def test_closed_form_equals_ruckig_beyond_acceleration_limit(limits) -> None:  # type: ignore[no-untyped-def]
    """|a0| > a_max: Ruckig first brings the acceleration back inside (its brake pre-phase)."""
    errors = _compare(limits, "a0_beyond", 5)
    assert errors == pytest.approx(dict.fromkeys(errors, 0.0), abs=CLOSE), errors


def test_closed_form_decelerating_beyond_limit_single_state(limits) -> None:  # type: ignore[no-untyped-def]
    """Minimal case: v0 = 3 rad/s, a0 = -1.5 a_max (decelerating harder than the limit).

    The optimal stop jerks at +j_max up to -a_max (15 ms), holds -a_max, then jerks back to 0:
    0.058996 s, 0.064346 rad (Ruckig). Worked by hand: t_b = 0.5 a_max / j_max = 0.015 s,
    v after it = 3 - 1.5 a_max t_b + j_max t_b^2 / 2 = 1.8219 rad/s, plateau (1.8219 - a_max^2 /
    (2 j_max)) / a_max = 0.013996 s, last phase a_max / j_max = 0.03 s.
    """
    a_max, j_max = float(limits.acceleration[0]), float(limits.jerk[0])
    v0, a0 = 3.0, -1.5 * a_max
    t_b = 0.5 * a_max / j_max
    v_b = v0 + a0 * t_b + 0.5 * j_max * t_b**2
    t_plateau = (v_b - 0.5 * a_max**2 / j_max) / a_max
    expected_duration = t_b + t_plateau + a_max / j_max
    v_row, a_row = np.full((1, 6), v0), np.full((1, 6), a0)
    duration, displacement, _, _ = independent_stops(v_row, a_row, limits.acceleration, limits.jerk)
    traj = RuckigStopper(limits).calculate(np.zeros(6), np.full(6, v0), np.full(6, a0))
    assert traj.duration == pytest.approx(expected_duration, abs=CLOSE)
    assert traj.duration == pytest.approx(0.058996, abs=1e-6)
    assert duration[0, 0] == pytest.approx(expected_duration, abs=CLOSE)
    assert displacement[0, 0] == pytest.approx(traj.at_time(traj.duration)[0][0], abs=CLOSE)


def test_closed_form_matches_domain_formula(limits) -> None:  # type: ignore[no-untyped-def]
    """a0 = 0, v0 >= a_max^2 / j_max: T = v0/a_max + a_max/j_max, x = (v0/2) T (docs/domain.md)."""
    a_max, j_max = limits.acceleration, limits.jerk
    v_min = float((a_max**2 / j_max).max())
    rng = np.random.default_rng(6)
    v0 = np.concatenate([[v_min] * 6, v_min + rng.uniform(0.0, 6.0, 594)]).reshape(-1, 6)
    v0 *= rng.choice([-1.0, 1.0], v0.shape)  # a stop in either direction
    speed = np.abs(v0)
    expected_t = speed / a_max + a_max / j_max
    expected_x = np.sign(v0) * 0.5 * speed * expected_t
    duration, displacement, low, high = independent_stops(v0, np.zeros_like(v0), a_max, j_max)
    np.testing.assert_allclose(duration, expected_t, rtol=0, atol=CLOSE)
    np.testing.assert_allclose(displacement, expected_x, rtol=0, atol=CLOSE)
    np.testing.assert_allclose(np.where(v0 > 0, high, low), expected_x, rtol=0, atol=CLOSE)  # monotone stop
    np.testing.assert_allclose(np.where(v0 > 0, low, high), 0.0, rtol=0, atol=CLOSE)
    r_duration, r_displacement, _, _ = _ruckig_stops(limits, v0, np.zeros_like(v0))
    np.testing.assert_allclose(r_duration, expected_t, rtol=0, atol=CLOSE)
    np.testing.assert_allclose(r_displacement, expected_x, rtol=0, atol=CLOSE)


@pytest.mark.parametrize("model", ["independent", "phase"])
def test_ruckig_stop_samples_equal_at_time_and_end_at_rest(limits, model: str) -> None:  # type: ignore[no-untyped-def]
    a_max, j_max = float(limits.acceleration[0]), float(limits.jerk[0])
    period = 1e-3
    stopper = RuckigStopper(limits, model)
    rng = np.random.default_rng(7)
    worst = 0.0
    for k in range(120):
        q = rng.uniform(-0.5, 1.5, 6)
        qd = rng.uniform(-3.0, 3.0, 6)
        qdd = rng.uniform(-1.5 * a_max, 1.5 * a_max, 6)  # includes brake pre-phases
        if k % 4 == 0:
            qdd[:] = 0.0
        path = stopper.stop(q, qd, qdd, period)
        traj = stopper.calculate(q, qd, qdd)
        assert path.duration_s == pytest.approx(traj.duration, abs=CLOSE)
        assert path.times[0] == 0.0
        assert path.times[-1] == pytest.approx(traj.duration, abs=CLOSE)
        assert np.diff(path.times).max() <= period + 1e-12
        assert path.joints.shape == (path.times.size, 6)
        reference = np.array([traj.at_time(float(t))[0] for t in path.times])
        worst = max(worst, float(np.abs(path.joints - reference).max()))
        np.testing.assert_allclose(path.joints[0], q, rtol=0, atol=CLOSE)
        # at rest at the end: zero velocity and acceleration, and the last interval h moves at most
        # j_max h^3 / 6 (a = 0 at the end and |jerk| <= j_max), i.e. a finite-difference velocity ~0
        _, end_velocity, end_acceleration = traj.at_time(traj.duration)
        assert np.abs(end_velocity).max() < 1e-9
        assert np.abs(end_acceleration).max() < 1e-9
        h = path.times[-1] - path.times[-2]
        step = np.abs(path.joints[-1] - path.joints[-2]).max()
        assert step <= j_max * h**3 / 6 + 1e-14
        assert step / h < 4e-4  # [rad/s], against |qd| up to 3 rad/s at the trip
    assert worst < CLOSE


def test_ruckig_failure_is_a_solver_error(limits) -> None:  # type: ignore[no-untyped-def]
    """A stop Ruckig cannot compute raises SolverError (a HexaCheckError), whatever Ruckig returns.

    qdd = 48321.55 rad/s^2 is the state sampled next to the reach boundary of a z move to 900 mm
    at 400 mm/s (test_validate.py): the brake pre-phase alone lasts 23 s and the stop exceeds
    Ruckig's duration limit (its C++ result -101, which the Python enum of ruckig 0.19.4 lacks).
    """
    stopper = RuckigStopper(limits)
    with pytest.raises(SolverError, match="Ruckig could not compute a stop"):
        stopper.calculate(np.full(6, 1.695), np.full(6, 37.29), np.full(6, 48321.55))


# --- the screen against following every stop ----------------------------------------------------

HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
APPROACH = "[32.1, -24.0, 383.6, 6.3, -1.5, 24.7]"
APPROACH_TO = "[-35.6, -43.6, 461.1, -23.1, -15.9, 15.2]"
#: name -> (start pose, segments); speeds 50..400 mm/s, several pass close to 0.029 m
CONSTRUCTED = {
    "z_cross_50": ("[0, 0, 400, 0, 0, 0]", ["linear: {to: [0, 0, 200, 0, 0, 0], speed: 50}"]),
    "z_skim_300": (
        "[0, 0, 400, 0, 0, 0]",
        [
            "linear: {to: [0, 0, 218, 0, 0, 0], speed: 300}",
            "dwell: 0.1",
            "linear: {to: [0, 0, 400, 0, 0, 0], speed: 400}",
        ],
    ),
    "z_skim_80": ("[0, 0, 400, 0, 0, 0]", ["linear: {to: [0, 0, 218, 0, 0, 0], speed: 80}"]),
    "roll_pitch_150": (
        "[0, 0, 420, 0, 0, 0]",
        [
            "linear: {to: [0, 0, 420, 18, 14, 0], speed: 150, angular_speed: 40}",
            "dwell: 0.1",
            "linear: {to: [0, 0, 420, 0, 0, 0], speed: 150, angular_speed: 60}",
        ],
    ),
    "approach_200": (APPROACH, [f"linear: {{to: {APPROACH_TO}, speed: 200}}"]),
    "approach_400": (APPROACH, [f"linear: {{to: {APPROACH_TO}, speed: 400}}"]),
    "lateral_pitch_250": (
        "[-100, 0, 320, 0, 12, 0]",
        ["linear: {to: [100, 20, 300, 0, 16, 10], speed: 250, angular_speed: 30}"],
    ),
    "pitch_lift_120": ("[0, 0, 450, 0, 0, 0]", ["linear: {to: [0, 0, 400, 0, 24, 0], speed: 120, angular_speed: 50}"]),
}


def write_trajectory(folder: Path, name: str, start: str, segments: list[str]) -> Path:
    """A trajectory file (mm, deg) with the given start pose and segment items."""
    path = folder / f"{name}.yaml"
    path.write_text(HEAD + f"start: {start}\nsegments:\n" + "".join(f"  - {s}\n" for s in segments), encoding="utf-8")
    return path


def _key(result) -> list[tuple[str, float, float, int]]:  # type: ignore[no-untyped-def]
    return [(f.cause, f.start_s, f.end_s, f.line) for f in result.findings]


def _screen_and_exhaustive(path: Path) -> tuple:  # type: ignore[type-arg]
    screened = validate_file(str(path), ValidationOptions(exhaustive=False))
    full = validate_file(str(path), ValidationOptions(exhaustive=True))
    return screened, full


def _assert_same(screened, full) -> None:  # type: ignore[no-untyped-def]
    assert screened.status == full.status != "error", (screened.error, full.error)
    assert _key(screened) == _key(full)
    assert screened.braking.safe.shape == (screened.samples,)
    np.testing.assert_array_equal(screened.braking.safe, full.braking.safe)


@pytest.fixture(scope="module")
def constructed(tmp_path_factory: pytest.TempPathFactory) -> dict[str, tuple]:  # type: ignore[type-arg]
    """name -> (screened, exhaustive) results of every CONSTRUCTED trajectory, computed once."""
    folder = tmp_path_factory.mktemp("screen")
    return {
        name: _screen_and_exhaustive(write_trajectory(folder, name, start, segments))
        for name, (start, segments) in CONSTRUCTED.items()
    }


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_screen_equals_exhaustive_on_shipped(path: Path) -> None:
    screened, full = _screen_and_exhaustive(path)
    _assert_same(screened, full)
    expected = {
        "pick_place_safe": [],
        "singular_crossing": ["index"],
        "braking_fast_approach": ["braking"],
        "fig3_escape": ["index"],
        "circle_safe": [],
        "joint_move_singular": ["index", "index"],
        "hexapod_safe": [],
        "hexapod_fichter": ["index"],
        "linear_hexa_safe": [],
        "linear_hexa_tilt": ["index"],
    }
    assert [f.cause for f in screened.findings] == expected[path.stem]
    assert int(full.braking.evaluated.sum()) == full.samples


@pytest.mark.parametrize("name", list(CONSTRUCTED))
def test_screen_equals_exhaustive_on_constructed(constructed, name: str) -> None:  # type: ignore[no-untyped-def]
    screened, full = constructed[name]
    _assert_same(screened, full)
    # exhaustive follows every sample's stop, the screen only those it cannot clear
    assert int(full.braking.evaluated.sum()) == full.samples
    assert int(screened.braking.evaluated.sum()) <= full.samples


def test_constructed_set_passes_close_to_the_threshold(constructed) -> None:  # type: ignore[no-untyped-def]
    """The set is meant to probe the screen: several stops come within 2 mm of 0.029 m."""
    lows = {name: float(np.nanmin(full.braking.index_min)) for name, (_, full) in constructed.items()}
    near = [name for name, low in lows.items() if abs(low - 0.029) < 0.002]
    assert len(near) >= 5, lows
    assert min(lows.values()) < 0.029 < max(lows.values())
    causes = {name: [f.cause for f in full.findings] for name, (_, full) in constructed.items()}
    assert causes["approach_400"] == ["braking"]
    assert causes["z_skim_80"] == []


@pytest.mark.parametrize("model", ["independent", "phase"])
@pytest.mark.parametrize("exhaustive", [False, True])
def test_chunked_check_equals_one_chunk(monkeypatch, model: str, exhaustive: bool) -> None:  # type: ignore[no-untyped-def]
    """Chunks of 97 samples (stops followed 5 at a time) give the stops of one chunk for the whole programme."""
    from hexa_check.braking import check
    from hexa_check.sampling import sample_trajectory
    from hexa_check.trajectory import load_trajectory

    trajectory = load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml")
    samples = sample_trajectory(load_robot("hexa"), trajectory)
    assert samples.times.size > 10 * 97
    whole = check.check_braking(samples, model, exhaustive)
    monkeypatch.setattr(check, "CHUNK_SAMPLES", 97)
    monkeypatch.setattr(check, "FOLLOW_ROWS", 5)
    parts = check.check_braking(samples, model, exhaustive)
    np.testing.assert_array_equal(parts.reason, whole.reason)
    np.testing.assert_array_equal(parts.evaluated, whole.evaluated)
    # stops were followed in several parts of FOLLOW_ROWS, and (independent) some are unsafe
    assert int((whole.evaluated & (whole.duration_s > 0)).sum()) > 3 * 5
    assert (whole.reason != check.STOP_CLEAR).any() or model == "phase"
    for name in ("duration_s", "end_joints", "index_min_time_s", "joint_travel_rad"):
        np.testing.assert_array_equal(getattr(parts, name), getattr(whole, name), err_msg=name)
    # standstill poses restart from the trip pose at a chunk edge: the same solution to the
    # direct kinematics' tolerance
    for name, tol in (("end_poses", 1e-9), ("end_index", 1e-9), ("index_min", 1e-9), ("distance_m", 1e-9)):
        np.testing.assert_allclose(getattr(parts, name), getattr(whole, name), atol=tol, rtol=0, err_msg=name)
