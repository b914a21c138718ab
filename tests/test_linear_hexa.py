"""6-PUS (linear-drive Hexa): the index against the literal eq. 16, gradient, IK -> DK, bounds, files.

References written here, independently of hexa_check.kinematics.pus_kernels: the slider root of
|C - A - q u| = l in plain numpy, the literal 6x6 generalised eigenproblem det(M - lambda D) = 0
(paper eq. 15/16) by scipy, central differences, dense sampling for the certified bounds.
"""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import scipy.linalg

from hexa_check.errors import InputError
from hexa_check.index.measure import index_detail, index_with_status
from hexa_check.kinematics import kernels
from hexa_check.kinematics.direct import DK_OK, direct_kinematics
from hexa_check.kinematics.inverse import leg_limits, solve_legs
from hexa_check.robot.loader import load_robot, parse_robot
from hexa_check.yaml_source import load_yaml_text

ROOT = Path(__file__).resolve().parent.parent
D = np.diag([1.0, 1.0, 1.0, 0.0, 0.0, 0.0])


@pytest.fixture(scope="module")
def robot():  # type: ignore[no-untyped-def]
    return load_robot("linear_hexa")


def _rotation(rpy: np.ndarray) -> np.ndarray:
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _sliders(robot, pose: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:  # type: ignore[no-untyped-def]
    """(q, C, s): the slider root below the platform joint, by the quadratic formula written out."""
    g = robot.geometry
    C = pose[:3] + g.platform_joints @ _rotation(pose[3:]).T
    q = np.empty(6)
    for i in range(6):
        d, u, rod = C[i] - g.rail_points[i], g.rail_directions[i], g.rod_lengths[i]
        roots = np.roots([1.0, -2.0 * d @ u, d @ d - rod**2])  # |d - q u|^2 = l^2
        q[i] = np.min(np.real(roots)) if g.slider_branch < 0 else np.max(np.real(roots))
    s = (C - g.rail_points - q[:, None] * g.rail_directions) / g.rod_lengths[:, None]
    return q, C, s


def _literal_index(robot, pose: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    _, C, s = _sliders(robot, pose)
    W = np.hstack([np.cross(C, s), s])
    lam = scipy.linalg.eigvals(W.T @ W, D)
    finite = np.sort(np.real(lam[np.isfinite(lam)]))
    assert finite.size == 3
    return float(np.sqrt(finite[0]))


def _random_reachable(robot, n: int, seed: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(seed)
    box = np.array([0.12, 0.12, 0.2, 0.7, 0.7, 1.0])
    poses = robot.home_pose + rng.uniform(-1, 1, (30 * n, 6)) * box
    picked = poses[leg_limits(robot, poses).within_limits][:n]
    assert picked.shape[0] == n
    return picked


def test_index_equals_literal_eq16_on_1000_random_reachable_poses(robot) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(robot, 1200, seed=41)
    index, status = index_with_status(robot, poses)
    assert (status == kernels.STATUS_OK).all()
    literal = np.array([_literal_index(robot, p) for p in poses])
    assert np.max(np.abs(index - literal)) < 1e-10
    assert index.min() < 0.029 < index.max()  # the sample reaches below the stop threshold


def test_sliders_closed_form(robot) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(robot, 100, seed=43)
    legs = solve_legs(robot, poses)
    for n, pose in enumerate(poses):
        q, _, s = _sliders(robot, pose)
        assert np.allclose(legs.joints[n], q, atol=1e-12) and np.allclose(legs.rods[n], s, atol=1e-12)


def test_gradient_equals_central_differences(robot) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(robot, 200, seed=47)
    detail = index_detail(robot, poses)
    simple = detail.lambdas[:, 1] - detail.lambdas[:, 0] > 1e-4 * detail.lambdas[:, 1]
    assert simple.sum() > 150
    h = 1e-6
    numeric = np.empty((poses.shape[0], 6))
    for k in range(6):
        step = np.zeros(6)
        step[k] = h
        numeric[:, k] = (index_with_status(robot, poses + step)[0] - index_with_status(robot, poses - step)[0]) / (
            2 * h
        )
    assert np.max(np.abs(detail.gradient - numeric)[simple]) < 1e-6


def test_ik_then_dk_round_trips_and_the_other_branch_is_refused(robot) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0.0, 1.0, 400)[:, None]
    start = robot.home_pose
    poses = start + t * np.array([0.06, -0.04, 0.08, 0.3, -0.25, 0.4])
    sliders = solve_legs(robot, poses).joints
    solution = direct_kinematics(robot, sliders)
    assert (solution.status == DK_OK).all()
    assert np.max(np.abs(solution.poses - poses)) < 1e-9
    # a pose whose sliders sit above their platform joints is the other working mode, not this robot's
    g = robot.geometry
    above = np.array([0.0, 0.0, 0.2, 0.0, 0.0, 0.0])
    C = above[:3] + g.platform_joints
    d = C - g.rail_points
    du = np.sum(d * g.rail_directions, axis=1)
    other = du + np.sqrt(du**2 - np.sum(d * d, axis=1) + g.rod_lengths**2)
    assert direct_kinematics(robot, other[None, :], guess=above).status[0] != DK_OK


def _constants(robot, poses):  # type: ignore[no-untyped-def]
    from hexa_check.index.bounds import pose_constants

    index, _ = index_with_status(robot, poses)
    return pose_constants(robot, poses, index, leg_limits(robot, poses))


def _dense_minima(robot, poses):  # type: ignore[no-untyped-def]
    index, status = index_with_status(robot, poses)
    assert (status == kernels.STATUS_OK).all()
    limits = leg_limits(robot, poses)
    cones = np.minimum(
        robot.universal_cone_half_angle - limits.universal_angle,
        robot.spherical_cone_half_angle - limits.spherical_angle,
    )
    return index.min(), cones.min(), limits.joint_margin.min()


@pytest.mark.parametrize("mode_name", ["PROPORTIONAL", "GENERAL"])
def test_pus_path_bound_holds_under_dense_sampling(robot, mode_name: str) -> None:  # type: ignore[no-untyped-def]
    from scipy.spatial.transform import Rotation, Slerp

    from hexa_check.index import bounds

    rng = np.random.default_rng(53)
    starts = _random_reachable(robot, 300, seed=59)
    steps = rng.normal(size=(300, 6)) * np.array([5e-4, 5e-4, 5e-4, 1e-3, 1e-3, 1e-3])
    ends = starts + steps
    lx = np.linalg.norm(steps[:, :3], axis=1)
    r0, r1 = Rotation.from_euler("ZYX", starts[:, [5, 4, 3]]), Rotation.from_euler("ZYX", ends[:, [5, 4, 3]])
    lr = (r0.inv() * r1).magnitude()
    mode = np.full(300, getattr(bounds, mode_name), dtype=np.int8)
    index_b, cone_b, joint_b = bounds.pose_period_bounds(
        robot, _constants(robot, starts), _constants(robot, ends), lx, lr, mode
    )
    assert np.isfinite(index_b).mean() > 0.8
    lam = np.linspace(0.0, 1.0, 101)
    for n in range(300):
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([r0[n], r1[n]]))
        path = np.empty((lam.size, 6))
        path[:, :3] = starts[n, :3] + lam[:, None] * steps[n, :3]
        path[:, [5, 4, 3]] = slerp(lam).as_euler("ZYX")
        lowest, cone, joint = _dense_minima(robot, path)
        assert lowest >= index_b[n] - 1e-12 and cone >= cone_b[n] - 1e-12 and joint >= joint_b[n] - 1e-12, n


def test_pus_stop_bound_holds_under_dense_sampling_of_slider_boxes(robot) -> None:  # type: ignore[no-untyped-def]
    from hexa_check.index import bounds

    rng = np.random.default_rng(61)
    base = _random_reachable(robot, 120, seed=67)
    box = rng.uniform(0.0, 2e-4, (120, 6))  # every slider within 0.2 mm of its base value (a stop window)
    constants = _constants(robot, base)
    index_b, cone_b = bounds.joint_period_bounds(robot, constants, constants, box, box, bounds.SINGLE_ENDED)
    regular = constants.index > 0.045
    assert regular.sum() > 60 and np.isfinite(index_b[regular]).mean() > 0.8  # proven away from singularities
    q0 = solve_legs(robot, base).joints
    for n in np.flatnonzero(np.isfinite(index_b)):
        targets = q0[n] + box[n] * rng.choice([-1.0, 1.0], (24, 6)) * rng.uniform(0.0, 1.0, (24, 1)) ** 0.2
        for target in targets:
            segment = q0[n] + np.linspace(0.0, 1.0, 40)[:, None] * (target - q0[n])
            solution = direct_kinematics(robot, segment, guess=base[n])
            assert (solution.status == DK_OK).all()
            lowest, cone, _ = _dense_minima(robot, solution.poses)
            assert lowest >= index_b[n] - 1e-12 and cone >= cone_b[n] - 1e-12, n


def test_shipped_programmes_and_robot_show() -> None:
    import json

    cmd = [sys.executable, "-m", "hexa_check.cli.main"]
    tilt = subprocess.run(
        [*cmd, "validate", "--format", "json", "trajectories/linear_hexa_tilt.yaml"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert tilt.returncode == 1 and '"cause": "index"' in tilt.stdout, tilt.stderr
    safe = subprocess.run(
        [*cmd, "validate", "--format", "json", "trajectories/linear_hexa_safe.yaml"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert safe.returncode == 0 and '"certified": true' in safe.stdout, safe.stdout
    show = subprocess.run(
        [*cmd, "robot", "show", "--robot", "linear_hexa", "--json"], cwd=ROOT, capture_output=True, text=True
    )
    data = json.loads(show.stdout)
    assert data["architecture"] == "6-PUS" and data["slider_limits"] == [[-0.1, 0.45]] * 6
    assert np.shape(data["rail_points"]) == (6, 3) and data["slider_branch"] == -1


PUS_FILE = """\
version: 1
architecture: 6-PUS
name: cell
units: {length: mm, angle: deg}
geometry:
  legs:
    - {rail_point: [50, -250, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [61.6025, -93.3013, 0]}
    - {rail_point: [-50, -250, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [-61.6025, -93.3013, 0]}
    - {rail_point: [191.506, 168.301, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [50, 100, 0]}
    - {rail_point: [241.506, 81.6987, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [111.603, -6.69873, 0]}
    - {rail_point: [-241.506, 81.6987, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [-111.603, -6.69873, 0]}
    - {rail_point: [-191.506, 168.301, 0], rail_direction: [0, 0, 1], rod_length: 400,
      platform_joint: [-50, 100, 0]}
slider_branch: -1
home: [0, 0, 500, 0, 0, 0]
limits: {slider: [-100, 450], universal_cone: 70, spherical_cone: 70}
actuators:
  motion: {velocity: 200, acceleration: 2000, jerk: 40000}
  braking: {velocity: 200, acceleration: 4000, jerk: 80000}
"""


def test_pus_file_in_millimetres_matches_the_builtin(robot) -> None:  # type: ignore[no-untyped-def]
    cell = parse_robot(load_yaml_text(PUS_FILE, "cell.yaml", "robot file"), "cell.yaml")
    assert cell.architecture == "6-PUS"
    assert np.allclose(cell.geometry.rail_points, robot.geometry.rail_points, atol=1e-12)
    assert np.allclose(cell.joint_limits, robot.joint_limits) and np.allclose(cell.motion_limits.velocity, 0.2)
    assert index_with_status(cell, cell.home_pose)[0][0] == pytest.approx(
        index_with_status(robot, robot.home_pose)[0][0]
    )


@pytest.mark.parametrize(
    ("old", "new", "line", "message"),
    [
        ("architecture: 6-PUS", "architecture: 6-pus", 2, "did you mean '6-PUS'?"),
        ("slider_branch: -1", "slider_brnch: -1", 19, "did you mean 'slider_branch'?"),
        ("slider_branch: -1", "slider_branch: 2", 19, "expected 1 or -1"),
        ("{slider: [-100, 450]", "{slider: [450, -100]", 21, "expected min < max slider positions (mm)"),
        ("home: [0, 0, 500,", "home: [0, 0, 1500,", 20, "are outside limits.slider"),
        ("[191.506, 168.301, 0], rail_direction: [0, 0, 1]", "[191.506, 168.301, 0], rail_direction: [0, 0, 0]", 11,
         "expected a non-zero direction"),
    ],
)  # fmt: skip
def test_pus_file_errors_name_file_line_and_fix(old: str, new: str, line: int, message: str) -> None:
    text = PUS_FILE.replace(old, new)
    assert text != PUS_FILE
    with pytest.raises(InputError) as err:
        parse_robot(load_yaml_text(text, "cell.yaml", "robot file"), "cell.yaml")
    assert err.value.line == line and message in str(err.value), str(err.value)


def test_a_slider_past_its_rail_end_is_named_a_slider(tmp_path: Path) -> None:
    """A linear Hexa moving up until leg 1's slider passes its rail end (450 mm): the message called
    it a leg "length" at a "stroke end" (an audit's case). Reference: the slider root by the
    quadratic formula (``_sliders``) at the reported time."""
    import re

    from hexa_check.validation import ValidationOptions, validate_file

    path = tmp_path / "up.yaml"
    path.write_text(
        "version: 1\nrobot: linear_hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 500, 0, 0, 0]\n"
        "segments:\n  - linear: {to: [0, 0, 830, 0, 0, 0], speed: 150}\n  - dwell: 0.1\n"
    )
    result = validate_file(str(path), ValidationOptions(escapes=False))
    finding = next(f for f in result.findings if f.cause == "joint_limit")
    match = re.search(
        r"at t = (\d+\.\d+) s .* \(leg (\d)\): slider at (\d+\.\d+) mm \(rail end 450 mm", finding.message
    )
    assert match, finding.message
    samples = result.sampled
    k = int(np.argmin(np.abs(samples.times - float(match.group(1)))))
    q, _, _ = _sliders(samples.robot, samples.poses[k])
    assert float(match.group(3)) == pytest.approx(1e3 * q[int(match.group(2)) - 1], abs=0.01)
