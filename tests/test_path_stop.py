"""The ``path`` stop model (issue 13): a controlled stop along the programmed path.

Each property is checked against something the construction does not use: the programme's
own geometry (the line of a linear move), the per-axis time-optimal stop (closed form), the
robot's braking limits on joint motions re-derived at 10 kHz from IK of the stop's poses
(finite differences), and a dense 10 kHz evaluation of I along every followed stop.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.check import check_braking
from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.path_stop import path_stops, programme_poses, rest_times, stop_times
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "trajectories").glob("*.yaml"))
HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"


@pytest.fixture(scope="module")
def robot():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


def _sampled(robot, tmp_path: Path, body: str, start: str = "[0, 0, 420, 0, 0, 0]"):  # type: ignore[no-untyped-def]
    path = tmp_path / "t.yaml"
    path.write_text(HEAD.replace("[0, 0, 420, 0, 0, 0]", start) + body)
    return sample_trajectory(robot, load_trajectory(path))


def _dense_stop(samples, k: int, step_s: float = 1e-4):  # type: ignore[no-untyped-def]
    """The path stop from sample k at ``step_s``: times [s], poses (M, 6), joints (M, 6), duration."""
    stops = path_stops(samples)
    t = stop_times(float(stops.duration[k]), step_s)
    x, _, _ = stops.positions(np.full(t.size, k), t)
    poses = programme_poses(samples, samples.times[k] + x)
    return t, poses, leg_limits(samples.robot, poses).joints, float(stops.duration[k])


def test_a_path_stop_stays_on_the_programmed_line(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    samples = _sampled(robot, tmp_path, "  - linear: {to: [60, -30, 470, 0, 0, 0], speed: 250}\n")
    a_m, b_m = np.array([0.0, 0.0, 0.42]), np.array([0.06, -0.03, 0.47])
    direction = (b_m - a_m) / np.linalg.norm(b_m - a_m)
    checked = 0
    for k in range(5, samples.times.size - 1, 7):
        _, poses, _, _ = _dense_stop(samples, k, samples.period_s)
        off = poses[:, :3] - a_m
        deviation = np.linalg.norm(off - np.outer(off @ direction, direction), axis=1)
        assert deviation.max() <= 1e-6
        assert np.abs(poses[:, 3:]).max() <= 1e-6  # a pure translation keeps the orientation
        along = off @ direction
        assert (np.diff(along) >= -1e-12).all() and along.max() <= np.linalg.norm(b_m - a_m) + 1e-9
        checked += 1
    assert checked > 10


def test_a_path_stop_is_never_faster_than_the_slowest_axis_alone(robot) -> None:  # type: ignore[no-untyped-def]
    lim = robot.braking_limits
    for file in SHIPPED:
        samples = sample_trajectory(robot, load_trajectory(file))
        duration = path_stops(samples).duration
        axis, _, _, _ = independent_stops(
            samples.joint_velocity, samples.joint_acceleration, lim.acceleration, lim.jerk
        )
        assert np.isfinite(duration).all(), file.name
        assert (duration >= axis.max(axis=1) - 1e-9).all(), file.name


def test_a_vertical_move_stops_like_one_axis_in_closed_form(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """All joints move alike on a pure z move: the path stop is the 1-DOF jerk-limited stop
    (docs/domain.md: T = v0/a_max + a_max/j_max for v0 >= a_max^2/j_max, else 2 sqrt(v0/j_max))."""
    samples = _sampled(robot, tmp_path, "  - linear: {to: [0, 0, 520, 0, 0, 0], speed: 400}\n", "[0, 0, 380, 0, 0, 0]")
    qd, qdd = samples.joint_velocity, samples.joint_acceleration
    # cruise: the profile's own acceleration is zero (what is left is the IK's curvature, below
    # 1 rad/s^2 here) from 3 samples before to 0.1 s after (the stop's window and its jerk differences)
    calm = np.abs(qdd).max(axis=1) < 1.0
    ahead = np.array([calm[max(k - 3, 0) : k + 100].all() and k + 100 < calm.size for k in range(calm.size)])
    cruise = np.flatnonzero(calm & ahead & (np.abs(qd).min(axis=1) > 0.5 * np.abs(qd).max()))
    assert cruise.size > 100
    assert np.ptp(qd[cruise], axis=1).max() <= 1e-9 * np.abs(qd).max()  # the joints move alike
    duration = path_stops(samples).duration
    a_max, j_max = float(robot.braking_limits.acceleration[0]), float(robot.braking_limits.jerk[0])
    v0 = np.abs(qd[cruise, 0])
    closed = np.where(v0 >= a_max**2 / j_max, v0 / a_max + a_max / j_max, 2 * np.sqrt(v0 / j_max))
    # the construction's bounds carry the path's curvature (|q''| < 1 rad/s^2 adds 3 |q''| a to the
    # jerk): 2.5-3.8 % slower than the optimum here, never faster
    assert np.allclose(duration[cruise], closed, rtol=4e-2, atol=0)
    assert (duration[cruise] >= closed * (1 - 1e-9)).all()


@pytest.mark.parametrize("file", SHIPPED, ids=lambda p: p.stem)
def test_every_joint_keeps_its_braking_limits_at_every_cycle(robot, file: Path) -> None:  # type: ignore[no-untyped-def]
    """Joint acceleration and jerk of the stops, by finite differences of IK at 10 kHz."""
    samples = sample_trajectory(robot, load_trajectory(file))
    lim = robot.braking_limits
    duration = path_stops(samples).duration
    moving = np.flatnonzero(duration > 2e-3)
    h = 1e-4
    worst_a = worst_j = 0.0
    for k in moving[:: max(1, moving.size // 40)]:
        _, _, q, _ = _dense_stop(samples, int(k), h)
        if q.shape[0] < 5:
            continue
        # prepend the nominal motion before the trip (the stop starts from that state)
        acc = np.diff(q[:-1], 2, axis=0) / h**2
        jerk = np.diff(q[:-1], 3, axis=0) / h**3
        worst_a = max(worst_a, float((np.abs(acc) / lim.acceleration).max()))
        worst_j = max(worst_j, float((np.abs(jerk) / lim.jerk).max()))
    assert worst_a <= 1.0 + 1e-3
    assert worst_j <= 1.0 + JERK_SLACK


#: finite differences of IK at 10 kHz (joint moves: of direct kinematics' poses) measure at most
#: 0.33 % over the jerk limit on these stops (was 2 % before the refinement's commit)
JERK_SLACK = 5e-3


@pytest.mark.parametrize("which", [f.stem for f in SHIPPED] + [1, 2, 3, 4, 5], ids=str)
def test_refined_stops_keep_every_joints_braking_limits(robot, tmp_path: Path, which) -> None:  # type: ignore[no-untyped-def]
    """The stops the phase-wise proof shortened (hexa_check.braking.path_refine): shorter than the
    whole-window construction's, never shorter than the slowest axis alone, and every joint's
    acceleration and jerk within the braking limits at 10 kHz (finite differences of IK)."""
    if isinstance(which, int):
        samples = _sampled(robot, tmp_path, _random_programme(which))
    else:
        samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / f"{which}.yaml"))
    lim = robot.braking_limits
    whole = path_stops(samples, refine=False).duration
    duration = path_stops(samples).duration
    axis, _, _, _ = independent_stops(samples.joint_velocity, samples.joint_acceleration, lim.acceleration, lim.jerk)
    assert (duration <= whole).all()
    assert (duration >= axis.max(axis=1) - 1e-9).all()
    changed = np.flatnonzero(duration < whole)
    assert changed.size >= 10  # the refinement shortens stops on every one of these programmes
    h = 1e-4
    worst_a = worst_j = 0.0
    for k in changed[:: max(1, changed.size // 30)]:
        _, _, q, _ = _dense_stop(samples, int(k), h)
        if q.shape[0] < 5:
            continue
        worst_a = max(worst_a, float((np.abs(np.diff(q[:-1], 2, axis=0) / h**2) / lim.acceleration).max()))
        worst_j = max(worst_j, float((np.abs(np.diff(q[:-1], 3, axis=0) / h**3) / lim.jerk).max()))
    assert 0.1 < worst_a <= 1.0 + 1e-3
    assert 0.5 < worst_j <= 1.0 + JERK_SLACK


def test_a_stop_past_a_steps_end_goes_on_along_the_next_step(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    body = (
        "  - linear: {to: [60, 0, 420, 0, 0, 0], speed: 200, blend: 20}\n"
        "  - linear: {to: [60, 60, 420, 0, 0, 0], speed: 200}\n"
    )
    samples = _sampled(robot, tmp_path, body)
    handover = samples.pieces[1].start_s
    k = int(np.searchsorted(samples.times, handover)) - 3  # in the first step, just before its end
    assert samples.step_of_sample[k] == 0
    advance = path_stops(samples).advance
    assert samples.times[k] + advance[k] > handover + 0.01  # runs well into the next step
    _, poses, _, _ = _dense_stop(samples, k, samples.period_s)
    assert poses[-1, 1] > 0.5e-3  # moved along +y: the second move
    # and it is on the programmed (blended) path: the sampled poses around its end
    end = samples.times[k] + advance[k]
    near = np.abs(samples.times - end) <= samples.period_s
    assert np.linalg.norm(samples.poses[near, :3] - poses[-1, :3], axis=1).min() <= 200e-3 * samples.period_s


def test_path_unsafe_where_independent_is_safe_and_the_reverse(robot) -> None:  # type: ignore[no-untyped-def]
    fast = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "braking_fast_approach.yaml"))
    ind, path = check_braking(fast, "independent"), check_braking(fast, "path")
    assert (~ind.safe & path.safe).any()  # the per-axis stop leaves the path towards the singularity
    fig3 = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "fig3_escape.yaml"))
    ind, path = check_braking(fig3, "independent"), check_braking(fig3, "path")
    assert (~path.safe & ind.safe).any()  # the slower path stop runs on into the low region


@pytest.mark.parametrize("file", SHIPPED, ids=lambda p: p.stem)
def test_followed_stops_agree_with_a_dense_10khz_evaluation(robot, file: Path) -> None:  # type: ignore[no-untyped-def]
    """Lowest I of every followed stop (controller cycles) against 10 kHz along the same stop:
    the cycles can only miss a dip between them, by at most 2e-4 m on these programmes; the
    proven bound is below both."""
    samples = sample_trajectory(robot, load_trajectory(file))
    result = check_braking(samples, "path", exhaustive=True)
    moving = np.flatnonzero(result.duration_s > 0)
    for k in moving[:: max(1, moving.size // 60)]:
        _t, poses, _, duration = _dense_stop(samples, int(k))
        assert duration == pytest.approx(result.duration_s[k], abs=1e-15)
        dense, _ = index_with_status(robot, poses)
        assert result.index_min[k] >= dense.min() - 1e-12
        assert result.index_min[k] - dense.min() <= 2e-4
        assert result.index_bound[k] <= dense.min() + 1e-12


def _random_programme(seed: int) -> str:
    """Three linear moves (one blended) around the home pose, 100-300 mm/s, tilts up to 12 deg."""
    rng = np.random.default_rng(seed)
    lines = []
    for n in range(3):
        xyz = rng.uniform([-40, -40, 380], [40, 40, 480])
        rpy = rng.uniform(-12, 12, 3)
        blend = ", blend: 8" if n == 0 else ""
        target = ", ".join(f"{v:.1f}" for v in (*xyz, *rpy))
        lines.append(f"  - linear: {{to: [{target}], speed: {rng.uniform(100, 300):.0f}{blend}}}\n")
    return "".join(lines)


@pytest.mark.parametrize("seed", [1, 2, 3, 4, 5])
def test_random_programmes_agree_with_a_dense_10khz_evaluation(robot, tmp_path: Path, seed: int) -> None:  # type: ignore[no-untyped-def]
    samples = _sampled(robot, tmp_path, _random_programme(seed))
    result = check_braking(samples, "path", exhaustive=True)
    lim = robot.braking_limits
    axis, _, _, _ = independent_stops(samples.joint_velocity, samples.joint_acceleration, lim.acceleration, lim.jerk)
    assert (result.duration_s >= axis.max(axis=1) - 1e-9).all()
    moving = np.flatnonzero(result.duration_s > 0)
    for k in moving[:: max(1, moving.size // 30)]:
        _, poses, q, _ = _dense_stop(samples, int(k))
        dense, _ = index_with_status(robot, poses)
        assert -1e-12 <= result.index_min[k] - dense.min() <= 2e-4
        assert result.index_bound[k] <= dense.min() + 1e-12
        if q.shape[0] >= 5:
            acc = np.diff(q, 2, axis=0) / 1e-8
            assert (np.abs(acc) <= lim.acceleration * (1 + 1e-3)).all()


def test_simulate_brakes_along_the_path_when_the_supervisor_trips(robot) -> None:  # type: ignore[no-untyped-def]
    """The built-in hexa's supervisor commands its first declared stop, ``path``: every logged
    pose of the stop lies on the programmed path (against the path at 1 us steps)."""
    from hexa_check.simulation import simulate_file

    result = simulate_file(str(ROOT / "trajectories" / "fig3_escape.yaml"))
    assert result.stop_model == "path"
    log, samples = result.log, result.sampled
    stop = log["state"] == 1
    assert stop.sum() > 3
    trip = float(log["t"][stop][0])
    dense = programme_poses(samples, np.arange(trip - 2e-3, trip + 0.2, 1e-6))
    for pose in log["pose"][stop]:
        assert np.linalg.norm(dense[:, :3] - pose[:3], axis=1).min() <= 1e-6


# --- against the brute-force time-optimal reference (tests/path_reference.py) -----------------

#: Tolerances reached against the reference on the stops compared below (11 per programme):
#: the product's stop is never shorter than the reference by more than its grid (REF_GRID_S),
#: never ends earlier along the path, and is longer by at most these bounds [s]; its lowest I is
#: never above the reference's and below it by at most these [m] (measured, see the README).
REF_GRID_S = 2e-4  #: two steps of the 10 kHz reference (its end falls within one step)
LONGER_BY_S = {"shipped": 0.04, "random": 0.3}
LOWER_I_BY_M = {"shipped": 0.05e-3, "random": 1.2e-3}
REF_STOPS = 10


def _one_joint_move(robot, tmp_path: Path):  # type: ignore[no-untyped-def]
    """Joint 0 alone turns by 4 deg at 40 deg/s from the home-like start; the others stand still."""
    joints = np.degrees(leg_limits(robot, np.array([[0.0, 0.0, 0.42, 0.0, 0.0, 0.0]])).joints[0])
    joints[0] += 4.0
    target = ", ".join(f"{v:.8f}" for v in joints)
    return _sampled(robot, tmp_path, f"  - joint: {{to: [{target}], angular_speed: 40}}\n")


def _cruise_rows(samples, window: int):  # type: ignore[no-untyped-def]
    """Samples whose stop window (``window`` samples on, 2 before) lies in the move's cruise."""
    still = np.abs(samples.joint_acceleration).max(axis=1) == 0.0
    moving = np.abs(samples.joint_velocity).max(axis=1) > 0.0
    n = still.size
    return np.array([k for k in range(2, n - window) if moving[k] and still[k - 2 : k + window].all()])


