"""6-UPS (Gough-Stewart) hexapods: the index against the literal eq. 16, gradient, IK -> DK, Fichter.

The references here are written independently of hexa_check.kinematics.ups_kernels: leg lines in
plain numpy, the literal 6x6 generalised eigenproblem det(M - lambda D) = 0 (paper eq. 15/16) by
scipy, central differences, and Fichter's (1986) singularity of the semi-regular 6-6 platform.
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
def hexapod():  # type: ignore[no-untyped-def]
    return load_robot("hexapod")


def _rotation(rpy: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), written out here (not hexa_check's)."""
    r, p, y = rpy
    rx = np.array([[1, 0, 0], [0, np.cos(r), -np.sin(r)], [0, np.sin(r), np.cos(r)]])
    ry = np.array([[np.cos(p), 0, np.sin(p)], [0, 1, 0], [-np.sin(p), 0, np.cos(p)]])
    rz = np.array([[np.cos(y), -np.sin(y), 0], [np.sin(y), np.cos(y), 0], [0, 0, 1]])
    return rz @ ry @ rx


def _literal_index(robot, pose: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    """I = sqrt(lambda_min) of the finite roots of det(M - lambda D) = 0 (paper eq. 16), M = W^T W,
    rows w_i = [C_i x s_i; s_i] with s_i the unit leg direction from A_i to C_i."""
    g = robot.geometry
    C = pose[:3] + g.platform_joints @ _rotation(pose[3:]).T
    s = C - g.base_joints
    s /= np.linalg.norm(s, axis=1, keepdims=True)
    W = np.hstack([np.cross(C, s), s])
    lam = scipy.linalg.eigvals(W.T @ W, D)
    finite = np.sort(np.real(lam[np.isfinite(lam)]))
    assert finite.size == 3
    return float(np.sqrt(finite[0]))


def _random_reachable(robot, n: int, seed: int) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Random poses inside the stroke and the passive cones, of the whole workspace around home."""
    rng = np.random.default_rng(seed)
    box = np.array([0.25, 0.25, 0.3, 0.5, 0.5, 1.5])
    poses = robot.home_pose + rng.uniform(-1, 1, (20 * n, 6)) * box
    inside = leg_limits(robot, poses).within_limits
    picked = poses[inside][:n]
    assert picked.shape[0] == n
    return picked


def test_index_equals_literal_eq16_on_1000_random_reachable_poses(hexapod) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(hexapod, 1200, seed=17)
    index, status = index_with_status(hexapod, poses)
    assert (status == kernels.STATUS_OK).all()
    literal = np.array([_literal_index(hexapod, p) for p in poses])
    assert np.max(np.abs(index - literal)) < 1e-10
    assert index.min() < 0.05 < 0.3 < index.max()  # the sample spans near-singular to well-conditioned poses


def test_gradient_equals_central_differences(hexapod) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(hexapod, 200, seed=3)
    detail = index_detail(hexapod, poses)
    gap = detail.lambdas[:, 1] - detail.lambdas[:, 0]
    simple = gap > 1e-4 * detail.lambdas[:, 1]  # the gradient exists where lambda_min is simple
    assert simple.sum() > 150
    h = 1e-6
    numeric = np.empty((poses.shape[0], 6))
    for k in range(6):
        step = np.zeros(6)
        step[k] = h
        up, _ = index_with_status(hexapod, poses + step)
        down, _ = index_with_status(hexapod, poses - step)
        numeric[:, k] = (up - down) / (2 * h)
    error = np.abs(detail.gradient - numeric)[simple]
    assert np.max(error) < 1e-6, np.max(error)


def test_leg_lengths_closed_form(hexapod) -> None:  # type: ignore[no-untyped-def]
    poses = _random_reachable(hexapod, 50, seed=5)
    legs = solve_legs(hexapod, poses)
    g = hexapod.geometry
    for n, pose in enumerate(poses):
        C = pose[:3] + g.platform_joints @ _rotation(pose[3:]).T
        assert np.allclose(legs.joints[n], np.linalg.norm(C - g.base_joints, axis=1), atol=1e-14)
        assert np.allclose(legs.platform_joints[n], C, atol=1e-14)


def test_ik_then_dk_round_trips(hexapod) -> None:  # type: ignore[no-untyped-def]
    t = np.linspace(0.0, 1.0, 400)[:, None]
    start = hexapod.home_pose
    end = start + np.array([0.1, -0.05, 0.08, 0.2, -0.15, 0.6])
    poses = start + t * (end - start)  # a path in time order, warm-started DK along it
    lengths = solve_legs(hexapod, poses).joints
    solution = direct_kinematics(hexapod, lengths)
    assert (solution.status == DK_OK).all()
    assert np.max(np.abs(solution.poses - poses)) < 1e-9
    assert np.max(solution.residual_m) < 1e-11


@pytest.mark.parametrize("height", [0.45, 0.55, 0.65])
@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_fichter_singularity_at_every_height(hexapod, height: float, sign: float) -> None:  # type: ignore[no-untyped-def]
    """Fichter 1986: yaw +-90 deg from the symmetric home is singular at every height."""
    yaw = np.radians([0.0, 45.0, 80.0, 89.0, 89.9])
    poses = np.zeros((yaw.size, 6))
    poses[:, 2], poses[:, 5] = height, sign * yaw
    index, status = index_with_status(hexapod, poses)
    assert (status == kernels.STATUS_OK).all()
    ratio = index / index[0]
    assert ratio[-1] < 0.01, ratio
    assert np.all(np.diff(index[1:]) < 0)  # falls steadily towards +-90 deg
    exactly = np.array([[0, 0, height, 0, 0, sign * np.pi / 2]])
    assert index_with_status(hexapod, exactly)[0][0] < 1e-6


def test_fichter_programme_is_unsafe_and_the_safe_one_is_certified_safe() -> None:
    cmd = [sys.executable, "-m", "hexa_check.cli.main", "validate", "--format", "json"]
    fichter = subprocess.run([*cmd, "trajectories/hexapod_fichter.yaml"], cwd=ROOT, capture_output=True, text=True)
    assert fichter.returncode == 1, fichter.stderr
    assert '"cause": "index"' in fichter.stdout
    safe = subprocess.run([*cmd, "trajectories/hexapod_safe.yaml"], cwd=ROOT, capture_output=True, text=True)
    assert safe.returncode == 0, safe.stdout
    assert '"certified": true' in safe.stdout  # proven between samples and through every stop (section 9)


def test_robot_show_json_has_architecture_and_leg_lines() -> None:
    import json

    out = subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "robot", "show", "--robot", "hexapod", "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    data = json.loads(out.stdout)
    assert data["architecture"] == "6-UPS"
    assert np.shape(data["base_joints"]) == (6, 3) and np.shape(data["platform_joints"]) == (6, 3)
    assert data["leg_length_limits"] == [[0.4, 1.1]] * 6
    hexa = subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "robot", "show", "--json"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(hexa.stdout)["architecture"] == "6-RUS"


UPS_FILE = """\
version: 1
architecture: 6-UPS
name: cell
units: {length: mm, angle: deg}
geometry:
  semi_regular: {base_radius: 500, base_half_angle: 10, platform_radius: 300, platform_half_angle: 10}
home: [0, 0, 500, 0, 0, 0]
limits: {stroke: [400, 1100], universal_cone: 65, spherical_cone: 65}
actuators:
  motion: {velocity: 100, acceleration: 1000, jerk: 20000}
  braking: {velocity: 100, acceleration: 2000, jerk: 40000}
"""


def test_ups_file_in_millimetres_matches_the_builtin(hexapod) -> None:  # type: ignore[no-untyped-def]
    robot = parse_robot(load_yaml_text(UPS_FILE, "cell.yaml", "robot file"), "cell.yaml")
    assert robot.architecture == "6-UPS"
    assert np.allclose(robot.geometry.base_joints, hexapod.geometry.base_joints, atol=1e-15)
    assert np.allclose(robot.joint_limits, hexapod.joint_limits)
    assert np.allclose(robot.motion_limits.velocity, 0.1) and np.allclose(robot.braking_limits.jerk, 40.0)


@pytest.mark.parametrize(
    ("old", "new", "line", "message"),
    [
        ("architecture: 6-UPS", "architecture: 6-ups", 2, "did you mean '6-UPS'?"),
        ("limits: {stroke:", "limits: {strok:", 8, "did you mean 'stroke'?"),
        ("  semi_regular: {base_radius", "  semi_regualr: {base_radius", 6, "did you mean 'semi_regular'?"),
        ("stroke: [400, 1100]", "stroke: [1100, 400]", 8, "expected 0 < min < max leg length (mm)"),
        ("home: [0, 0, 500,", "home: [0, 0, 50,", 7, "home: the home pose is outside the stroke"),
        ("  motion: {velocity: 100,", "  motion: {velocity: 10000000,", 10, "is absurd"),
    ],
)
def test_ups_file_errors_name_file_line_and_fix(old: str, new: str, line: int, message: str) -> None:
    text = UPS_FILE.replace(old, new)
    assert text != UPS_FILE
    with pytest.raises(InputError) as err:
        parse_robot(load_yaml_text(text, "cell.yaml", "robot file"), "cell.yaml")
    assert err.value.line == line and message in str(err.value), str(err.value)


# --- certified bounds for 6-UPS (docs/certified_bounds.md, section 9) against dense sampling -------


def _constants(robot, poses):  # type: ignore[no-untyped-def]
    from hexa_check.index.bounds import pose_constants

    index, _ = index_with_status(robot, poses)
    return pose_constants(robot, poses, index, leg_limits(robot, poses))


def _dense_minima(robot, poses):  # type: ignore[no-untyped-def]
    """Lowest I [m], cone margin [rad] and stroke margin [m] over densely sampled poses (M, 6)."""
    index, status = index_with_status(robot, poses)
    assert (status == kernels.STATUS_OK).all()
    limits = leg_limits(robot, poses)
    cones = np.minimum(
        robot.universal_cone_half_angle - limits.universal_angle,
        robot.spherical_cone_half_angle - limits.spherical_angle,
    )
    return index.min(), cones.min(), limits.joint_margin.min()


@pytest.mark.parametrize("mode_name", ["PROPORTIONAL", "GENERAL"])
def test_ups_path_bound_holds_under_dense_sampling(hexapod, mode_name: str) -> None:  # type: ignore[no-untyped-def]
    from scipy.spatial.transform import Rotation, Slerp

    from hexa_check.index import bounds

    rng = np.random.default_rng(11)
    starts = _random_reachable(hexapod, 300, seed=23)
    starts[:100, 5] = np.sign(rng.uniform(-1, 1, 100)) * rng.uniform(1.2, 1.52, 100)  # near Fichter's yaw
    starts[:100, 3:5] = 0.0
    starts[:100, :2] = 0.0
    steps = rng.normal(size=(300, 6)) * np.array([1e-3, 1e-3, 1e-3, 2e-3, 2e-3, 2e-3])  # 1 mm, 2 mrad
    ends = starts + steps
    lx = np.linalg.norm(steps[:, :3], axis=1)
    r0 = Rotation.from_euler("ZYX", starts[:, [5, 4, 3]])
    r1 = Rotation.from_euler("ZYX", ends[:, [5, 4, 3]])
    lr = (r0.inv() * r1).magnitude()
    mode = np.full(300, getattr(bounds, mode_name), dtype=np.int8)
    index_b, cone_b, joint_b = bounds.pose_period_bounds(
        hexapod, _constants(hexapod, starts), _constants(hexapod, ends), lx, lr, mode
    )
    assert np.isfinite(index_b[100:]).mean() > 0.9  # the bound proves something on most periods
    lam = np.linspace(0.0, 1.0, 101)
    for n in range(300):
        slerp = Slerp([0.0, 1.0], Rotation.concatenate([r0[n], r1[n]]))
        path = np.empty((lam.size, 6))
        path[:, :3] = starts[n, :3] + lam[:, None] * steps[n, :3]
        path[:, [5, 4, 3]] = slerp(lam).as_euler("ZYX")
        lowest, cone, joint = _dense_minima(hexapod, path)
        assert lowest >= index_b[n] - 1e-12 and cone >= cone_b[n] - 1e-12 and joint >= joint_b[n] - 1e-12, n
        if n >= 100:  # away from the singularity the bound is first order in the step
            assert lowest - index_b[n] < 20.0 * (lx[n] + 0.3 * lr[n])


def test_ups_stop_bound_holds_under_dense_sampling_of_actuator_boxes(hexapod) -> None:  # type: ignore[no-untyped-def]
    from hexa_check.index import bounds

    rng = np.random.default_rng(29)
    base = _random_reachable(hexapod, 120, seed=31)
    base[:40, :5] = [0.0, 0.0, 0.5, 0.0, 0.0]
    base[:40, 5] = rng.uniform(1.3, 1.5, 40)  # towards Fichter's singularity
    box = rng.uniform(0.0, 3e-4, (120, 6))  # every actuator within 0.3 mm of its base value (a stop window)
    constants = _constants(hexapod, base)
    index_b, cone_b = bounds.joint_period_bounds(hexapod, constants, constants, box, box, bounds.SINGLE_ENDED)
    assert np.isfinite(index_b[40:]).mean() > 0.9  # proven away from the singularity
    q0 = solve_legs(hexapod, base).joints
    for n in range(120):
        # the box's corners and random points in it, each reached along the straight actuator segment
        targets = q0[n] + box[n] * rng.choice([-1.0, 1.0], (24, 6)) * rng.uniform(0.0, 1.0, (24, 1)) ** 0.2
        for target in targets:
            segment = q0[n] + np.linspace(0.0, 1.0, 40)[:, None] * (target - q0[n])
            solution = direct_kinematics(hexapod, segment, guess=base[n])
            if not np.isfinite(index_b[n]):
                continue
            assert (solution.status == DK_OK).all()  # a finite bound proves the lift exists
            lowest, cone, _ = _dense_minima(hexapod, solution.poses)
            assert lowest >= index_b[n] - 1e-12 and cone >= cone_b[n] - 1e-12, n


def test_hexapod_texts_use_leg_lengths(tmp_path: Path) -> None:
    """Joint figures on a 6-UPS robot are leg lengths: mm in inspect, HTML and limit messages."""
    inspect = subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "inspect", "--robot", "hexapod", "--pose", "0", "0", "500", "0",
         "0", "60", "--units", "mm,deg"],
        cwd=ROOT, capture_output=True, text=True,
    )  # fmt: skip
    assert "q [mm]" in inspect.stdout and "555.06" in inspect.stdout  # leg 1 at yaw 60 deg, z = 500 mm
    subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "validate", "trajectories/hexapod_fichter.yaml", "--html",
         str(tmp_path)],
        cwd=ROOT, capture_output=True, text=True,
    )  # fmt: skip
    page = (tmp_path / "hexapod_fichter.html").read_text("utf-8")
    assert "leg length [mm]" in page and "joint angle [deg]" not in page
    programme = tmp_path / "stroke.yaml"
    programme.write_text(
        "version: 1\nrobot: hexapod\nunits: {length: mm, angle: deg}\nstart: [0, 0, 500, 0, 0, 0]\n"
        "segments:\n  - joint: {to: [650, 650, 650, 650, 650, 1200], speed: 0.5}\n"
    )
    bad = subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "validate", str(programme)],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert bad.returncode == 2
    assert "stroke.yaml:6: segments[0].joint.to: joint 6 at 1200 mm is outside its limits [400, 1100] mm" in bad.stderr


def test_replay_reads_leg_lengths_in_length_units(hexapod, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    t = np.arange(0.0, 2.0, 0.001)
    poses = np.zeros((t.size, 6))
    poses[:, 2] = 0.5
    poses[:, 5] = np.radians(89.5) * 0.5 * (1 - np.cos(np.pi * t / 2.0))  # towards Fichter's singularity
    lengths_mm = solve_legs(hexapod, poses).joints * 1e3
    rows = "\n".join(",".join(f"{v:.9f}" for v in (ti, *q)) for ti, q in zip(t, lengths_mm, strict=True))
    log = tmp_path / "run.csv"
    log.write_text("# units: mm\nt,q1,q2,q3,q4,q5,q6\n" + rows + "\n")
    cmd = [sys.executable, "-m", "hexa_check.cli.main", "replay", "--robot", "hexapod", "--format", "json"]
    out = subprocess.run([*cmd, str(log)], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 1 and '"cause": "index"' in out.stdout, out.stderr  # I -> 0 near yaw 90 deg
    log.write_text("# units: deg\nt,q1,q2,q3,q4,q5,q6\n" + rows + "\n")
    wrong = subprocess.run([*cmd, str(log)], cwd=ROOT, capture_output=True, text=True)
    assert wrong.returncode == 2
    assert "run.csv:1: units: 'deg' is not a length unit, expected m, mm or cm" in wrong.stderr, wrong.stderr
