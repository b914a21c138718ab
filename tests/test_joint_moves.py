"""Joint moves (``joint``, ``ptp``): timing against Ruckig's 6-DOF phase synchronisation, the
platform path by direct kinematics (the singular dip a linear move does not have), fail-closed
DK losses, joint-limit errors, the schema and the slowdown proposal."""

from __future__ import annotations

import textwrap
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from hexa_check.errors import InputError
from hexa_check.index.measure import index_with_status
from hexa_check.kinematics.inverse import leg_limits
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.timing.joint import JointPath, poses_along
from hexa_check.trajectory import spec
from hexa_check.trajectory.loader import parse_trajectory
from hexa_check.trajectory.model import dump_trajectory_yaml
from hexa_check.trajectory.schema import json_schema
from hexa_check.validation import validate_trajectory
from hexa_check.yaml_source import load_yaml_text

ROBOT = load_robot("hexa")
# Two safe poses (I 0.0359 m and 0.0336 m) found by a random search over the workspace: the straight
# line between them stays above 0.0336 m, the joint-space line dips to 0.0199 m (at s = 0.57).
A = "[-65, -20, 456, 31, -1.5, -21.5]"
B = "[139, 110, 379, -19.5, 40, -5.5]"


def _si(text: str) -> np.ndarray:
    values = np.array(yaml.safe_load(text), dtype=float)
    return np.r_[values[:3] / 1000, np.radians(values[3:])]


def _traj(segments: str, start: str = A, file: str = "prog.yaml"):  # type: ignore[no-untyped-def]
    text = f"version: 1\nrobot: hexa\nunits: {{length: mm, angle: deg}}\nstart: {start}\nsegments:\n"
    text += textwrap.indent(textwrap.dedent(segments), "  ")
    return parse_trajectory(load_yaml_text(text, file, "trajectory file"), file)


def test_joint_profile_matches_ruckig_phase_synchronisation() -> None:
    from ruckig import InputParameter, Ruckig, Synchronization, Trajectory

    traj = _traj(f"- ptp: {{to: {B}, speed: 0.3}}\n")
    samples = sample_trajectory(ROBOT, traj)
    piece = samples.pieces[0]
    assert isinstance(piece.path, JointPath) and piece.profile is not None
    q0, q1 = piece.path.q_start, piece.path.q_end
    lim = ROBOT.motion_limits
    otg, inp, ref = Ruckig(6), InputParameter(6), Trajectory(6)
    inp.current_position, inp.target_position = q0.tolist(), q1.tolist()
    inp.current_velocity = inp.current_acceleration = inp.target_velocity = inp.target_acceleration = [0.0] * 6
    inp.max_velocity = (lim.velocity * 0.3).tolist()
    inp.max_acceleration = (lim.acceleration * 0.3**2).tolist()
    inp.max_jerk = (lim.jerk * 0.3**3).tolist()
    inp.synchronization = Synchronization.Phase
    otg.calculate(inp, ref)
    assert piece.duration_s == pytest.approx(ref.duration, rel=1e-9)
    times = np.linspace(0.0, ref.duration, 101)
    s, s_dot, _ = piece.profile.evaluate(times)
    expected = np.array([ref.at_time(t)[0] for t in times])
    expected_v = np.array([ref.at_time(t)[1] for t in times])
    assert np.abs(q0 + s[:, None] * (q1 - q0) - expected).max() < 1e-9
    assert np.abs(s_dot[:, None] * (q1 - q0) - expected_v).max() < 1e-9


def test_sampled_joints_follow_the_joint_line() -> None:
    traj = _traj(f"- ptp: {{to: {B}, duration: 2.5}}\n")
    samples = sample_trajectory(ROBOT, traj)
    piece = samples.pieces[0]
    assert isinstance(piece.path, JointPath) and piece.profile is not None
    assert piece.duration_s == pytest.approx(2.5)
    s, s_dot, _ = piece.profile.evaluate(samples.times)
    dq = piece.path.q_end - piece.path.q_start
    # IK of the DK poses gives the commanded joints back
    assert np.abs(samples.joints - (piece.path.q_start + s[:, None] * dq)).max() < 1e-9
    # the sampler's rates against central differences of the sampled joints in time (1 ms)
    dt = np.diff(samples.times)
    central = (samples.joints[2:] - samples.joints[:-2]) / (dt[1:] + dt[:-1])[:, None]
    jerk = float(ROBOT.motion_limits.jerk.max())  # central differences err by up to dt^2 |jerk| / 6
    assert np.abs(samples.joint_velocity[1:-1] - central).max() < 2 * 1e-6 * jerk / 6
    accel = np.diff(samples.joints, 2, axis=0) / (dt[1:, None] * dt[:-1, None])
    assert np.abs(samples.joint_acceleration[1:-1] - accel).max() < 0.05 * np.abs(samples.joint_acceleration).max()
    assert s_dot.max() > 0
    assert np.abs(samples.poses[-1] - _si(B)).max() < 1e-9  # ptp ends on its target pose


