"""The adaptive window proof of independent-model stops (hexa_check.braking.window_tree;
docs/certified_bounds.md, section 7) against independent references.

- Its bound of I and its cone proof never exceed the truth along densely sampled stops (Ruckig's
  own stop at 2000 times, through direct kinematics), for 200 random fast stops near the
  singular region and the passive cones.
- It proves every stop the uniform scheme proves with any window count 1 .. 64 (the uniform
  windows from the public kernels, as the screen computed them before), and its bound is never
  below the smaller of the stop's wanted bound and the uniform one: refining only the short
  windows loses nothing the uniform scheme had.
- The leaves and masks bookkeeping: a start partition is the common coarsening of the seeds'.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.braking.window_tree import DEPTH, GRID, _leaves, window_tree_proof
from hexa_check.braking.windows import boundary_times, stop_acceleration_bound, stop_window_states
from hexa_check.index.bounds import boundary_states, joint_windows_twist_bounds
from hexa_check.index.measure import singularity_index
from hexa_check.kinematics.direct import DK_OK, direct_sequences
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.kinematics.status import STATUS_OK
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

ROOT = Path(__file__).resolve().parents[1]
ROBOT = load_robot("hexa")
DENSE_TIMES = 2000  #: dense reference points per stop
MARGIN_GUARD = 0.5  #: as hexa_check.braking.check


def _cone_pass_by(folder: Path) -> Path:
    """A fast linear pass near the passive cones (tests/test_certified.py's POSE_NEAR["cones"])."""
    path = folder / "cones.yaml"
    path.write_text(
        "version: 1\nname: cones\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
        "start: [40, -80, 450, 0, -16, 10]\nsegments:\n"
        "  - linear: {to: [80, -40, 450, 16, 0, 10], speed: 600, angular_speed: 400}\n",
        encoding="utf-8",
    )
    return path


@pytest.fixture(scope="module")
def stops(tmp_path_factory: pytest.TempPathFactory):  # type: ignore[no-untyped-def]
    """200 random fast stops (100 near the singular region, 100 near the cones): per programme the
    samples (joint states replaced in place) and the rows of the stops."""
    rng = np.random.default_rng(11)
    sources = [
        ROOT / "trajectories" / "singular_crossing.yaml",
        _cone_pass_by(tmp_path_factory.mktemp("cones")),
    ]
    out = []
    for path in sources:
        samples = sample_trajectory(ROBOT, load_trajectory(path))
        rows = np.sort(rng.choice(samples.times.size, 100, replace=False))
        # random fast states within the robot's motion limits replace the programme's
        samples.joint_velocity[rows] = rng.uniform(-1.0, 1.0, (rows.size, 6))
        samples.joint_acceleration[rows] = rng.uniform(-40.0, 40.0, (rows.size, 6))
        out.append((samples, rows))
    return out


def _durations(samples, rows):  # type: ignore[no-untyped-def]
    lim = ROBOT.braking_limits
    axis, _, _, _ = independent_stops(
        samples.joint_velocity[rows], samples.joint_acceleration[rows], lim.acceleration, lim.jerk
    )
    return axis.max(axis=1)


def _dense_truth(samples, k: int) -> tuple[float, float, float]:
    """Lowest I [m] and lowest passive-cone margin [rad] along the stop from sample k (Ruckig at
    DENSE_TIMES times, direct kinematics warm-started along it), and I at its standstill [m]."""
    stopper = RuckigStopper(ROBOT.braking_limits)
    q, qd, qdd = samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k]
    duration = stopper.calculate(q, qd, qdd).duration
    stop = stopper.stop(q, qd, qdd, duration / (DENSE_TIMES - 1))
    restart = np.zeros(stop.times.size, dtype=np.bool_)
    restart[0] = True
    guesses = np.repeat(samples.poses[k : k + 1], stop.times.size, axis=0)
    solution = direct_sequences(ROBOT, stop.joints, guesses, restart, jump_m=0.05)
    if not (solution.status == DK_OK).all():
        return -np.inf, -np.inf, -np.inf
    index = singularity_index(ROBOT, solution.poses)
    limits = leg_limits(ROBOT, solution.poses)
    cone = min(
        float((ROBOT.universal_cone_half_angle - limits.universal_angle).min()),
        float((ROBOT.spherical_cone_half_angle - limits.spherical_angle).min()),
    )
    return float(index.min()), cone, float(index[-1])


