"""The workspace box ``robot show`` prints: reach along x, y, z through home at the home attitude."""

from __future__ import annotations

import json

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.kinematics.inverse import leg_limits, solve_legs
from hexa_check.robot.loader import load_robot
from hexa_check.robot.model import Robot
from hexa_check.robot.workspace import WorkspaceBox, workspace_box


@pytest.fixture(scope="module")
def robot() -> Robot:
    return load_robot("hexa")


@pytest.fixture(scope="module")
def box(robot: Robot) -> WorkspaceBox:
    return workspace_box(robot)


@pytest.mark.parametrize("axis", [0, 1, 2])
@pytest.mark.parametrize("side", [-1, 1])
def test_each_face_is_inside_and_just_beyond_is_outside(robot: Robot, box: WorkspaceBox, axis: int, side: int) -> None:
    face = box.face(axis, side)
    beyond = face.copy()
    beyond[axis] += side * 10 * box.tolerance_m  # 10 um further out
    legs = solve_legs(robot, np.array([face, beyond]))
    assert legs.within_limits.tolist() == [True, False]
    # at the face every rod closes literally: |C_i - B_i| = l_i, with the arm's length |B_i - A_i| = a_i
    geometry = robot.geometry
    rods = np.linalg.norm(legs.platform_joints[0] - legs.elbows[0], axis=1)
    arms = np.linalg.norm(legs.elbows[0] - geometry.base_joints, axis=1)
    np.testing.assert_allclose(rods, geometry.rod_lengths, atol=1e-12)
    np.testing.assert_allclose(arms, geometry.arm_lengths, atol=1e-12)
    assert (face[3:] == robot.home_pose[3:]).all()
    assert np.delete(face[:3], axis).tolist() == np.delete(robot.home_pose[:3], axis).tolist()


@pytest.mark.parametrize("axis", [0, 1, 2])
def test_dense_scan_through_home_agrees_with_the_box(robot: Robot, box: WorkspaceBox, axis: int) -> None:
    """Dense sampling at 0.1 mm (independent of the scan and bisection): inside between the faces,
    and the first sample outside beyond each face lies within 0.1 mm of it."""
    step = 1e-4
    coordinate = np.arange(-0.8, 0.8, step) + robot.home_pose[axis]
    poses = np.repeat(robot.home_pose[None, :], coordinate.size, axis=0)
    poses[:, axis] = coordinate
    inside = leg_limits(robot, poses).within_limits
    home = int(np.argmin(np.abs(coordinate - robot.home_pose[axis])))
    outside_above = home + int(np.argmin(inside[home:]))
    outside_below = home - int(np.argmin(inside[home::-1]))
    assert abs(coordinate[outside_above] - box.upper[axis]) <= step
    assert abs(coordinate[outside_below] - box.lower[axis]) <= step
    between = (coordinate >= box.lower[axis]) & (coordinate <= box.upper[axis])
    assert inside[between].all()


def test_builtin_box_figures(box: WorkspaceBox) -> None:
    """The built-in robot's reach (what the README's Conventions section quotes), to 0.1 mm."""
    np.testing.assert_allclose(box.lower * 1e3, [-332.6, -346.5, -30.6], atol=0.06)
    np.testing.assert_allclose(box.upper * 1e3, [332.6, 331.3, 651.7], atol=0.06)


def test_robot_show_prints_the_box(box: WorkspaceBox, capsys: pytest.CaptureFixture[str]) -> None:
    assert run(["robot", "show", "--robot", "hexa"]) == 0
    out = capsys.readouterr().out
    assert f"reach through home at the home attitude (joints inside their limits; I not checked): {box.text()}" in out
    assert run(["robot", "show", "--robot", "hexa", "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)["workspace_box"]
    assert shown == {"lower_m": box.lower.tolist(), "upper_m": box.upper.tolist(), "attitude": "home"}
