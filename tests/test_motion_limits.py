"""Motion limits of the programmed motion (hexa_check.motion_limits): jerk, and check points
at most 1 ms apart whatever the controller rate.

References: finite differences of the sampled joints at 10 kHz (the blend), the spline's joint
velocity evaluated densely by the IK (the samples step), hand-made rate tables (the kernel).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.motion_limits import MOTION_STEP_S, figure, motion_excess
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

HEXA = (Path(__file__).parents[1] / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()
#: two moves blended: each keeps its jerk, their sum at the handover does not (an audit's case)
BLEND = (
    "version: 1\nrobot: {robot}\nunits: {{length: mm, angle: deg}}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
    "  - linear: {{to: [-64.39, -30.64, 449.05, 0, 0, 0], speed: 269.5, blend: 14.28}}\n"
    "  - linear: {{to: [-88.77, -69.53, 446.19, 0, 0, 0], speed: 269.5}}\n"
)
#: one samples step whose spline peaks between check points one 0.5 s period apart
SPLINE = (
    "version: 1\nrobot: {robot}\nunits: {{length: mm, angle: deg}}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
    "  - samples:\n      times: [0, 0.33, 1.14, 1.94]\n      poses:\n"
    "        - [0, 0, 450, 0, 0, 0]\n        - [0, 0, 449.19, 0, 0, 0]\n"
    "        - [0, 0, 451.85, 0, 0, 0]\n        - [0, 0, 453.32, 0, 0, 0]\n"
)


def _robot(path: Path, rate_hz: int, velocity_deg_s: float = 180) -> Path:
    text = HEXA.replace("controller: {rate_hz: 1000,", f"controller: {{rate_hz: {rate_hz},")
    text = text.replace("motion: {velocity: 180,", f"motion: {{velocity: {velocity_deg_s:g},")
    path.write_text(text)
    return path


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_a_blend_whose_jerks_add_beyond_the_limit_is_a_limits_finding(tmp_path: Path) -> None:
    robot = load_robot("hexa")
    dense = load_trajectory(_write(tmp_path / "dense.yaml", BLEND.format(robot="hexa") + "rate: 10000\n"))
    samples = sample_trajectory(robot, dense)
    reference = np.abs(np.diff(samples.joint_acceleration, axis=0) / np.diff(samples.times)[:, None])
    ratio = reference / robot.motion_limits.jerk
    assert ratio.max() > 1.5  # the reference: 1.8x the jerk limit in the overlap
    assert (np.abs(samples.joint_velocity) / robot.motion_limits.velocity).max() < 0.5
    assert (np.abs(samples.joint_acceleration) / robot.motion_limits.acceleration).max() < 0.9
    leg = int(np.unravel_index(int(np.argmax(ratio)), ratio.shape)[1])
    source = _write(tmp_path / "blend.yaml", BLEND.format(robot="hexa"))
    report = tmp_path / "r.json"
    assert run(["validate", str(source), "--no-escape", "--format", "json", "-o", str(report)]) == 1
    import json

    (segment,) = json.loads(report.read_text())["trajectories"][0]["segments"]
    assert segment["cause"] == "limits"
    assert f"leg {leg + 1} at " in segment["message"] and "jerk (limit 60000 deg/s^3)" in segment["message"]
    shown = float(segment["message"].split(f"leg {leg + 1} at ")[1].split()[0])
    assert abs(shown) == pytest.approx(np.degrees(reference[:, leg].max()), rel=0.01)


def test_a_slow_controller_checks_the_motion_between_its_samples(tmp_path: Path) -> None:
    """At 20 Hz the blend's jerk excess lies between two samples 50 ms apart: the check points
    subdivide every period to 1 ms, so it is found with the same figure as at 1 kHz."""
    slow = _robot(tmp_path / "slow.yaml", 20)
    fast_file = _write(tmp_path / "f.yaml", BLEND.format(robot="hexa"))
    slow_file = _write(tmp_path / "s.yaml", BLEND.format(robot=slow))
    fast = sample_trajectory(load_robot("hexa"), load_trajectory(fast_file))
    samples = sample_trajectory(load_robot(slow), load_trajectory(slow_file))
    assert samples.times.size < 12 and samples.motion is not None and fast.motion is not None
    # what the samples alone show: no mean jerk of a 50 ms period is beyond the limit
    coarse = np.abs(np.diff(samples.joint_acceleration, axis=0) / np.diff(samples.times)[:, None])
    assert coarse.max() < samples.robot.motion_limits.jerk.max()
    motion = samples.motion
    assert motion.rows.size and motion.kind[0] == 2  # jerk
    worst = int(np.nanargmax(motion.ratio))
    assert motion.ratio[worst] == pytest.approx(np.nanmax(fast.motion.ratio), rel=1e-3)
    k = motion.rows[worst]
    assert samples.times[k] <= motion.time_s[worst] < samples.times[k + 1]


def test_a_samples_step_on_a_slow_controller_is_checked_between_its_periods(tmp_path: Path) -> None:
    """The spline's velocity peaks between two 2 Hz check points (0.996 of the limit there,
    1.17 at the peak): checked every 1 ms it is a limits finding, with the peak's figure."""
    from hexa_check.timing.plan import time_steps
    from hexa_check.timing.samples_motion import joint_rates

    robot_file = _robot(tmp_path / "slow.yaml", 2, velocity_deg_s=0.5)
    robot = load_robot(robot_file)
    source = _write(tmp_path / "spline.yaml", SPLINE.format(robot=robot_file))
    pieces, _ = time_steps(robot, load_trajectory(source))
    clock, qd, _, _ = joint_rates(robot, pieces[0].path)
    assert np.max(np.diff(clock)) <= MOTION_STEP_S * (1 + 1e-9)
    # the reference: the spline's joint velocity by central differences of the IK at 0.1 ms
    path = pieces[0].path
    t = np.linspace(0.0, 1.94, 19_401)
    from hexa_check.kinematics.inverse import leg_limits

    q = leg_limits(robot, path.poses(t)).joints
    peak = np.abs(np.gradient(q, t, axis=0)).max()
    assert peak / robot.motion_limits.velocity[0] > 1.15
    assert np.abs(qd).max() == pytest.approx(peak, rel=2e-3)
    report = tmp_path / "r.json"
    assert run(["validate", str(source), "--no-escape", "--format", "json", "-o", str(report)]) == 1
    import json

    messages = [s["message"] for s in json.loads(report.read_text())["trajectories"][0]["segments"]]
    assert any("velocity (limit 0.5 deg/s)" in m for m in messages), messages
    shown = [float(m.split(" at ")[1].split()[0]) for m in messages if "velocity (limit 0.5 deg/s)" in m]
    assert shown[0] == pytest.approx(np.degrees(peak), rel=5e-3)


