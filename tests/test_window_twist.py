"""The direction-aware stop-window bound (docs/certified_bounds.md, section 4): its pieces against
independent references, so that a wrong or scaled-down piece fails here.

- The boundary twists W^-1 J qdot and W^-1 J qddot against central differences of direct
  kinematics along qdot and qddot.
- The boundary joint rates and the acceleration / jerk bounds of the closed-form stop against
  Ruckig's own trajectory.
- The proven platform path lengths over short windows against dense direct kinematics of the
  Ruckig stop (sums of chords, so a lower estimate of the true lengths): never below, and within
  10 % of them where the remainder is small (a bound scaled by 1 / 1.1 fails).
- Whole-stop window bounds of I and of the cone margins against the dense stop minimum, from
  random states near the singular region and the cones.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from hexa_check.braking.closed_form import independent_stops
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.braking.windows import boundary_times, stop_acceleration_bound, stop_window_states
from hexa_check.index.bounds import _geometry, boundary_states, joint_windows_twist_bounds
from hexa_check.index.measure import singularity_index
from hexa_check.kinematics.bounds_kernel import twist_lengths
from hexa_check.kinematics.direct import direct_sequences
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

ROOT = Path(__file__).resolve().parents[1]
ROBOT = load_robot("hexa")


def _samples(name: str = "pick_place_safe"):  # type: ignore[no-untyped-def]
    return sample_trajectory(ROBOT, load_trajectory(ROOT / "trajectories" / f"{name}.yaml"))


def _rotation_angle(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Angles [rad] of R(b) R(a)^T, rpy rows (N, 3)."""
    rel = np.einsum("nij,nkj->nik", rpy_to_matrix(b), rpy_to_matrix(a))
    skew = rel - np.transpose(rel, (0, 2, 1))
    sine = np.linalg.norm(np.stack([skew[:, 2, 1], skew[:, 0, 2], skew[:, 1, 0]], axis=1), axis=1) / 2
    return np.arctan2(sine, (np.trace(rel, axis1=1, axis2=2) - 1) / 2)  # exact for small angles too


def _dk(joints: np.ndarray, guess: np.ndarray) -> np.ndarray:
    restart = np.ones(joints.shape[0], dtype=np.bool_)
    return direct_sequences(ROBOT, joints, np.broadcast_to(guess, joints.shape).copy(), restart, jump_m=0.05).poses


def test_boundary_twists_equal_central_differences_of_direct_kinematics() -> None:
    """|omega|, |v| of W^-1 J qdot (and of W^-1 J qddot) equal those of d pose along qdot (qddot)
    by central differences of direct kinematics (relative 1e-5: a 10 % error fails)."""
    samples = _samples()
    rng = np.random.default_rng(3)
    rows = rng.choice(samples.times.size, 40, replace=False)
    poses, joints = samples.poses[rows], samples.joints[rows]
    rates, accels = rng.uniform(-1.5, 1.5, (40, 6)), rng.uniform(-60, 60, (40, 6))
    _, status, twist = boundary_states(ROBOT, poses, rates, accels)
    assert (status == 0).all() and np.isfinite(twist).all()
    for col, direction in ((0, rates), (2, accels)):
        size = np.linalg.norm(direction, axis=1, keepdims=True)
        step = 1e-5 * direction / size  # 1e-5 rad along the direction
        plus, minus = _dk(joints + step, poses), _dk(joints - step, poses)
        omega = _rotation_angle(minus[:, 3:], plus[:, 3:]) / 2e-5 * size[:, 0]
        speed = np.linalg.norm(plus[:, :3] - minus[:, :3], axis=1) / 2e-5 * size[:, 0]
        np.testing.assert_allclose(twist[:, col], omega, rtol=1e-5, atol=1e-9)
        np.testing.assert_allclose(twist[:, col + 1], speed, rtol=1e-5, atol=1e-9)
    _, _, none = boundary_states(ROBOT, poses, None, None)
    assert np.isnan(none).all()  # no joint rates: no twist (the caller falls back on the joint box)


