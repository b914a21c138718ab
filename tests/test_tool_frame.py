"""Tool frame: programme poses are TCP poses; the platform pose differs from the TCP pose exactly
by the tool offset at every sample (checked with rotation matrices built here); the robot file
sets a tool, a programme overrides it, and reports say which frame."""

from __future__ import annotations

import textwrap
from dataclasses import replace
from importlib import resources

import numpy as np
import pytest

from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.loader import load_robot, parse_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory.loader import parse_trajectory
from hexa_check.trajectory.model import dump_trajectory_yaml
from hexa_check.validation import validate_trajectory
from hexa_check.yaml_source import load_yaml_text

ROBOT = load_robot("hexa")
TOOL_MM_DEG = [10, -5, 80, 5, -3, 20]
SEGMENTS = """\
- linear: {to: [30, 0, 510, 10, 0, 0], speed: 100, angular_speed: 30}
- ptp: {to: [0, 20, 500, 0, 5, 0], speed: 0.3}
- joint: {to: [40, 40, 40, 40, 40, 40], speed: 0.3}
- circular: {via: [10, 10, 480, 0, 0, 0], to: [20, 0, 490, 0, 0, 0], speed: 50}
- samples: {times: [0, 0.5, 1], poses: [[20, 0, 490, 0, 0, 0], [25, 0, 495, 2, 0, 0], [30, 0, 500, 0, 0, 0]]}
"""


def _traj(tool: list[float] | None = TOOL_MM_DEG, segments: str = SEGMENTS):  # type: ignore[no-untyped-def]
    head = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
    if tool is not None:
        head += f"tool: {tool}\n"
    text = head + "start: [0, 0, 500, 0, 0, 0]\nsegments:\n" + textwrap.indent(segments, "  ")
    return parse_trajectory(load_yaml_text(text, "tool.yaml", "trajectory file"), "tool.yaml")


def _si(pose: list[float]) -> np.ndarray:
    return np.r_[np.array(pose[:3]) / 1000, np.radians(pose[3:])]


def _offset_residual(platform: np.ndarray, tcp: np.ndarray, tool: np.ndarray) -> tuple[float, float]:
    """Largest |R_p R_tool - R_tcp| and |p_p + R_p t_tool - p_tcp| [m] over the samples."""
    R_p, R_tcp, R_tool = rpy_to_matrix(platform[:, 3:]), rpy_to_matrix(tcp[:, 3:]), rpy_to_matrix(tool[3:])
    rotation = np.abs(R_p @ R_tool - R_tcp).max()
    position = np.abs(platform[:, :3] + R_p @ tool[:3] - tcp[:, :3]).max()
    return float(rotation), float(position)


def test_tcp_and_platform_differ_exactly_by_the_tool_at_every_sample() -> None:
    samples = sample_trajectory(ROBOT, _traj())
    assert samples.tcp_poses is not None and samples.tool is not None
    assert np.isfinite(samples.poses).all()
    assert np.abs(samples.tool - _si(TOOL_MM_DEG)).max() < 1e-15
    rotation, position = _offset_residual(samples.poses, samples.tcp_poses, _si(TOOL_MM_DEG))
    assert rotation < 1e-12 and position < 1e-12
    # the platform really moved off the programme's poses (by the 80 mm tool and more)
    assert np.abs(samples.poses[:, 2] - samples.tcp_poses[:, 2]).min() > 0.07
    # programme poses are TCP poses: the linear move's TCP runs on the straight line, from start to target
    on_linear = samples.step_of_sample == 0
    tcp = samples.tcp_poses[on_linear, :3]
    a, b = _si([0, 0, 500, 0, 0, 0])[:3], _si([30, 0, 510, 10, 0, 0])[:3]
    off_line = np.linalg.norm(np.cross(tcp - a, b - a), axis=1) / np.linalg.norm(b - a)
    assert off_line.max() < 1e-12
    platform = samples.poses[on_linear, :3]
    assert (np.linalg.norm(np.cross(platform - a, b - a), axis=1) / np.linalg.norm(b - a)).max() > 1e-3
    # the ptp ends on its TCP target (by direct kinematics)
    ptp_end = np.flatnonzero(samples.step_of_sample == 1)[-1]
    assert np.abs(samples.tcp_poses[ptp_end] - _si([0, 20, 500, 0, 5, 0])).max() < 1e-8  # DK to 1e-12 m residual


def test_joint_step_ends_where_the_loader_said_with_the_tool() -> None:
    traj = _traj()
    samples = sample_trajectory(ROBOT, traj)
    assert samples.tcp_poses is not None
    joint_end = np.flatnonzero(samples.step_of_sample == 2)[-1]
    assert np.abs(samples.tcp_poses[joint_end] - np.asarray(traj.steps[2].target)).max() < 1e-8  # two DK runs
    assert np.abs(samples.joints[joint_end] - np.radians(40)).max() < 1e-8  # the profile ends at s = 1 to ~1e-9


def test_no_tool_keeps_the_platform_frame() -> None:
    samples = sample_trajectory(ROBOT, _traj(tool=None))
    assert samples.tool is None and samples.tcp_poses is None
    zero = sample_trajectory(ROBOT, _traj(tool=[0, 0, 0, 0, 0, 0]))
    assert zero.tcp_poses is None and np.array_equal(zero.poses, samples.poses)


