"""6-UPS (hexapod) and 6-PUS (linear_hexa) closed-form kinematics against their Pinocchio models.

The URDF open tree (:mod:`hexa_check.robot.urdf_prismatic`) parsed by Pinocchio, actuators from the
closed-form IK, passive joints from the geometry: every loop must close and the platform frame
must equal the pose.
"""

from __future__ import annotations

import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from hexa_check.kinematics import kernels  # noqa: E402
from hexa_check.kinematics.inverse import solve_legs  # noqa: E402
from hexa_check.robot.loader import load_robot  # noqa: E402
from hexa_check.robot.model import Robot  # noqa: E402
from hexa_check.robot.pinocchio_model import (  # noqa: E402
    build_model,
    closure_errors_at,
    configuration,
    loop_closure_errors,
    platform_pose_error,
)
from hexa_check.robot.urdf import loop_closures, urdf_text  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SEED = 20261215
N_SAMPLES = 300
MIN_POSES = 50
TOL = 1e-9  # [m] and [rad]
ROBOTS = ("hexapod", "linear_hexa")


@pytest.fixture(scope="module", params=ROBOTS)
def robot(request: pytest.FixtureRequest) -> Robot:
    return load_robot(request.param)


@pytest.fixture(scope="module")
def model(robot: Robot):
    return build_model(robot)[0]


@pytest.fixture(scope="module")
def poses(robot: Robot) -> np.ndarray:
    """At least 50 random reachable poses inside every limit (stroke/slider, cones), fixed seed."""
    rng = np.random.default_rng(SEED)
    home = robot.home_pose
    raw = home + np.column_stack([rng.uniform(-0.08, 0.08, (N_SAMPLES, 3)), rng.uniform(-0.3, 0.3, (N_SAMPLES, 3))])
    legs = solve_legs(robot, raw)
    keep = (legs.status == kernels.STATUS_OK) & legs.limits.within_limits
    assert keep.sum() >= MIN_POSES
    return raw[keep]


def test_urdf_parses_with_expected_joints(robot: Robot, model) -> None:
    kinds = [j.get("type") for j in ET.fromstring(urdf_text(robot)).iter("joint")]
    assert kinds.count("prismatic") == 6
    assert kinds.count("revolute") == 6 * 2 + 3
    assert model.nq == model.nv == 21 and model.njoints == 22
    actives = [j for j in range(1, 22) if "active" in model.names[j]]
    assert len(actives) == 6
    assert all(model.joints[j].shortname() == "JointModelPX" for j in actives)
    others = [model.joints[j].shortname() for j in range(1, 22) if j not in actives]
    assert set(others) <= {"JointModelRX", "JointModelRY", "JointModelRZ"}


def test_urdf_actuator_limits_are_the_stroke_or_slider_limits(robot: Robot, model) -> None:
    for k in range(6):
        j = model.getJointId(f"leg{k + 1}_active")
        iq = model.joints[j].idx_q
        assert model.lowerPositionLimit[iq] == robot.joint_limits[k, 0]
        assert model.upperPositionLimit[iq] == robot.joint_limits[k, 1]
        assert model.velocityLimit[model.joints[j].idx_v] == robot.motion_limits.velocity[k]
    header = urdf_text(robot).split("-->")[0]
    assert f"closed-chain {robot.architecture} robot" in header and "prismatic" in header
    for a, b in loop_closures(robot):
        assert f"{a} == {b} (position, 3D)" in header


def test_loops_close_on_random_poses(robot: Robot, model, poses) -> None:
    err = loop_closure_errors(robot, poses, model)
    assert err.shape == (len(poses), 6) and np.all(np.isfinite(err))
    assert np.max(err) <= TOL


def test_platform_frame_equals_the_pose(robot: Robot, model, poses) -> None:
    e = platform_pose_error(robot, poses, model)
    assert np.max(e.position) <= TOL and np.max(e.rotation) <= TOL


def test_actuator_value_is_the_leg_length_or_slider_position(robot: Robot, model, poses) -> None:
    """Independent of hexa-check's frames: 6-UPS |rod_end - A_i| = q_i; 6-PUS slider origin = A_i + q_i u_i."""
    legs = solve_legs(robot, poses)
    data = model.createData()
    g = robot.geometry
    for n in range(len(poses)):
        pin.framesForwardKinematics(model, data, configuration(robot, model, legs, n))
        for k in range(6):
            q = legs.joints[n, k]
            if robot.architecture == "6-UPS":
                end = data.oMf[model.getFrameId(f"leg{k + 1}_rod_end")].translation
                assert abs(np.linalg.norm(end - g.base_joints[k]) - q) <= TOL
            else:
                slider = data.oMi[model.getJointId(f"leg{k + 1}_active")].translation
                assert np.linalg.norm(slider - (g.rail_points[k] + q * g.rail_directions[k])) <= TOL


@pytest.mark.parametrize("leg", [2, 5])
def test_perturbed_actuator_breaks_its_closure(robot: Robot, model, poses, leg: int) -> None:
    legs = solve_legs(robot, poses[:1])
    q = configuration(robot, model, legs, 0)
    q[model.joints[model.getJointId(f"leg{leg}_active")].idx_q] += 1e-3  # 1 mm
    err = closure_errors_at(model, model.createData(), q)
    assert err[leg - 1] > 1e-4
    assert np.max(np.delete(err, [0, leg - 1])) <= TOL


def test_spherical_angles_stay_away_from_gimbal_lock(robot: Robot, model, poses) -> None:
    legs = solve_legs(robot, poses)
    iq = model.joints[model.getJointId("leg1_sph_y")].idx_q
    pitch = np.array([configuration(robot, model, legs, n)[iq] for n in range(len(poses))])
    assert np.max(np.abs(pitch)) < np.radians(60)


@pytest.mark.parametrize("name", ROBOTS)
def test_cli_robot_urdf_writes_a_parsable_file(name: str, tmp_path: Path) -> None:
    out = tmp_path / f"{name}.urdf"
    cmd = [sys.executable, "-m", "hexa_check.cli.main", "robot", "urdf", "--robot", name, "-o", str(out)]
    run = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert pin.buildModelFromXML(out.read_text()).nq == 21


@pytest.mark.parametrize("x", [(1.0, 0.0, 0.0), (0.3, -0.2, 0.83), (0.1, 0.2, 0.95), (0.0, 0.0, 1.0), (0.0, 0.0, -1.0)])
def test_frame_with_x_is_a_rotation_with_first_column_x(x: tuple[float, float, float]) -> None:
    from hexa_check.robot.urdf_prismatic import frame_with_x

    R = frame_with_x(np.asarray(x))
    assert np.allclose(R[:, 0], np.asarray(x) / np.linalg.norm(x), atol=1e-15, rtol=0)
    assert np.allclose(R.T @ R, np.eye(3), atol=1e-15, rtol=0) and np.isclose(np.linalg.det(R), 1.0, atol=1e-15)
