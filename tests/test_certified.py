"""The sound verdict (issue 10): the screen skips only stops proven clear, and the certified bound
between samples (and between the cycles of a stop) is a true lower bound, not absurdly loose.

References are independent of the bounds: dense sampling of the path (50x the controller rate)
and of stops (Ruckig's own trajectory, a fifth of a period apart, through direct kinematics).
"""

from __future__ import annotations

import copy
from pathlib import Path

import numpy as np
import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hexa_check.braking.check import STOP_CLEAR, check_braking
from hexa_check.braking.ruckig_stop import RuckigStopper
from hexa_check.certification import certify_path
from hexa_check.index.measure import singularity_index
from hexa_check.kinematics.direct import direct_sequences
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory
from hexa_check.validation import ValidationOptions, validate_file, validate_trajectory

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = sorted((ROOT / "trajectories").glob("*.yaml"))
BUILTIN = yaml.safe_load((ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text(encoding="utf-8"))
DENSE = 50  #: dense reference rate, times the controller rate


def _programme(folder: Path, robot: str, start: list[float], segments: list[str], name: str = "p") -> Path:
    path = folder / f"{name}.yaml"
    text = (
        f"version: 1\nname: {name}\nrobot: {robot}\nunits: {{length: mm, angle: deg}}\n"
        f"start: {start}\nsegments:\n" + "".join(f"  - {s}\n" for s in segments)
    )
    path.write_text(text, encoding="utf-8")
    return path


def _robot_file(folder: Path, name: str = "robot.yaml", **changes: object) -> Path:
    doc = copy.deepcopy(BUILTIN)
    for dotted, value in changes.items():
        keys = dotted.split("__")
        node = doc
        for key in keys[:-1]:
            node = node.setdefault(key, {})
        node[keys[-1]] = value
    path = folder / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return path


def _dense_period_minimum(robot, trajectory, samples):  # type: ignore[no-untyped-def]
    """True lowest I per controller period, from DENSE x the rate (N-1,) [m]."""
    dense = sample_trajectory(robot, trajectory, samples.rate_hz * DENSE)
    n = samples.times.size
    which = np.clip(np.searchsorted(samples.times, dense.times, side="right") - 1, 0, n - 2)
    low = np.full(n - 1, np.inf)
    np.minimum.at(low, which, dense.index)
    return low


def _stop_truth(robot, samples, k):  # type: ignore[no-untyped-def]
    """Lowest I [m], the largest universal and spherical cone angles [rad] along the stop from
    sample k (five points a period), and the spherical angle at its standstill [rad]."""
    stop = RuckigStopper(robot.braking_limits).stop(
        samples.joints[k], samples.joint_velocity[k], samples.joint_acceleration[k], samples.period_s / 5
    )
    restart = np.zeros(stop.times.size, dtype=np.bool_)
    restart[0] = True
    guesses = np.repeat(samples.poses[k : k + 1], stop.times.size, axis=0)
    poses = direct_sequences(robot, stop.joints, guesses, restart, jump_m=0.05).poses
    limits = leg_limits(robot, poses)
    return (
        float(np.min(singularity_index(robot, poses))),
        float(limits.universal_angle.max()),
        float(limits.spherical_angle.max()),
        float(limits.spherical_angle[-1].max()),
    )


def _reasons_and_segments(path: Path, exhaustive: bool):  # type: ignore[no-untyped-def]
    result = validate_file(str(path), ValidationOptions(exhaustive=exhaustive, escapes=False))
    assert result.status != "error", result.error
    segments = [(f.cause, f.start_sample, f.end_sample) for f in result.findings]
    return result.braking.reason.copy(), segments, result.status


# --- finding 1: the screen skipped checks ------------------------------------------------------

PASS_BY = (
    [-31.0, 55.6, 423.9, 0.7, 6.6, 9.8],
    [
        "linear: {to: [37.0, 60.3, 433.5, 7.5, -3.5, 12.9], speed: 431, angular_speed: 200, blend: 29}",
        "linear: {to: [32.8, -14.5, 457.1, -8.7, 8.5, 3.9], speed: 431, angular_speed: 200}",
    ],
)


def test_pass_by_whose_stop_leaves_the_spherical_cone_is_not_safe(tmp_path: Path) -> None:
    """A fast blended pass-by (within the motion limits): with the spherical-joint cone set just
    above every path sample and every standstill pose, some stop still leaves it mid-stop (by
    about 0.003 deg; dense Ruckig reference). 0.1.0 said SAFE by default (cones checked at the
    standstill only)."""
    hexa = load_robot("hexa")
    probe = _programme(tmp_path, "hexa", *PASS_BY, name="probe")
    samples = sample_trajectory(hexa, load_trajectory(str(probe)))
    truth = [_stop_truth(hexa, samples, k) for k in range(samples.times.size)]
    assert not samples.over_motion_limits.any() and not samples.limit_notes
    path_max = float(samples.limits.spherical_angle.max())
    stop_max = max(t[2] for t in truth)
    end_max = max(t[3] for t in truth)
    assert stop_max > max(path_max, end_max) + 1e-5  # the reference: a stop leaves a cone its ends keep
    half_angle = np.degrees((max(path_max, end_max) + stop_max) / 2)
    robot = _robot_file(tmp_path, limits__spherical_cone=float(half_angle))
    path = _programme(tmp_path, str(robot), *PASS_BY)
    default, default_segments, status = _reasons_and_segments(path, exhaustive=False)
    full, full_segments, _ = _reasons_and_segments(path, exhaustive=True)
    assert status == "unsafe"
    np.testing.assert_array_equal(default, full)
    assert default_segments == full_segments
    leaving = [k for k, t in enumerate(truth) if t[2] > np.radians(half_angle)]
    assert leaving and (default[leaving] != STOP_CLEAR).all()
    assert {"braking", "uncertified"} >= {c for c, _, _ in default_segments} and default_segments


# --- default == --exhaustive, by construction -------------------------------------------------

POSE_NEAR = {
    "singular": ([0, 40, 430, 12, 12, 0], 12.0),
    "cones": ([60, -60, 450, 8, -8, 10], 20.0),
    "limits": ([0, 0, 470, 0, 0, 0], 15.0),
}


@settings(max_examples=6, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    region=st.sampled_from(sorted(POSE_NEAR)),
    offset=st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6),
    speed=st.floats(300.0, 900.0),
)
def test_default_verdict_equals_exhaustive_per_sample(
    tmp_path: Path, region: str, offset: list[float], speed: float
) -> None:
    centre, reach = POSE_NEAR[region]
    start = [round(c - reach * o, 2) for c, o in zip(centre, offset, strict=True)]
    target = [round(c + reach * o, 2) for c, o in zip(centre, offset, strict=True)]
    segments = [f"linear: {{to: {target}, speed: {speed:.0f}, angular_speed: 400}}"]
    path = _programme(tmp_path, "hexa", start, segments)
    default = validate_file(str(path), ValidationOptions(escapes=False))
    if default.status == "error":  # a start outside the workspace: nothing to compare
        return
    full = validate_file(str(path), ValidationOptions(exhaustive=True, escapes=False))
    np.testing.assert_array_equal(default.braking.reason, full.braking.reason)
    assert [(f.cause, f.start_s, f.end_s, f.line) for f in default.findings] == [
        (f.cause, f.start_s, f.end_s, f.line) for f in full.findings
    ]