def _uniform(samples, rows, duration, windows: int):  # type: ignore[no-untyped-def]
    """The uniform scheme with ``windows`` windows per stop (the screen before the adaptive proof)."""
    lim = ROBOT.braking_limits
    qd, qdd = samples.joint_velocity[rows], samples.joint_acceleration[rows]
    position, rates, accels, low, high = stop_window_states(qd, qdd, lim.acceleration, lim.jerk, duration, windows)
    joints = (samples.joints[rows][:, None, :] + position).reshape(-1, 6)
    restart = np.arange(joints.shape[0]) % (windows + 1) == 0
    guesses = np.repeat(samples.poses[rows], windows + 1, axis=0)
    solution = direct_sequences(ROBOT, joints, guesses, restart, jump_m=0.05)
    base, status, twist = boundary_states(ROBOT, solution.poses, rates.reshape(-1, 6), accels.reshape(-1, 6))
    resolved = ((solution.status == DK_OK) & (status == STATUS_OK)).reshape(-1, windows + 1).all(axis=1)
    lengths = np.diff(boundary_times(duration, windows), axis=1)
    accel = stop_acceleration_bound(qdd, lim.acceleration)
    lowest, cone = joint_windows_twist_bounds(ROBOT, base, twist, rates, position, low, high, lengths, accel, lim.jerk)
    return np.where(resolved & np.isfinite(lowest), lowest, -np.inf), (cone >= 0) & resolved


def test_adaptive_bound_is_below_the_dense_stop_and_proves_what_uniform_windows_prove(stops) -> None:  # type: ignore[no-untyped-def]
    threshold = ROBOT.stop_threshold_m
    proven_total, checked = 0, 0
    for samples, rows in stops:
        duration = _durations(samples, rows)
        truth = np.array([_dense_truth(samples, int(k)) for k in rows])
        ends = np.minimum(samples.index[rows], truth[:, 2])
        with np.errstate(invalid="ignore"):
            wanted = np.where(ends >= threshold, threshold + MARGIN_GUARD * (ends - threshold), np.inf)
        for goal in (wanted, np.full(rows.size, np.inf)):  # the screen's guard, and to the depth limit
            proof = window_tree_proof(samples, rows, duration, goal)
            reachable = np.isfinite(truth[:, 0])
            # never above the truth; nothing proven where the stop leaves the workspace
            assert (proof.bound[reachable] <= truth[reachable, 0] + 1e-12).all()
            assert (proof.bound[~reachable] == -np.inf).all()
            assert (truth[proof.cones, 1] >= -1e-12).all()
            proven = (proof.bound >= threshold) & proof.cones
            for windows in (1 << d for d in range(DEPTH + 1)):
                bound, cones = _uniform(samples, rows, duration, windows)
                # what the uniform scheme proves at any count, the adaptive proof proves too ...
                uniform_proven = (bound >= threshold + 1e-9) & cones
                assert proven[uniform_proven].all(), windows
                # ... and it is never below min(wanted, the uniform bound) (rounding of the poses aside)
                assert (proof.bound >= np.minimum(goal, bound) - 1e-9).all(), windows
                assert proof.cones[cones].all(), windows
            proven_total += int(proven.sum())
            checked += int(np.isfinite(proof.bound).sum())
            assert proof.windows >= rows.size and proof.boundaries >= 2 * rows.size
    assert checked >= 200 and proven_total >= 40  # most stops bounded, many proven clear (not vacuous)


def test_leaves_of_masks_partition_every_stop_in_time_order() -> None:
    """Masks to windows: no split = one window; the root split = two halves; a deeper split only
    where its parent is split; every partition covers [0, GRID] without gaps, in time order."""
    root, left_half = np.uint64(1 << 1), np.uint64((1 << 1) | (1 << 2))
    orphan = np.uint64(1 << 3)  # the right half of the root split, the root not split: ignored
    full = np.uint64(0xFFFFFFFFFFFFFFFE)  # every window split: the depth limit
    stop, level, g0 = _leaves(np.array([0, root, left_half, orphan, full], dtype=np.uint64))
    counts = np.bincount(stop, minlength=5)
    assert counts.tolist() == [1, 2, 3, 1, GRID]
    for s in range(5):
        starts, widths = g0[stop == s], GRID >> level[stop == s]
        assert starts[0] == 0 and (np.diff(starts) == widths[:-1]).all() and starts[-1] + widths[-1] == GRID
    assert level[stop == 2].tolist() == [2, 2, 1]