def test_robot_file_tool_and_programme_override() -> None:
    text = resources.files("hexa_check.robot.builtin").joinpath("hexa.yaml").read_text("utf-8")
    robot = parse_robot(load_yaml_text(text + "tool: [0, 0, 0.05, 0, 0, 0]\n", "r.yaml", "robot file"), "r.yaml")
    assert np.abs(robot.tool - [0, 0, 0.05, 0, 0, 0]).max() == 0
    from_robot = sample_trajectory(robot, _traj(tool=None))
    assert from_robot.tool is not None and from_robot.tcp_poses is not None
    assert _offset_residual(from_robot.poses, from_robot.tcp_poses, np.array([0, 0, 0.05, 0, 0, 0]))[1] < 1e-12
    overridden = sample_trajectory(robot, _traj())
    assert overridden.tool is not None and np.abs(overridden.tool - _si(TOOL_MM_DEG)).max() < 1e-15
    result = validate_trajectory(robot, _traj(tool=None))
    assert (
        result.policy is not None and "poses TCP, tool [0 0 50 mm, 0 0 0 deg] (robot file)" in result.policy.summary()
    )


def test_reports_say_which_frame_and_the_tool_round_trips() -> None:
    traj = _traj()
    result = validate_trajectory(ROBOT, traj)
    assert result.policy is not None
    assert "poses TCP, tool [10 -5 80 mm, 5 -3 20 deg] (tool.yaml:4)" in result.policy.summary()
    as_json = result.policy.as_json()
    assert as_json["pose_frame"] == "tcp" and as_json["tool"] == pytest.approx(list(_si(TOOL_MM_DEG)), abs=1e-15)
    plain = validate_trajectory(ROBOT, _traj(tool=None))
    assert plain.policy is not None and "tool" not in plain.policy.summary() and "tool" not in plain.policy.as_json()
    again = parse_trajectory(load_yaml_text(dump_trajectory_yaml(traj), "a.yaml", "trajectory file"), "a.yaml")
    assert again.tool is not None and np.abs(again.tool - np.asarray(traj.tool)).max() < 1e-15
    assert replace(traj, tool=None).tool is None


def test_samples_motion_check_uses_platform_poses_with_a_tool() -> None:
    # TCP 250 mm below the platform: z = 720 mm is the TCP's (the platform at 470 mm);
    # read as a platform pose it is out of reach (the samples motion check did so: fails without the tool hook)
    segments = (
        "- samples: {times: [0, 0.5, 1], poses: [[0, 0, 720, 0, 0, 0], [5, 0, 722, 0, 0, 0], [10, 0, 725, 0, 0, 0]]}\n"
    )
    text = HEAD_TOOL.format(start="[0, 0, 720, 0, 0, 0]") + textwrap.indent(segments, "  ")
    traj = parse_trajectory(load_yaml_text(text, "tcp.yaml", "trajectory file"), "tcp.yaml")
    samples = sample_trajectory(ROBOT, traj)
    assert not samples.limit_notes, samples.limit_notes
    assert validate_trajectory(ROBOT, traj).status == "safe"


HEAD_TOOL = (
    "version: 1\nrobot: hexa\nunits: {{length: mm, angle: deg}}\ntool: [0, 0, 250, 0, 0, 0]\n"
    "start: {start}\nsegments:\n"
)


@pytest.mark.parametrize("tool", [None, TOOL_MM_DEG], ids=["no tool", "tool"])
def test_path_stop_poses_are_the_sampled_platform_poses(tool: list[float] | None) -> None:
    """A path stop moves the platform along the programme: at the sample times, the poses it
    reads back from the programmed path are the sampled platform poses, for every step kind
    (linear, ptp, joint, circular, samples), with and without a tool (the tool was once applied
    to linear moves as if TCP poses were platform poses, and joint moves read their line at
    the wrong parameter)."""
    from hexa_check.braking.path_stop import programme_poses

    samples = sample_trajectory(ROBOT, _traj(tool))
    read_back = programme_poses(samples, samples.times)
    finite = np.isfinite(samples.poses).all(axis=1)
    assert finite.mean() > 0.99
    np.testing.assert_allclose(read_back[finite, :3], samples.poses[finite, :3], atol=1e-9)
    np.testing.assert_allclose(read_back[finite, 3:], samples.poses[finite, 3:], atol=1e-9)


def test_a_move_of_the_tcp_is_timed_for_the_platform_it_moves() -> None:
    """A roll about a TCP 600 mm from the platform, capped only by its angular speed: the timing
    took the TCP poses for platform poses, so the platform's joints broke the jerk limit (an
    audit's case: three false ``limits`` findings). Reference: finite differences of the
    sampled joints (the platform's, by the IK)."""
    text = textwrap.dedent(
        """\
        version: 1
        robot: hexapod
        units: {length: mm, angle: deg}
        tool: [0, 0, 600, 0, 0, 0]
        start: [0, 0, 1100, 0, 0, 0]
        segments:
          - linear: {to: [0, 0, 1100, 8, 0, 0], angular_speed: 2}
          - dwell: 0.1
        """
    )
    robot = load_robot("hexapod")
    doc = load_yaml_text(text, "tool_roll.yaml", "trajectory file")
    samples = sample_trajectory(robot, parse_trajectory(doc, "tool_roll.yaml"))
    assert not samples.limit_notes and not samples.over_motion_limits.any()
    jerk = np.abs(np.diff(samples.joint_acceleration, axis=0) / np.diff(samples.times)[:, None])
    assert (jerk / robot.motion_limits.jerk).max() <= 1.0 + 1e-3
    velocity = np.abs(np.gradient(samples.joints, samples.times, axis=0))
    assert (velocity / robot.motion_limits.velocity).max() <= 1.0 + 1e-3