# --- finding 2: between samples -----------------------------------------------------------------

DIP = (
    [0, 0, 430, 15, 15, 0],
    [
        "linear: {to: [0, 63, 430, 15, 15, 0], speed: 1000, blend: 5}",
        "linear: {to: [0, 0, 430, 15, 15, 0], speed: 1000}",
    ],
)


def test_a_dip_between_samples_at_100_hz_is_caught(tmp_path: Path) -> None:
    """The robot declares 100 Hz; the blended corner's lowest I lies between two samples. With the
    stop threshold between the sampled and the true minimum the samples pass; the bound does not."""
    fast_limits = {"velocity": 3000, "acceleration": 300000, "jerk": 3.0e7}
    probe_robot = _robot_file(tmp_path, "probe.yaml", controller={"rate_hz": 100}, actuators__motion=fast_limits)
    robot = load_robot(str(probe_robot))
    trajectory = load_trajectory(str(_programme(tmp_path, str(probe_robot), *DIP, name="probe")))
    samples = sample_trajectory(robot, trajectory)
    assert samples.rate_hz == 100
    true_low = _dense_period_minimum(robot, trajectory, samples)
    sampled_low = float(np.nanmin(samples.index))
    assert true_low.min() < sampled_low - 1e-4  # the dip lies between samples (measured: 0.27 mm below)
    threshold = float(true_low.min() + sampled_low) / 2
    supervision = {
        "stop_threshold": threshold,
        "release_threshold": threshold + 0.002,
        "escape": BUILTIN["supervision"]["escape"],
    }
    robot_path = _robot_file(
        tmp_path, controller={"rate_hz": 100}, actuators__motion=fast_limits, supervision=supervision
    )
    path = _programme(tmp_path, str(robot_path), *DIP)
    robot = load_robot(str(robot_path))
    trajectory = load_trajectory(str(path))
    samples = sample_trajectory(robot, trajectory)
    assert (samples.index >= threshold).all() and samples.limits.within_limits.all()
    certificate = certify_path(samples, threshold)
    dip = int(np.argmin(true_low))
    assert certificate.index_bound[dip] <= true_low[dip]
    assert certificate.uncertified[dip] and certificate.uncertified[dip + 1]
    result = validate_trajectory(robot, trajectory, ValidationOptions(escapes=False))
    assert result.status == "unsafe" and result.certified is False
    covering = [f for f in result.findings if f.start_sample <= dip + 1 and f.end_sample >= dip]
    assert covering and covering[0].cause in ("uncertified", "index", "braking")


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_certified_bound_is_below_the_dense_minimum_on_shipped(path: Path) -> None:
    trajectory = load_trajectory(str(path))
    robot = load_robot(trajectory.robot_path)
    samples = sample_trajectory(robot, trajectory)
    certificate = certify_path(samples, robot.stop_threshold_m)
    true_low = _dense_period_minimum(robot, trajectory, samples)
    proven = np.isfinite(certificate.index_bound)
    # joint moves are proven from the joint travel (stops' bound): loose where a small joint travel
    # moves the platform far, i.e. in the singular region this example crosses on purpose
    assert proven.mean() > (0.5 if path.stem == "joint_move_singular" else 0.99)
    assert (certificate.index_bound[proven] <= true_low[proven] + 1e-12).all()


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    start=st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6),
    target=st.lists(st.floats(-1.0, 1.0), min_size=6, max_size=6),
    speed=st.floats(100.0, 1000.0),
    blend=st.booleans(),
)
def test_certified_bound_is_below_the_dense_minimum_on_random_paths(
    tmp_path: Path, start: list[float], target: list[float], speed: float, blend: bool
) -> None:
    scale = np.array([60, 60, 30, 12, 12, 15])
    centre = np.array([0, 0, 440, 0, 0, 0])
    a = (centre + scale * np.array(start)).round(2).tolist()
    b = (centre + scale * np.array(target)).round(2).tolist()
    if np.linalg.norm(np.subtract(a, b)[:3]) < 5:
        return
    segments = [
        f"linear: {{to: {b}, speed: {speed:.0f}, angular_speed: 300{', blend: 2' if blend else ''}}}",
        f"linear: {{to: {a}, speed: {speed:.0f}, angular_speed: 300}}",
    ]
    path = _programme(tmp_path, "hexa", a, segments)
    trajectory = load_trajectory(str(path))
    robot = load_robot("hexa")
    samples = sample_trajectory(robot, trajectory)
    certificate = certify_path(samples, robot.stop_threshold_m)
    true_low = _dense_period_minimum(robot, trajectory, samples)
    proven = np.isfinite(certificate.index_bound) & np.isfinite(true_low)
    assert (certificate.index_bound[proven] <= true_low[proven] + 1e-12).all()