def test_joint_move_between_safe_poses_finds_the_singular_dip_a_linear_move_does_not_have() -> None:
    ends, _ = index_with_status(ROBOT, np.array([_si(A), _si(B)]))
    assert ends.min() > ROBOT.release_threshold_m  # both ends safe
    joint = validate_trajectory(ROBOT, _traj(f"- ptp: {{to: {B}, speed: 0.2}}\n"))
    linear = validate_trajectory(ROBOT, _traj(f"- linear: {{to: {B}, speed: 50, angular_speed: 10}}\n"))
    assert joint.status == "unsafe" and joint.index_min is not None
    assert joint.index_min == pytest.approx(0.0199, abs=2e-4)
    assert [f.cause for f in joint.findings] == ["index"] and joint.findings[0].line == 6
    assert linear.status == "safe" and linear.index_min is not None and linear.index_min > 0.0335
    # the same joint target written as joint angles gives the same path
    q_b = np.degrees(leg_limits(ROBOT, _si(B)[None]).joints[0])
    as_joints = validate_trajectory(ROBOT, _traj(f"- joint: {{to: {q_b.tolist()}, speed: 0.2}}\n"))
    assert as_joints.index_min == pytest.approx(joint.index_min, abs=1e-12)


def _other_elbow(pose: np.ndarray, leg: int) -> np.ndarray:
    """Joint angles of ``pose`` with leg ``leg`` on the other elbow branch: q' = 2 atan2(Q, P) - q."""
    g = ROBOT.geometry
    q = leg_limits(ROBOT, pose[None]).joints[0].copy()
    d = pose[:3] + rpy_to_matrix(pose[3:]) @ g.platform_joints[leg] - g.base_joints[leg]
    alpha = np.arctan2(d @ g.arm_normal[leg], d @ g.arm_zero[leg])
    q[leg] = 2 * alpha - q[leg]
    return q


def test_dk_on_another_elbow_branch_or_nan_is_unresolved_from_there_on() -> None:
    pose = _si(A)
    q = leg_limits(ROBOT, pose[None]).joints[0]
    q_other = _other_elbow(pose, 2)
    assert abs(q_other[2] - q[2]) > 0.1
    assert np.isnan(poses_along(ROBOT, q_other[None], pose)).all()
    assert np.isfinite(poses_along(ROBOT, q[None], pose)).all()
    line = q + np.linspace(0, 0.05, 5)[:, None]
    line[2, 0] = np.nan
    out = poses_along(ROBOT, line, pose)
    assert np.isfinite(out[:2]).all() and np.isnan(out[2:]).all()


def test_a_lost_joint_move_is_an_unreachable_finding() -> None:
    # a joint step built directly (the loader refuses such a target), on a robot whose joint limits
    # let leg 3 reach its other elbow branch: the samples past the loss are unreachable
    wide = replace(ROBOT, joint_limits=np.array([[-np.pi, np.pi]] * 6))
    traj = _traj("- joint: {to: [37.917, 45.836, 60.983, 60.559, 35.401, 49.287], duration: 1}\n")
    pose = _si(A)
    bad = replace(traj.steps[0], joints=_other_elbow(pose, 2), target=pose)
    samples = sample_trajectory(wide, replace(traj, steps=(bad,)))
    lost = np.flatnonzero(np.isnan(samples.poses[:, 0]))
    assert lost.size and lost[-1] == samples.times.size - 1 and np.all(np.diff(lost) == 1)  # from the loss on
    result = validate_trajectory(wide, replace(traj, steps=(bad,)))
    assert result.status == "unsafe"
    # one run of findings reaches the end of the move: the lost samples are never counted as safe
    # (main names a run after its first failure, here the dip of I on the way to the lost pose)
    assert result.findings and result.findings[-1].end_s == pytest.approx(samples.duration_s)
    assert {f.cause for f in result.findings} <= {"unreachable", "index", "joint_limit"}