def test_window_states_match_ruckig_and_the_acceleration_and_jerk_bounds_hold() -> None:
    """Boundary velocities and accelerations of the closed-form windows equal Ruckig's; along
    Ruckig's dense stop |qddot| <= stop_acceleration_bound and |jerk| <= the braking jerk."""
    lim = ROBOT.braking_limits
    rng = np.random.default_rng(11)
    v, a = rng.uniform(-1.5, 1.5, (40, 6)), rng.uniform(-150, 150, (40, 6))  # pre-phases included
    stopper = RuckigStopper(lim)
    durations = np.array([stopper.calculate(np.zeros(6), v[k], a[k]).duration for k in range(40)])
    _, rates, accels, _, _ = stop_window_states(v, a, lim.acceleration, lim.jerk, durations, 6)
    times = boundary_times(durations, 6)
    bound = stop_acceleration_bound(a, lim.acceleration)
    for k in range(40):
        traj = stopper.calculate(np.zeros(6), v[k], a[k])
        states = [traj.at_time(float(t)) for t in times[k]]
        np.testing.assert_allclose(rates[k], [s[1] for s in states], atol=1e-9)
        np.testing.assert_allclose(accels[k], [s[2] for s in states], atol=1e-7)
        dense = np.linspace(0.0, durations[k], 3001)
        acc = np.array([traj.at_time(float(t))[2] for t in dense])
        assert (np.abs(acc) <= bound[k] + 1e-9).all()
        jerk = np.abs(np.diff(acc, axis=0)) / np.diff(dense)[:, None]
        assert (jerk <= lim.jerk + 1e-6 * lim.jerk).all()
    assert (bound > lim.acceleration).any()  # some states start beyond the braking acceleration


def _short_windows(samples, rows: np.ndarray, windows: int):  # type: ignore[no-untyped-def]
    """Per stop from ``rows``: the window states, boundary poses and twists, cut into ``windows``."""
    lim = ROBOT.braking_limits
    qd, qdd = samples.joint_velocity[rows], samples.joint_acceleration[rows]
    axis, _, _, _ = independent_stops(qd, qdd, lim.acceleration, lim.jerk)
    duration = axis.max(axis=1)
    position, rates, accels, low, high = stop_window_states(qd, qdd, lim.acceleration, lim.jerk, duration, windows)
    joints = (samples.joints[rows][:, None, :] + position).reshape(-1, 6)
    restart = np.arange(joints.shape[0]) % (windows + 1) == 0
    guesses = np.repeat(samples.poses[rows], windows + 1, axis=0)
    poses = direct_sequences(ROBOT, joints, guesses, restart, jump_m=0.05).poses
    base, _, twist = boundary_states(ROBOT, poses, rates.reshape(-1, 6), accels.reshape(-1, 6))
    return duration, position, rates, accels, low, high, poses, base, twist