def test_stop_bounds_are_below_the_dense_stop_minimum() -> None:
    """Whole-stop bounds (screen proofs and followed stops alike) against the dense stop."""
    trajectory = load_trajectory(str(ROOT / "trajectories" / "braking_fast_approach.yaml"))
    robot = load_robot(trajectory.robot_path)
    samples = sample_trajectory(robot, trajectory)
    braking = check_braking(samples)
    moving = np.flatnonzero(np.abs(samples.joint_velocity).max(axis=1) > 0)
    for k in moving[:: max(1, moving.size // 40)]:
        low = _stop_truth(robot, samples, int(k))[0]
        assert braking.index_bound[k] <= low + 1e-12, k


def test_certified_margin_is_not_absurdly_loose_on_pick_place() -> None:
    """pick_place_safe: the path's proven margin over the threshold is at least 90 % of the
    dense-sampled margin (measured: 25.47 mm proven, 25.97 mm sampled)."""
    trajectory = load_trajectory(str(ROOT / "trajectories" / "pick_place_safe.yaml"))
    robot = load_robot(trajectory.robot_path)
    samples = sample_trajectory(robot, trajectory)
    certificate = certify_path(samples, robot.stop_threshold_m)
    dense_margin = _dense_period_minimum(robot, trajectory, samples).min() - robot.stop_threshold_m
    proven_margin = certificate.index_bound.min() - robot.stop_threshold_m
    assert 0.9 * dense_margin <= proven_margin <= dense_margin
    result = validate_file(str(ROOT / "trajectories" / "pick_place_safe.yaml"), ValidationOptions(escapes=False))
    assert result.status == "safe" and result.certified is True
    assert 0 < result.certified_margin_m <= proven_margin + 1e-12


def test_stop_windows_match_ruckig() -> None:
    """Window boundaries and per-window joint excursions of the closed-form stop against Ruckig's
    own trajectory (dense inside each window), from random states (brake pre-phase included)."""
    from hexa_check.braking.ruckig_stop import evaluate_profiles
    from hexa_check.braking.windows import boundary_times, stop_windows

    robot = load_robot("hexa")
    lim = robot.braking_limits
    rng = np.random.default_rng(7)
    v, a = rng.uniform(-1.5, 1.5, (60, 6)), rng.uniform(-150, 150, (60, 6))
    stopper = RuckigStopper(lim)
    durations = np.array([stopper.calculate(np.zeros(6), v[k], a[k]).duration for k in range(60)])
    position, low, high = stop_windows(v, a, lim.acceleration, lim.jerk, durations, 5)
    bounds = boundary_times(durations, 5)
    for k in range(60):
        traj = stopper.calculate(np.zeros(6), v[k], a[k])
        np.testing.assert_allclose(evaluate_profiles(traj, bounds[k]), position[k], atol=1e-12)
        for w in range(5):
            dense = evaluate_profiles(traj, np.linspace(bounds[k, w], bounds[k, w + 1], 400))
            assert (low[k, w] <= dense.min(axis=0) + 1e-12).all() and (dense.max(axis=0) <= high[k, w] + 1e-12).all()


def test_fused_window_kernels_equal_the_separate_ones() -> None:
    """The screen's one-pass kernels (boundary_constants, joint_windows_bounds) give what the
    separate kernels give (index_with_status, leg_limits, pose_constants; joint_period_bounds on
    every window), NaN and unreachable poses included: the speed-up changes no bound."""
    from hexa_check.braking.closed_form import independent_stops
    from hexa_check.braking.windows import stop_windows
    from hexa_check.index.bounds import (
        SINGLE_ENDED,
        boundary_constants,
        joint_period_bounds,
        joint_windows_bounds,
        pose_constants,
    )
    from hexa_check.index.measure import index_with_status

    robot = load_robot("hexa")
    samples = sample_trajectory(robot, load_trajectory(ROOT / "trajectories" / "pick_place_safe.yaml"))
    lim = robot.braking_limits
    moving = np.flatnonzero((np.abs(samples.joint_velocity) > 0).any(axis=1))[::7]
    axis, _, _, _ = independent_stops(
        samples.joint_velocity[moving], samples.joint_acceleration[moving], lim.acceleration, lim.jerk
    )
    k = 8
    position, low, high = stop_windows(
        samples.joint_velocity[moving], samples.joint_acceleration[moving], lim.acceleration, lim.jerk,
        axis.max(axis=1), k,
    )  # fmt: skip
    joints = (samples.joints[moving][:, None, :] + position).reshape(-1, 6)
    restart = np.arange(joints.shape[0]) % (k + 1) == 0
    poses = direct_sequences(robot, joints, np.repeat(samples.poses[moving], k + 1, axis=0), restart).poses
    poses[5] = np.nan  # not finite
    poses[k + 3] = [0.0, 0.0, 5.0, 0.0, 0.0, 0.0]  # unreachable
    fused, status = boundary_constants(robot, poses)
    index, index_status = index_with_status(robot, poses)
    separate = pose_constants(robot, poses, index, leg_limits(robot, poses))
    assert np.array_equal(status, index_status)
    for field in separate.__dataclass_fields__:
        a, b = getattr(separate, field), getattr(fused, field)
        assert np.array_equal(np.isnan(a), np.isnan(b)), field
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-14, err_msg=field)
    # window by window, with the separate kernel on each window's two ends
    n = moving.size
    at = np.arange(n * (k + 1)).reshape(n, k + 1)
    x0, x1 = position[:, :-1].reshape(-1, 6), position[:, 1:].reshape(-1, 6)
    lo, hi = low.reshape(-1, 6), high.reshape(-1, 6)
    box0, box1 = np.maximum(x0 - lo, hi - x0), np.maximum(x1 - lo, hi - x1)
    per_window, cone_window = joint_period_bounds(
        robot, separate.subset(at[:, :-1].ravel()), separate.subset(at[:, 1:].ravel()), box0, box1, SINGLE_ENDED
    )
    lowest, cone = joint_windows_bounds(robot, fused, position, low, high)
    np.testing.assert_allclose(lowest, per_window.reshape(n, k).min(axis=1), rtol=0, atol=1e-14)
    np.testing.assert_allclose(cone, cone_window.reshape(n, k).min(axis=1), rtol=0, atol=1e-14)
    assert np.isnan(fused.index[[5, k + 3]]).all()  # those boundaries fail closed (the caller's mask)
    assert np.isfinite(lowest).mean() > 0.5  # a test with something proven