def test_a_one_joint_move_stops_exactly_like_the_closed_form(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """docs/domain.md: T = v0/a_max + a_max/j_max for v0 >= a_max^2/j_max, else 2 sqrt(v0/j_max);
    the path advances T/2 of programme time (sigma falls from 1 symmetrically)."""
    samples = _one_joint_move(robot, tmp_path)
    qd = samples.joint_velocity
    assert np.abs(qd[:, 1:]).max() <= 1e-9 * np.abs(qd[:, 0]).max()  # one joint moves
    stops = path_stops(samples)
    duration, advance = stops.duration, stops.advance
    a_max, j_max = float(robot.braking_limits.acceleration[0]), float(robot.braking_limits.jerk[0])
    v0 = np.abs(qd[:, 0])
    closed = np.where(v0 >= a_max**2 / j_max, v0 / a_max + a_max / j_max, 2 * np.sqrt(v0 / j_max))
    rows = _cruise_rows(samples, 25)  # the stop takes 36.5 ms: 18 samples of path and the slack
    assert rows.size > 20
    assert np.allclose(duration[rows], closed[rows], rtol=1e-12, atol=0)
    assert np.allclose(advance[rows], closed[rows] / 2, rtol=1e-12, atol=0)


def test_the_reference_stops_like_the_closed_form_on_a_one_joint_move(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """The brute-force reference itself, checked where the optimum is known: within one 1e-4 s
    step of the closed form, never shorter, and it advances T/2 along the path (to 5e-6 s)."""
    from path_reference import OK, reference_stop

    samples = _one_joint_move(robot, tmp_path)
    a_max, j_max = float(robot.braking_limits.acceleration[0]), float(robot.braking_limits.jerk[0])
    v0 = np.abs(samples.joint_velocity[:, 0])
    closed = np.where(v0 >= a_max**2 / j_max, v0 / a_max + a_max / j_max, 2 * np.sqrt(v0 / j_max))
    rows = _cruise_rows(samples, 25)
    for k in rows[:: max(1, rows.size // 3)]:
        ref = reference_stop(samples, int(k), samples.duration_s)
        assert ref.status == OK
        assert closed[k] - 1e-9 <= ref.duration_s <= closed[k] + 1e-4
        assert abs(ref.advance_s - closed[k] / 2) <= 5e-6


def _reference_cases():  # type: ignore[no-untyped-def]
    return [("shipped", f.stem) for f in SHIPPED] + [("random", seed) for seed in (1, 2, 3, 4, 5)]


@pytest.mark.parametrize(("group", "which"), _reference_cases(), ids=lambda v: str(v))
def test_path_stops_against_the_time_optimal_reference(robot, tmp_path: Path, group: str, which) -> None:  # type: ignore[no-untyped-def]
    """Durations, advances along the path, distances and lowest I of the product's stops
    against the brute-force time-optimal stop (10 kHz, tests/path_reference.py) from the same
    samples. Stops from samples within a reference step of rest (joint speed < 1e-4 rad/s) are
    left out: the reference cannot resolve them (the product handles them, as any other)."""
    from path_reference import OK, reference_stop

    if group == "shipped":
        samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / f"{which}.yaml"))
    else:
        samples = _sampled(robot, tmp_path, _random_programme(int(which)))
    stops = path_stops(samples)
    duration, advance = stops.duration, stops.advance
    rests = rest_times(samples)
    moving = np.flatnonzero((duration > 0) & (np.abs(samples.joint_velocity).max(axis=1) >= 1e-4))
    compared = 0
    for k in moving[:: max(1, moving.size // REF_STOPS)]:
        rest = float(rests[np.searchsorted(rests, samples.times[k] - 1e-12)])
        ref = reference_stop(samples, int(k), rest)
        assert ref.status == OK, (k, ref.status)
        _, poses, _, _ = _dense_stop(samples, int(k))
        dense, _ = index_with_status(robot, poses)
        assert duration[k] >= ref.duration_s - REF_GRID_S, k  # conservative: never faster
        assert duration[k] - ref.duration_s <= LONGER_BY_S[group], k
        assert advance[k] >= ref.advance_s - 1e-5, k  # ends no earlier along the path
        # the length of path it covers (not the straight line: where the path turns back, as at
        # a blend into a move from rest, a longer stop can end nearer its start)
        covered = float(np.linalg.norm(np.diff(poses[:, :3], axis=0), axis=1).sum())
        ref_covered = float(np.linalg.norm(np.diff(ref.poses[:, :3], axis=0), axis=1).sum())
        assert covered >= ref_covered - 1e-5 * 0.5, k  # 0.5 m/s at most over 1e-5 s of path
        assert dense.min() <= ref.index_min_m + 5e-7, k  # it covers the reference's stretch (to 1e-5 s)
        assert ref.index_min_m - dense.min() <= LOWER_I_BY_M[group], k
        compared += 1
    assert compared >= REF_STOPS - 1


# --- near a blend: the piecewise stops (hexa_check.braking.path_pieces) -----------------------

#: Random programme 3, samples 0.20-0.40 s (its first blend: the two moves' jerk superposed,
#: |q'''| up to 94 % of the braking jerk while joints reverse). Stage 2's constant (a, b) stopped
#: in about 1.2 s from t = 0.265 s where the reference stops in 40 ms; measured with the
#: piecewise stops (see the README): at most BLEND_LONGER_BY_S longer, BLEND_RATIO times.
BLEND_LONGER_BY_S = 0.05
BLEND_RATIO = 2.0


def test_stops_near_a_blend_against_the_time_optimal_reference(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    from path_reference import OK, reference_stop

    samples = _sampled(robot, tmp_path, _random_programme(3))
    stops = path_stops(samples)
    rests = rest_times(samples)
    rows = np.flatnonzero((samples.times >= 0.20 - 1e-9) & (samples.times <= 0.40 + 1e-9))[::3]
    rows = np.union1d(rows, [int(np.argmin(np.abs(samples.times - 0.265)))])
    assert np.isin(rows, stops.piece_rows).sum() >= 20  # most of them are piecewise stops
    worst_ratio = worst_longer = 0.0
    for k in rows:
        rest = float(rests[np.searchsorted(rests, samples.times[k] - 1e-12)])
        ref = reference_stop(samples, int(k), rest)
        assert ref.status == OK, (k, ref.status)
        duration = float(stops.duration[k])
        assert duration >= ref.duration_s - REF_GRID_S, k  # conservative: never faster
        assert stops.advance[k] >= ref.advance_s - 1e-5, k  # ends no earlier along the path
        _, poses, _, _ = _dense_stop(samples, int(k))
        dense, _ = index_with_status(robot, poses)
        assert dense.min() <= ref.index_min_m + 5e-7, k  # it covers the reference's stretch
        worst_ratio = max(worst_ratio, duration / ref.duration_s)
        worst_longer = max(worst_longer, duration - ref.duration_s)
    assert worst_longer <= BLEND_LONGER_BY_S
    assert worst_ratio <= BLEND_RATIO


@pytest.mark.parametrize("which", ["pick_place_safe", 3], ids=str)
def test_piecewise_stops_keep_every_joints_braking_limits(robot, tmp_path: Path, which) -> None:  # type: ignore[no-untyped-def]
    """Every joint's acceleration and jerk along the piecewise stops, by finite differences of IK
    at 10 kHz (the proof covers each piece's whole continuous time, not only the cycles); they
    are shorter than stage 2's and never shorter than the slowest axis alone."""
    if isinstance(which, int):
        samples = _sampled(robot, tmp_path, _random_programme(which))
    else:
        samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / f"{which}.yaml"))
    lim = robot.braking_limits
    stops = path_stops(samples)
    stage2 = path_stops(samples, pieces=False).duration
    rows = stops.piece_rows
    assert rows.size >= 10
    assert (stops.duration[rows] < stage2[rows]).all()
    axis, _, _, _ = independent_stops(samples.joint_velocity, samples.joint_acceleration, lim.acceleration, lim.jerk)
    assert (stops.duration >= axis.max(axis=1) - 1e-9).all()
    h = 1e-4
    worst_a = worst_j = 0.0
    for k in rows[:: max(1, rows.size // 40)]:
        _, _, q, _ = _dense_stop(samples, int(k), h)
        if q.shape[0] < 5:
            continue
        worst_a = max(worst_a, float((np.abs(np.diff(q[:-1], 2, axis=0) / h**2) / lim.acceleration).max()))
        worst_j = max(worst_j, float((np.abs(np.diff(q[:-1], 3, axis=0) / h**3) / lim.jerk).max()))
    assert 0.1 < worst_a <= 1.0 + 1e-3
    assert 0.5 < worst_j <= 1.0 + JERK_SLACK


def test_a_nan_period_bound_proves_no_stretch_over_it(robot) -> None:  # type: ignore[no-untyped-def]
    """stretch_bounds: a period whose certificate bound is NaN (not evaluable) proves nothing for
    the stops whose stretch spans it (-inf, fail closed), and leaves the other stretches alone."""
    from hexa_check.braking.path_stop import stretch_bounds

    samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "pick_place_safe.yaml"))
    n = samples.times.size
    advance = np.full(n, 5 * samples.period_s)  # each stop's stretch: five periods on
    bounds = [np.full(n - 1, 0.05), np.full(n - 1, 0.1), np.full(n - 1, 0.2)]
    clean = stretch_bounds(samples, advance, *bounds)
    k = n // 2
    for b in bounds:
        b[k] = np.nan
    spoilt = stretch_bounds(samples, advance, *bounds)
    over = (np.arange(n) <= k) & (np.arange(n) + 5 > k)  # the stretches that span period k
    for before, after in zip(clean, spoilt, strict=True):
        assert np.isfinite(before[over]).all()
        assert (after[over] == -np.inf).all()
        np.testing.assert_array_equal(after[~over], before[~over])