def test_segments_at_given_times_equal_the_uniform_windows() -> None:
    """stop_segments (the profile between any two times) gives windows_kernel's boundary states and
    per-window excursions on its uniform windows, brake pre-phase included (random states)."""
    from hexa_check.braking.windows import stop_segments

    lim = ROBOT.braking_limits
    rng = np.random.default_rng(2)
    v, a = rng.uniform(-1.0, 1.0, (40, 6)), rng.uniform(-100.0, 100.0, (40, 6))
    duration = independent_stops(v, a, lim.acceleration, lim.jerk)[0].max(axis=1)
    windows = 8
    position, rates, accels, low, high = stop_window_states(v, a, lim.acceleration, lim.jerk, duration, windows)
    times = boundary_times(duration, windows)
    stop = np.repeat(np.arange(40), windows)
    x, xd, xdd, lo, hi = stop_segments(
        v, a, lim.acceleration, lim.jerk, stop, times[:, :-1].ravel(), times[:, 1:].ravel()
    )
    np.testing.assert_allclose(x, position[:, 1:].reshape(-1, 6), rtol=0, atol=1e-15)
    np.testing.assert_allclose(xd, rates[:, 1:].reshape(-1, 6), rtol=0, atol=1e-13)
    np.testing.assert_allclose(xdd, accels[:, 1:].reshape(-1, 6), rtol=0, atol=1e-11)
    np.testing.assert_allclose(lo, low.reshape(-1, 6), rtol=0, atol=1e-15)
    np.testing.assert_allclose(hi, high.reshape(-1, 6), rtol=0, atol=1e-15)
    assert (np.abs(a) > lim.acceleration).any()  # some start beyond the braking acceleration


def _uniform_windows(samples, rows, windows: int):  # type: ignore[no-untyped-def]
    """The stops from ``rows`` cut into ``windows`` uniform windows: their durations (N,), the
    boundary states (stop_window_states: displacements, rates, accelerations (N, K+1, 6), window
    excursions low / high (N, K, 6)), the boundary poses by direct kinematics (N (K+1), 6), and per
    window its left boundary, its stop and the boundary times, as node_windows_bounds takes them."""
    lim = ROBOT.braking_limits
    duration = _durations(samples, rows)
    qd, qdd = samples.joint_velocity[rows], samples.joint_acceleration[rows]
    position, rates, accels, low, high = stop_window_states(qd, qdd, lim.acceleration, lim.jerk, duration, windows)
    joints = (samples.joints[rows][:, None, :] + position).reshape(-1, 6)
    restart = np.arange(joints.shape[0]) % (windows + 1) == 0
    poses = direct_sequences(ROBOT, joints, np.repeat(samples.poses[rows], windows + 1, axis=0), restart).poses
    n = rows.size
    left = (np.arange(n)[:, None] * (windows + 1) + np.arange(windows)[None, :]).ravel()
    stop = np.repeat(np.arange(n), windows)
    times = boundary_times(duration, windows).ravel()
    return duration, (position, rates, accels, low, high), poses, (left, stop, times)