def test_proven_platform_lengths_cover_the_dense_stop_and_are_tight() -> None:
    """Over each of 64 windows of real stops: the proven rotation and position lengths from the
    window's start are at least the dense ones (chord sums of 200 poses, direct kinematics of
    Ruckig's stop), and within 10 % of them at the median (position) where the stop rotates."""
    samples = _samples()
    lim = ROBOT.braking_limits
    moving = np.flatnonzero((np.abs(samples.joint_velocity) > 0.3).any(axis=1))
    rows = moving[:: max(1, moving.size // 12)][:12]
    windows = 64
    duration, position, rates, _, low, high, poses, base, twist = _short_windows(samples, rows, windows)
    accel = stop_acceleration_bound(samples.joint_acceleration[rows], lim.acceleration)
    cn, a, l = _geometry(ROBOT)
    stopper = RuckigStopper(lim)
    ratios_pos, ratios_rot = [], []
    times = boundary_times(duration, windows)
    for j, k in enumerate(rows):
        traj = stopper.calculate(samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k])
        for w in range(0, windows, 4):
            r = j * (windows + 1) + w
            box = np.maximum(position[j, w] - low[j, w], high[j, w] - position[j, w])
            rot, pos = twist_lengths(
                base.index[r], base.sigma_b[r], base.wa_norm[r], twist[r], np.abs(rates[j, w]), accel[j],
                np.asarray(lim.jerk, dtype=np.float64), box, times[j, w + 1] - times[j, w], cn, a, l,
            )  # fmt: skip
            assert np.isfinite(rot) and np.isfinite(pos)
            dense_t = np.linspace(times[j, w], times[j, w + 1], 200)
            joints = np.array([traj.at_time(float(t))[0] for t in dense_t])
            restart = np.zeros(dense_t.size, dtype=np.bool_)
            restart[0] = True
            dense = direct_sequences(
                ROBOT, joints, np.repeat(poses[r : r + 1], dense_t.size, axis=0), restart, jump_m=0.05
            ).poses
            rot_true = float(_rotation_angle(dense[:-1, 3:], dense[1:, 3:]).sum())
            pos_true = float(np.linalg.norm(np.diff(dense[:, :3], axis=0), axis=1).sum())
            assert rot_true <= rot + 1e-12 and pos_true <= pos + 1e-12, (k, w)
            ratios_pos.append(pos_true / pos)
            if rot_true > 1e-5:
                ratios_rot.append(rot_true / rot)
    assert np.median(ratios_pos) > 1 / 1.1  # tight: a bound scaled by 1 / 1.1 would fall below
    assert ratios_rot and np.median(ratios_rot) > 0.5


def _dense_stop(samples, k: int):  # type: ignore[no-untyped-def]
    """Lowest I [m] and lowest passive-cone margin [rad] along the stop from sample k (Ruckig,
    direct kinematics 20 times a controller period)."""
    stop = RuckigStopper(ROBOT.braking_limits).stop(
        samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k], samples.period_s / 20
    )
    restart = np.zeros(stop.times.size, dtype=np.bool_)
    restart[0] = True
    guesses = np.repeat(samples.poses[k : k + 1], stop.times.size, axis=0)
    poses = direct_sequences(ROBOT, stop.joints, guesses, restart, jump_m=0.05).poses
    limits = leg_limits(ROBOT, poses)
    cone = min(
        float((ROBOT.universal_cone_half_angle - limits.universal_angle).min()),
        float((ROBOT.spherical_cone_half_angle - limits.spherical_angle).min()),
    )
    return float(singularity_index(ROBOT, poses).min()), cone


def test_window_bounds_are_below_the_dense_stop_minimum_near_singular_and_cones() -> None:
    """Random fast joint states at poses of the singular crossing and of the pass-bys near the
    cones: the windowed bounds of I and of the cone margins never exceed the dense stop's."""
    lim = ROBOT.braking_limits
    rng = np.random.default_rng(5)
    checked = 0
    for name in ("singular_crossing", "braking_fast_approach", "pick_place_safe"):
        samples = _samples(name)
        rows = rng.choice(samples.times.size, 10, replace=False)
        # random fast states (within the robot's motion limits) replace the programme's
        samples.joint_velocity[rows] = rng.uniform(-1.0, 1.0, (rows.size, 6))
        samples.joint_acceleration[rows] = rng.uniform(-40, 40, (rows.size, 6))
        windows = 16
        duration, position, rates, _, low, high, _, base, twist = _short_windows(samples, rows, windows)
        lengths = np.diff(boundary_times(duration, windows), axis=1)
        accel = stop_acceleration_bound(samples.joint_acceleration[rows], lim.acceleration)
        lowest, cone = joint_windows_twist_bounds(
            ROBOT, base, twist, rates, position, low, high, lengths, accel, lim.jerk
        )
        for j, k in enumerate(rows):
            true_index, true_cone = _dense_stop(samples, int(k))
            if not np.isfinite(true_index):  # the stop leaves the workspace: nothing may be proven
                assert lowest[j] == -np.inf, (name, k)
                continue
            assert lowest[j] <= true_index + 1e-12, (name, k)
            assert cone[j] <= true_cone + 1e-12, (name, k)
            checked += int(np.isfinite(lowest[j]))
    assert checked >= 15  # most of them proven (a bound of -inf everywhere would pass vacuously)