@pytest.mark.parametrize(
    ("segment", "line", "fragment"),
    [
        (
            "- joint: {to: [37, 45, 120, 60, 35, 49], speed: 0.5}",
            6,
            "joint 3 at 120 deg is outside its limits [-30, 100] deg",
        ),
        ("- joint: {to: [37, 45, 60, 60, 35], speed: 0.5}", 6, "segments[0].joint.to: expected a list of 6 numbers"),
        (
            "- joint: {to: [37, 45, 60, 60, 35, 49], speed: 1.5}",
            6,
            "segments[0].joint.speed (a fraction of the motion limits)",
        ),
        ("- joint: {to: [37, 45, 60, 60, 35, 49]}", 6, "segments[0].joint: no timing"),
        ("- joint: {to: [37, 45, 60, 60, 35, 49], sped: 0.5}", 6, "did you mean 'speed'"),
        ("- ptp: {to: [0, 0, 420, 0, 0, 0], duration: 1, speed: 0.5}", 6, "both duration and speed"),
        ("- ptp: {to: [900, 0, 420, 0, 0, 0], speed: 0.5}", 6, "segments[0].ptp.to: the target pose is not reachable"),
    ],
)
def test_bad_joint_steps_are_located(segment: str, line: int, fragment: str) -> None:
    with pytest.raises(InputError) as info:
        traj = _traj(segment + "\n", start="[0, 0, 420, 0, 0, 0]")
        sample_trajectory(ROBOT, traj)
    assert info.value.line == line and fragment in str(info.value), str(info.value)


def test_joint_round_trip_and_slowdown() -> None:
    from hexa_check.proposals.slowdown import scaled_step

    traj = _traj(
        f"- ptp: {{to: {B}, speed: 0.4}}\n- joint: {{to: [37.917, 45.836, 60.983, 60.559, 35.401, 49.287], "
        "angular_speed: 30}\n"
    )
    again = parse_trajectory(load_yaml_text(dump_trajectory_yaml(traj), "again.yaml", "trajectory file"), "again.yaml")
    for old, new in zip(traj.steps, again.steps, strict=True):
        assert old.kind == new.kind and old.speed_fraction == new.speed_fraction
        assert np.abs(np.asarray(old.target) - np.asarray(new.target)).max() < 1e-12
    slow = scaled_step(traj.steps[0], 0.5)
    assert slow.speed_fraction == pytest.approx(0.2)
    slower = scaled_step(traj.steps[1], 0.5)
    assert slower.speed_fraction == pytest.approx(0.5) and slower.angular_speed_rps == pytest.approx(np.radians(15))
    fast = sample_trajectory(ROBOT, replace(traj, steps=traj.steps[1:])).duration_s
    slowed = sample_trajectory(ROBOT, replace(traj, steps=(slower,))).duration_s
    assert slowed == pytest.approx(2 * fast, rel=1e-3)  # time scaling by 1/factor


def test_schema_has_the_joint_kinds() -> None:
    defs = json_schema()["$defs"]
    assert set(defs["joint"]["properties"]) == set(spec.JOINT_KEYS)
    assert set(defs["ptp"]["properties"]) == set(spec.PTP_KEYS)
    assert defs["joint"]["properties"]["speed"]["maximum"] == 1


def test_shipped_joint_example_is_unsafe_at_its_ptp_and_joint_lines() -> None:
    path = Path(__file__).parents[1] / "trajectories" / "joint_move_singular.yaml"
    from hexa_check.trajectory.loader import load_trajectory

    result = validate_trajectory(ROBOT, load_trajectory(path))
    assert result.status == "unsafe"
    assert sorted({f.line for f in result.findings}) == [13, 15]


def test_joint_moves_are_not_reshaped_and_say_so() -> None:
    from hexa_check.proposals.reshape import find_reshape

    samples = sample_trajectory(ROBOT, _traj(f"- ptp: {{to: {B}, speed: 0.2}}\n"))
    reshape = find_reshape(ROBOT, samples, 0)
    assert reshape.step is None and "line 6: ptp moves are not reshaped" in reshape.summary