@pytest.mark.parametrize("robot_name", ["hexa", "hexapod", "linear_hexa"])
def test_node_windows_bounds_equal_the_per_stop_kernel(stops, robot_name: str) -> None:  # type: ignore[no-untyped-def]
    """node_windows_bounds (each window from its two boundaries, by index) gives, window by window,
    what joint_windows_twist_bounds gives per stop (its minimum over the windows), NaN and
    unreachable boundaries included: the adaptive proof changes no window's bound."""
    from hexa_check.index.bounds import node_windows_bounds

    robot = ROBOT if robot_name == "hexa" else load_robot(robot_name)
    samples, rows = stops[0]
    lim = ROBOT.braking_limits
    windows = 16
    duration, (position, rates, accels, low, high), poses, (left, stop, times) = _uniform_windows(
        samples, rows, windows
    )
    poses[3] = np.nan  # a boundary that did not resolve
    base, _, twist = boundary_states(robot, poses, rates.reshape(-1, 6), accels.reshape(-1, 6))
    lengths = np.diff(boundary_times(duration, windows), axis=1)
    accel = stop_acceleration_bound(samples.joint_acceleration[rows], lim.acceleration)
    per_stop, cone_stop = joint_windows_twist_bounds(
        robot, base, twist, rates, position, low, high, lengths, accel, lim.jerk
    )
    n = rows.size
    per_window, cone_window = node_windows_bounds(
        robot, base, twist, rates.reshape(-1, 6), position.reshape(-1, 6), times, left, left + 1, stop,
        low.reshape(-1, 6), high.reshape(-1, 6), accel, lim.jerk,
    )  # fmt: skip
    np.testing.assert_allclose(per_window.reshape(n, windows).min(axis=1), per_stop, rtol=0, atol=1e-14)
    np.testing.assert_allclose(cone_window.reshape(n, windows).min(axis=1), cone_stop, rtol=0, atol=1e-14)
    if robot_name == "hexa":
        assert np.isfinite(per_stop).sum() >= n // 4  # not vacuous