def test_motion_excess_reads_velocity_acceleration_and_mean_jerk() -> None:
    robot = load_robot("hexa")
    lim = robot.motion_limits
    times = np.arange(6) * 1e-3
    qd, qdd = np.zeros((6, 6)), np.zeros((6, 6))
    skipped = np.zeros(6, dtype=bool)
    clear = motion_excess(lim, times, qd, qdd, skipped)
    assert not clear.over.any() and clear.rows.size == 0
    qdd[3, 4] = 2.0 * lim.jerk[4] * 1e-3  # mean jerk of 2x the limit into sample 3 and out of it
    out = motion_excess(lim, times, qd, qdd, skipped)
    assert out.over.tolist() == [False, False, True, True, False, False] and out.rows.tolist() == [2, 3]
    assert out.kind[0] == 2 and out.leg[0] == 4 and out.value[0] == pytest.approx(2.0 * lim.jerk[4])
    assert out.ratio[0] == pytest.approx(2.0 / (1 + 1e-3))
    assert out.text(0, 5, lim) == "leg 5 at 120000 deg/s^3 jerk (limit 60000 deg/s^3) at t = 0.002 s"
    assert not motion_excess(lim, times, qd, qdd, skipped, jerk=False).over.any()
    qd[1, 0] = 1.5 * lim.velocity[0]
    both = motion_excess(lim, times, qd, qdd, skipped)
    assert both.rows.tolist() == [1, 2, 3] and both.kind[0] == 0
    assert both.value[0] == pytest.approx(1.5 * lim.velocity[0])
    assert both.text(1, 1, lim) == "leg 1 at 270 deg/s velocity (limit 180 deg/s) at t = 0.001 s"
    qd[5, 1] = np.nan  # cannot be evaluated: over (fail closed), and named first
    nan = motion_excess(lim, times, qd, qdd, skipped)
    assert nan.over[5] and np.isnan(nan.ratio[-1])
    assert "cannot be evaluated at t = 0.005 s" in nan.text(0, 5, lim)
    skipped[:] = True  # every point in a samples step: that step's own check
    assert not motion_excess(lim, times, qd, qdd, skipped).over.any()


def test_motion_excess_on_subdivided_periods_keeps_each_samples_worst_point() -> None:
    lim = load_robot("hexa").motion_limits
    times = np.array([0.0, 0.25, 0.5, 0.75, 1.0])  # 2 samples, each period in 2 points, and the last
    owner = np.array([0, 0, 1, 1, 2])
    qd = np.zeros((5, 6))
    qd[1, 2] = 1.2 * lim.velocity[2]
    qd[3, 3] = 0.5 * lim.velocity[3]
    out = motion_excess(lim, times, qd, np.zeros((5, 6)), np.zeros(5, dtype=bool), owner)
    assert out.over.tolist() == [True, False, False]
    assert (out.rows.tolist(), out.leg[0], out.time_s[0]) == ([0], 2, 0.25)


@pytest.mark.parametrize(
    ("value", "text"), [(0.5, "0.5"), (0.586, "0.586"), (24.45, "24.4"), (180.0, "180"), (-109389.4, "-109389")]
)
def test_figures_keep_small_limits_readable(value: float, text: str) -> None:
    assert figure(value) == text