def test_full_speed_joint_move_stays_within_and_reaches_the_motion_limits() -> None:
    samples = sample_trajectory(ROBOT, _traj(f"- ptp: {{to: {B}, speed: 1}}\n"))
    lim = ROBOT.motion_limits
    velocity = np.abs(samples.joint_velocity) / lim.velocity
    acceleration = np.abs(samples.joint_acceleration) / lim.acceleration
    assert velocity.max() <= 1 + 1e-6 and acceleration.max() <= 1 + 1e-3
    assert max(velocity.max(), acceleration.max()) > 0.99  # time-optimal: one limit is reached
    assert not samples.over_motion_limits.any() and not samples.limit_notes


def test_joint_move_periods_are_proven_and_the_bound_holds_between_samples() -> None:
    from hexa_check.certification import certify_path

    traj = _traj("- ptp: {to: [30, 20, 450, 0, 0, 10], speed: 0.5}\n", start="[0, 0, 420, 0, 0, 0]")
    samples = sample_trajectory(ROBOT, traj)
    certificate = certify_path(samples, ROBOT.stop_threshold_m)
    assert np.isfinite(certificate.index_bound).all() and not certificate.uncertified.any()
    # dense reference: 16 points per period on the joint line, by DK
    piece = samples.pieces[0]
    assert isinstance(piece.path, JointPath) and piece.profile is not None
    fine_t = np.linspace(0.0, piece.duration_s, 16 * samples.times.size)
    s, _, _ = piece.profile.evaluate(fine_t)
    dense, _ = index_with_status(ROBOT, piece.path.poses(s))
    period = np.clip(np.searchsorted(samples.times, fine_t, side="right") - 1, 0, samples.times.size - 2)
    assert (certificate.index_bound[period] <= dense + 1e-12).all()


def test_a_joint_move_on_a_slow_controller_keeps_its_poses(tmp_path: Path) -> None:
    """A ptp move to pitch 23 deg on a 100 Hz robot: its samples are 10 ms apart and their steps
    grow several-fold from one to the next as the move accelerates, which the direct kinematics'
    branch-jump check took for jumps (an audit's case: "unreachable" from 0.03 s, lowest I
    37 mm too high). Reference: the same move sampled at 1 kHz, whose poses at the common times
    must be the 100 Hz ones; and the IK of each pose gives back the joints of the line."""
    from hexa_check.robot.loader import load_robot
    from hexa_check.sampling import sample_trajectory
    from hexa_check.trajectory import load_trajectory

    builtin = Path(__file__).parents[1] / "hexa_check" / "robot" / "builtin" / "hexa.yaml"
    robot_file = tmp_path / "slow.yaml"
    robot_file.write_text(builtin.read_text().replace("controller: {rate_hz: 1000,", "controller: {rate_hz: 100,"))
    body = "units: {length: mm, angle: deg}\nstart: [0, 0, 450, 0, 0, 0]\nsegments:\n"
    body += "  - ptp: {to: [0, 0, 400, 0, 23, 0], speed: 0.6}\n"
    slow = tmp_path / "slow_ptp.yaml"
    slow.write_text(f"version: 1\nrobot: {robot_file}\n" + body)
    fast = tmp_path / "fast_ptp.yaml"
    fast.write_text(f"version: 1\nrobot: {robot_file}\nrate: 1000\n" + body)
    robot = load_robot(robot_file)
    coarse = sample_trajectory(robot, load_trajectory(slow))
    fine = sample_trajectory(robot, load_trajectory(fast), rate_hz=1000.0)
    assert coarse.times.size == 30 and np.isfinite(coarse.poses).all()
    common = np.searchsorted(fine.times, coarse.times[:-1] - 1e-12)  # the last sample: the end of the move
    np.testing.assert_allclose(coarse.poses[:-1], fine.poses[common], atol=1e-9)
    np.testing.assert_allclose(leg_limits(robot, coarse.poses).joints, coarse.joints, atol=1e-9)
    assert float(np.nanmin(coarse.index)) == pytest.approx(float(np.nanmin(fine.index)), abs=2e-4)
