"""``samples`` steps are timed motion (issue 10, finding 3): joint velocity, acceleration and jerk
inside them and across their boundaries with rest are checked, located at the row.

References: the clamped cubic spline through equally spaced samples of a constant speed v from
rest has, far from its other end, the second derivative M_0 = 2 sqrt(3) v / h at its first knot
(M_(k-1) + 4 M_k + M_(k+1) = 0 inside, 2 M_0 + M_1 = 6 v / h at the clamped end, decaying root
sqrt(3) - 2); at rest q_ddot = (dq/dx) x_ddot, with dq/dx a central difference of the IK.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory
from hexa_check.validation import ValidationOptions, validate_file

HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
Z_MM = 450.0
ACCEL_LIMIT = 1800.0  # deg/s^2, the built-in robot's
JERK_LIMIT = 60000.0  # deg/s^3
PERIOD_S = 1e-3  # the built-in robot's controller period


def _pose(x: float = 0.0, y: float = 0.0) -> str:
    return f"[{x:.9g}, {y:.9g}, {Z_MM:g}, 0, 0, 0]"


def _inline(times: np.ndarray, xs: np.ndarray, ys: np.ndarray | None = None) -> str:
    """A samples item in block style: one pose per line (the first pose two lines below 'poses:')."""
    ys = np.zeros_like(xs) if ys is None else ys
    text = "  - samples:\n      times: [" + ", ".join(f"{t:.9g}" for t in times) + "]\n      poses:\n"
    return text + "".join(f"        - {_pose(x, y)}\n" for x, y in zip(xs, ys, strict=True))


def _validate(path: Path, **options: object) -> list:  # type: ignore[type-arg]
    result = validate_file(str(path), ValidationOptions(escapes=False, **options))  # type: ignore[arg-type]
    assert result.status != "error", result.error
    return list(result.findings)


def _limits(findings: list) -> list:  # type: ignore[type-arg]
    return [f for f in findings if f.cause == "limits"]


def _value(message: str, unit: str) -> float:
    match = re.search(rf"at (\d+) {re.escape(unit)} ", message)
    assert match, message
    return float(match.group(1))


def _dq_dx(pose_mm: tuple[float, float]) -> np.ndarray:
    """dq/dx [rad/m] per leg at a pose, by central differences of the closed-form IK."""
    robot = load_robot("hexa")
    h = 1e-6
    base = np.array([pose_mm[0] * 1e-3, pose_mm[1] * 1e-3, Z_MM * 1e-3, 0, 0, 0])
    plus, minus = base.copy(), base.copy()
    plus[0] += h
    minus[0] -= h
    q = solve_legs(robot, np.stack([minus, plus])).joints
    return np.asarray((q[1] - q[0]) / (2 * h))


def _csv(folder: Path, name: str, times: np.ndarray, xs: np.ndarray) -> Path:
    rows = ["t,x,y,z,roll,pitch,yaw", *[f"{t:.9g},{x:.9g},0,{Z_MM:g},0,0,0" for t, x in zip(times, xs, strict=True)]]
    path = folder / name
    path.write_text("\n".join(rows) + "\n")
    return path


def test_a_csv_that_starts_at_speed_is_a_limits_finding_at_its_first_row(tmp_path: Path) -> None:
    h, v = 0.01, 300.0  # 10 ms rows, 300 mm/s from the first row
    times = np.arange(51) * h
    csv = _csv(tmp_path, "fast.csv", times, v * times)
    (tmp_path / "a.yaml").write_text(HEAD + "  - samples: {file: fast.csv}\n  - dwell: 0.2\n")
    limits = _limits(_validate(tmp_path / "a.yaml"))
    first = limits[0]
    assert (first.file, first.line, first.start_s) == (str(csv), 2, 0.0)  # header on line 1
    assert "acceleration" in first.message and "at rest before" in first.message
    # reference: q_ddot(0) = dq/dx * 2 sqrt(3) v / h (clamped spline from rest)
    expected = np.degrees(np.abs(_dq_dx((0.0, 0.0))) * 2 * np.sqrt(3) * v * 1e-3 / h).max()
    assert expected > 5 * ACCEL_LIMIT
    assert _value(first.message, "deg/s^2") == pytest.approx(expected, rel=5e-3)
    # ... and it ends at speed before the dwell: a finding at the last row
    last = limits[-1]
    assert (last.file, last.line) == (str(csv), 52)
    assert "comes to rest after" in last.message


def test_samples_that_end_at_speed_before_a_dwell(tmp_path: Path) -> None:
    # smoothly from rest up to 200 mm/s over 0.2 s (v = V (3 tau^2 - 2 tau^3)), then 200 mm/s until
    # the last row, then a dwell
    h, speed, ramp_s = 0.01, 200.0, 0.2
    ramp = np.arange(21) * h
    tau = ramp / ramp_s
    x_ramp = speed * ramp_s * (tau**3 - tau**4 / 2)
    cruise = ramp[-1] + np.arange(1, 21) * h
    times = np.concatenate([ramp, cruise])
    xs = np.concatenate([x_ramp, x_ramp[-1] + speed * (cruise - ramp[-1])])
    (tmp_path / "b.yaml").write_text(HEAD + _inline(times, xs) + "  - dwell: 0.5\n")
    limits = _limits(_validate(tmp_path / "b.yaml"))
    assert len(limits) == 1
    first_pose_line = 9
    assert limits[0].line == first_pose_line + times.size - 1  # the last row
    assert limits[0].file == str(tmp_path / "b.yaml")
    assert _value(limits[0].message, "deg/s^2") > ACCEL_LIMIT


def _tent(times: np.ndarray, centre: float, width: float, height: float) -> np.ndarray:
    return height * np.clip(1.0 - np.abs(times - centre) / width, 0.0, None)


def test_a_mid_step_kink_is_located_at_its_row(tmp_path: Path) -> None:
    times = np.arange(41) * 0.01
    ys = _tent(times, 0.2, 0.1, 10.0)  # at rest, then +-100 mm/s in y with kinks at rows 10, 20, 30
    (tmp_path / "c.yaml").write_text(HEAD + _inline(times, np.zeros_like(ys), ys))
    limits = _limits(_validate(tmp_path / "c.yaml"))
    assert limits
    worst = max(limits, key=lambda f: _value(f.message, "deg/s^2"))
    assert worst.line == 9 + 20  # the peak: velocity +100 -> -100 mm/s
    assert {f.line for f in limits} <= {9 + 10, 9 + 20, 9 + 30}


def test_a_jump_between_two_samples_steps(tmp_path: Path) -> None:
    times = np.arange(41) * 0.01
    ys = _tent(times, 0.2, 0.1, 10.0)
    first = _inline(times[:21], np.zeros(21), ys[:21])
    second = _inline(times[20:] - times[20], np.zeros(21), ys[20:])
    (tmp_path / "d.yaml").write_text(HEAD + first + second)
    limits = _limits(_validate(tmp_path / "d.yaml"))
    worst = max(limits, key=lambda f: _value(f.message, "deg/s^2"))
    assert worst.line == 9 + 20  # the first step's last row, where +100 turns into -100 mm/s
    # the same motion as one step gives the same figures: the two steps share one spline
    (tmp_path / "one.yaml").write_text(HEAD + _inline(times, np.zeros_like(ys), ys))
    alone = _limits(_validate(tmp_path / "one.yaml"))
    assert [f.message for f in limits] == [f.message for f in alone]


def test_a_samples_step_after_a_linear_move_starts_from_rest(tmp_path: Path) -> None:
    times = np.arange(21) * 0.01
    xs = 150.0 * times  # 150 mm/s from the first row; the linear move before ends at rest
    linear = f"  - linear: {{to: {_pose()}, speed: 50}}\n"
    text = HEAD.replace("start: [0, 0, 450", "start: [0, 0, 440") + linear + _inline(times, xs) + "  - dwell: 0.1\n"
    (tmp_path / "e.yaml").write_text(text)
    limits = _limits(_validate(tmp_path / "e.yaml"))
    assert limits[0].line == 10  # first pose of the samples step (one line further down)
    assert "at rest before" in limits[0].message


def test_an_acceleration_step_from_rest_is_a_jerk_finding(tmp_path: Path) -> None:
    # triangular velocity rest to rest: x = a t^2 / 2, then mirrored; a small enough for the
    # acceleration limit, but the spline starts at a from rest's 0: a jerk of |q_ddot| / T
    a = 1.0  # m/s^2
    times = np.arange(51) * 0.01
    half = times[-1] / 2
    xs = np.where(times <= half, 0.5 * a * times**2, a * half**2 - 0.5 * a * (times[-1] - times) ** 2) * 1e3
    (tmp_path / "f.yaml").write_text(HEAD + _inline(times, xs))
    limits = _limits(_validate(tmp_path / "f.yaml"))
    assert limits[0].line == 9 and "jerk" in limits[0].message
    accel = np.degrees(np.abs(_dq_dx((0.0, 0.0))) * a)
    assert accel.max() < ACCEL_LIMIT
    assert _value(limits[0].message, "deg/s^3") == pytest.approx(accel.max() / PERIOD_S, rel=5e-3)


def test_smooth_samples_are_safe_and_the_check_does_not_depend_on_the_rate(tmp_path: Path) -> None:
    times = np.arange(101) * 0.01
    tau = times / times[-1]
    xs = 20.0 * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)  # quintic rest to rest, 20 mm in 1 s
    (tmp_path / "g.yaml").write_text(HEAD + _inline(times, xs) + "  - dwell: 0.1\n")
    assert _validate(tmp_path / "g.yaml") == []
    (tmp_path / "h.yaml").write_text(HEAD + _inline(times / 3, 15 * xs))  # 300 mm in 1/3 s: too fast
    slow_rate = [f.message for f in _limits(_validate(tmp_path / "h.yaml", rate_hz=1000.0))]
    fast_rate = [f.message for f in _limits(_validate(tmp_path / "h.yaml", rate_hz=2000.0))]
    assert slow_rate and slow_rate == fast_rate


def test_times_from_t0_hold_the_first_pose(tmp_path: Path) -> None:
    """A first time t0 > 0 is honoured: the robot holds the first pose for t0, then moves."""
    times = 0.25 + np.arange(21) * 0.01
    tau = (times - times[0]) / (times[-1] - times[0])
    xs = 2.0 * (10 * tau**3 - 15 * tau**4 + 6 * tau**5)
    (tmp_path / "i.yaml").write_text(HEAD + _inline(times, xs))
    trajectory = load_trajectory(tmp_path / "i.yaml")
    sampled = sample_trajectory(load_robot("hexa"), trajectory)
    assert sampled.duration_s == pytest.approx(times[-1])
    held = sampled.times < 0.25
    assert np.abs(sampled.poses[held, 0]).max() < 1e-12
    assert np.abs(sampled.joint_velocity[held]).max() < 1e-9
    k = int(np.argmin(np.abs(sampled.times - 0.35)))  # mid-move: the pose of the row at 0.35 s
    assert sampled.poses[k, 0] == pytest.approx(xs[10] * 1e-3, abs=1e-9)
    assert validate_file(str(tmp_path / "i.yaml"), ValidationOptions(escapes=False)).status == "safe"
    # ... and a step that moves at speed from t0 jumps from the hold: a finding at its first row
    (tmp_path / "j.yaml").write_text(HEAD + _inline(times, 150.0 * (times - times[0])))
    limits = _limits(_validate(tmp_path / "j.yaml"))
    assert limits[0].line == 9 and limits[0].start_s == pytest.approx(0.25, abs=1e-3)
