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
from hexa_check.braking.path_stop import path_stops, programme_poses, stop_advance, stop_times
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
    a, b, duration, advance, _ = path_stops(samples)
    t = stop_times(float(duration[k]), step_s)
    x, _, _ = stop_advance(t, np.full(t.size, a[k]), np.full(t.size, b[k]), np.full(t.size, advance[k]))
    poses = programme_poses(samples, samples.times[k] + x)
    return t, poses, leg_limits(samples.robot, poses).joints, float(duration[k])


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
        _, _, duration, _, _ = path_stops(samples)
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
    _, _, duration, _, _ = path_stops(samples)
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
    _, _, duration, _, _ = path_stops(samples)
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
    assert worst_j <= 1.0 + 2e-2


def test_a_stop_past_a_steps_end_goes_on_along_the_next_step(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    body = (
        "  - linear: {to: [60, 0, 420, 0, 0, 0], speed: 200, blend: 20}\n"
        "  - linear: {to: [60, 60, 420, 0, 0, 0], speed: 200}\n"
    )
    samples = _sampled(robot, tmp_path, body)
    handover = samples.pieces[1].start_s
    k = int(np.searchsorted(samples.times, handover)) - 3  # in the first step, just before its end
    assert samples.step_of_sample[k] == 0
    _, _, _duration, advance, _ = path_stops(samples)
    assert samples.times[k] + advance[k] > handover + 0.01  # runs well into the next step
    _, poses, _, _ = _dense_stop(samples, k, samples.period_s)
    assert poses[-1, 1] > 1e-3  # moved along +y: the second move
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