def test_neighbouring_stops_continued_from_their_seed_stay_sound() -> None:
    """Consecutive real stops of a fast approach (each stop's boundaries solved from its seed's,
    a controller period or a few away): bounds never above the dense stop, cones likewise, and
    every stop the uniform scheme proves with 1 .. 64 windows is proven."""
    samples = sample_trajectory(ROBOT, load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml"))
    moving = np.flatnonzero(np.abs(samples.joint_velocity).max(axis=1) > 0.3)
    rows = moving[moving.size // 2 : moving.size // 2 + 96]
    assert (np.diff(rows) == 1).all()  # one run of neighbouring samples
    threshold = ROBOT.stop_threshold_m
    duration = _durations(samples, rows)
    checked = rows[::4]
    truth = np.array([_dense_truth(samples, int(k)) for k in checked])
    ends = samples.index[rows]  # a looser guard than the screen's (standstill not needed here)
    wanted = np.where(ends >= threshold, threshold + MARGIN_GUARD * (ends - threshold), np.inf)
    proof = window_tree_proof(samples, rows, duration, wanted)
    assert proof.continued > rows.size  # the neighbours' boundaries came from their seeds'
    assert (proof.bound[::4] <= truth[:, 0] + 1e-12).all()
    assert (truth[proof.cones[::4], 1] >= -1e-12).all()
    proven = (proof.bound >= threshold) & proof.cones
    for windows in (1 << d for d in range(DEPTH + 1)):
        bound, cones = _uniform(samples, rows, duration, windows)
        assert proven[(bound >= threshold + 1e-9) & cones].all(), windows
        assert (proof.bound >= np.minimum(wanted, bound) - 1e-9).all(), windows
    assert proven.sum() >= rows.size // 2


def test_node_windows_bounds_stop_at_the_wanted_bound_without_losing_it(stops) -> None:  # type: ignore[no-untyped-def]
    """With a wanted bound per window, a window whose two halves prove it (and its cones) gets
    the halves' bound: at least the wanted one, never above the full rule's, cones proven; every
    other window gets the full rule's bound bit for bit. So whether a window is split, and hence
    every verdict, is what the full rule gives."""
    from hexa_check.index.bounds import node_windows_bounds

    samples, rows = stops[0]
    lim = ROBOT.braking_limits
    _, (position, rates, accels, low, high), poses, (left, stop, times) = _uniform_windows(samples, rows, 8)
    base, _, twist = boundary_states(ROBOT, poses, rates.reshape(-1, 6), accels.reshape(-1, 6))
    accel = stop_acceleration_bound(samples.joint_acceleration[rows], lim.acceleration)
    args = (ROBOT, base, twist, rates.reshape(-1, 6), position.reshape(-1, 6), times, left, left + 1, stop,
            low.reshape(-1, 6), high.reshape(-1, 6), accel, lim.jerk)  # fmt: skip
    full, full_cone = node_windows_bounds(*args)
    rng = np.random.default_rng(5)
    # wanted bounds around the full rule's: some windows reach theirs, some do not
    wanted = np.where(np.isfinite(full), full + rng.uniform(-4e-3, 1e-3, full.size), 0.0)
    early, early_cone = node_windows_bounds(*args, wanted)
    reached = (full >= wanted) & (full_cone >= 0)
    assert (((early >= wanted) & (early_cone >= 0)) == reached).all()  # the split decisions agree
    assert (early[reached] <= full[reached] + 1e-15).all()
    assert (early_cone[reached] <= full_cone[reached] + 1e-15).all()
    np.testing.assert_array_equal(early[~reached], full[~reached])
    np.testing.assert_array_equal(early_cone[~reached], full_cone[~reached])
    assert reached.sum() >= full.size // 4 and (~reached).sum() >= full.size // 10  # both kinds occur


def test_screen_refines_each_stop_to_the_guard_capped_by_the_programmes_lowest_margin() -> None:
    """check_braking's wanted bound: every proven stop of a safe programme gets a bound of at least
    the threshold plus MARGIN_GUARD of the smaller of its ends' margin and the programme's lowest
    sampled margin, so the reported margin (the lowest bound) keeps MARGIN_GUARD of the lowest
    ends' margin; and no stop far above the programme's lowest is refined to its own ends' guard
    (the cap is what saves the windows)."""
    from hexa_check.braking.check import check_braking

    samples = sample_trajectory(ROBOT, load_trajectory(ROOT / "trajectories" / "pick_place_safe.yaml"))
    threshold = ROBOT.stop_threshold_m
    result = check_braking(samples)
    moving = result.duration_s > 0
    ends = np.minimum(samples.index, result.end_index)[moving]
    lowest = float(np.nanmin(samples.index))
    guard = threshold + MARGIN_GUARD * (np.minimum(ends, lowest) - threshold)
    bound = result.index_bound[moving]
    assert (bound >= guard - 1e-15).all()
    assert bound.min() - threshold >= MARGIN_GUARD * (ends.min() - threshold) - 1e-15
    own_guard = threshold + MARGIN_GUARD * (ends - threshold)
    assert (bound < own_guard).sum() >= moving.sum() // 20  # the cap is used


def test_proof_standstills_are_the_stops_own_and_feed_the_wanted_rule() -> None:
    """The proof's last boundary of each stop is its standstill: the pose equals direct kinematics
    of Ruckig's end joints (solved from the trip pose, on its own), I there equals the index of
    that pose, and the wanted rule is called with exactly those I (the braking check reads its
    standstills and the guard from here)."""
    samples = sample_trajectory(ROBOT, load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml"))
    moving = np.flatnonzero(np.abs(samples.joint_velocity).max(axis=1) > 0.05)
    rows = moving[:: max(1, moving.size // 300)]
    duration = _durations(samples, rows)
    seen: list[tuple[np.ndarray, np.ndarray]] = []

    def rule(stops: np.ndarray, end_index: np.ndarray) -> np.ndarray:
        seen.append((stops.copy(), end_index.copy()))
        return np.full(stops.size, np.inf)

    proof = window_tree_proof(samples, rows, duration, rule)
    assert proof.end_known.all() and proof.end_ok.all()
    stopper = RuckigStopper(ROBOT.braking_limits)
    ends = np.array([
        stopper.calculate(samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k]).at_time(
            duration[j]
        )[0]
        for j, k in enumerate(rows)
    ])  # fmt: skip
    alone = direct_sequences(ROBOT, ends, samples.poses[rows], np.ones(rows.size, dtype=np.bool_), jump_m=0.05)
    assert (alone.status == DK_OK).all()
    np.testing.assert_allclose(proof.end_pose, alone.poses, rtol=0, atol=1e-9)
    np.testing.assert_allclose(proof.end_index, singularity_index(ROBOT, proof.end_pose), rtol=0, atol=1e-15)
    called = np.full(rows.size, np.nan)
    for stops, end_index in seen:
        called[stops] = end_index
    np.testing.assert_array_equal(called, proof.end_index)  # every stop, once its standstill was solved
