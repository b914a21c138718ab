"""The closed-form kinematics against an independent Pinocchio model (URDF open tree + 5 closures)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pin = pytest.importorskip("pinocchio")

from hexa_check.kinematics import kernels  # noqa: E402
from hexa_check.kinematics.inverse import solve_legs  # noqa: E402
from hexa_check.kinematics.rotation import rpy_to_matrix  # noqa: E402
from hexa_check.robot.loader import load_robot  # noqa: E402
from hexa_check.robot.model import BodyInertia, Dynamics, Robot  # noqa: E402
from hexa_check.robot.pinocchio_model import (  # noqa: E402
    build_model,
    closure_errors_at,
    configuration,
    loop_closure_errors,
    platform_pose_error,
)
from hexa_check.robot.urdf import loop_closures, matrix_to_urdf_rpy, urdf_text, write_urdf  # noqa: E402

SEED = 20240607
N_SAMPLES = 400
MIN_REACHABLE = 200
CLOSURE_TOL_M = 1e-9
POSE_TOL = 1e-9  # [m] and [rad]


@pytest.fixture(scope="module")
def robot() -> Robot:
    return load_robot("hexa")


@pytest.fixture(scope="module")
def model_and_constraints(robot: Robot):
    return build_model(robot)


@pytest.fixture(scope="module")
def model(model_and_constraints):
    return model_and_constraints[0]


@pytest.fixture(scope="module")
def poses(robot: Robot) -> np.ndarray:
    """At least 200 random reachable poses (status 0), fixed seed."""
    rng = np.random.default_rng(SEED)
    raw = np.column_stack(
        [
            rng.uniform(-0.1, 0.1, (N_SAMPLES, 2)),
            rng.uniform(0.3, 0.55, N_SAMPLES),
            rng.uniform(-0.35, 0.35, (N_SAMPLES, 3)),
        ]
    )
    keep = solve_legs(robot, raw).status == kernels.STATUS_OK
    assert keep.sum() >= MIN_REACHABLE
    return raw[keep]


def test_urdf_parses_with_21_revolute_joints(robot: Robot, model) -> None:
    root = ET.fromstring(urdf_text(robot))
    kinds = [j.get("type") for j in root.iter("joint")]
    assert kinds.count("revolute") == 6 * 3 + 3
    assert model.nq == 21
    assert model.nv == 21
    assert model.njoints == 22  # universe + 21
    assert all(model.joints[j].shortname() == "JointModelRZ" for j in range(1, 22) if "active" in model.names[j])


def test_urdf_active_limits_and_comment(robot: Robot, model) -> None:
    text = urdf_text(robot)
    assert text.startswith('<?xml version="1.0"?>\n<!--')
    header = text.split("-->")[0]
    for rod_end, platform_joint in loop_closures(robot):
        assert f"{rod_end} == {platform_joint}" in header
    # placeholder inertias are announced exactly when the robot file gives no masses
    assert ("PLACEHOLDER" in header) == (robot.dynamics is None)
    from dataclasses import replace

    assert "PLACEHOLDER" in urdf_text(replace(robot, dynamics=None)).split("-->")[0]
    for i in range(6):
        jid = model.getJointId(f"leg{i + 1}_active")
        iq = model.joints[jid].idx_q
        assert model.lowerPositionLimit[iq] == robot.joint_limits[i, 0]
        assert model.upperPositionLimit[iq] == robot.joint_limits[i, 1]
        assert model.velocityLimit[model.joints[jid].idx_v] == robot.motion_limits.velocity[i]


def test_loop_closures_name_model_frames(robot: Robot, model) -> None:
    pairs = loop_closures(robot)
    assert pairs == [(f"leg{i}_rod_end", f"platform_joint{i}") for i in range(2, 7)]
    for rod_end, platform_joint in pairs:
        assert model.existFrame(rod_end)
        assert model.existFrame(platform_joint)


def test_constraints_are_3d_contacts_between_parent_joints(robot: Robot, model_and_constraints, poses) -> None:
    model, constraints = model_and_constraints
    assert len(constraints) == 5
    platform_joint = model.getJointId("leg1_sph_x")
    for (rod_end, plat), rcm in zip(loop_closures(robot), constraints, strict=True):
        f1, f2 = model.frames[model.getFrameId(rod_end)], model.frames[model.getFrameId(plat)]
        assert rcm.type == pin.ContactType.CONTACT_3D
        assert rcm.joint1_id == f1.parentJoint == model.getJointId(rod_end.replace("rod_end", "u2"))
        assert rcm.joint2_id == f2.parentJoint == platform_joint
        assert rcm.joint1_placement.isApprox(f1.placement, 1e-15)
        assert rcm.joint2_placement.isApprox(f2.placement, 1e-15)
    # Pinocchio's own constraint residual vanishes at a closed-form solution.
    legs = solve_legs(robot, poses[:10])
    data = model.createData()
    for n in range(10):
        q = configuration(robot, model, legs, n)
        pin.forwardKinematics(model, data, q)
        for rcm in constraints:
            cdata = rcm.createData()
            rcm.calc(model, data, cdata)
            assert np.linalg.norm(cdata.oMc1.translation - cdata.oMc2.translation) <= CLOSURE_TOL_M


def test_loop_closure_errors_on_random_poses(robot: Robot, model, poses) -> None:
    errors = loop_closure_errors(robot, poses, model)
    assert errors.shape == (poses.shape[0], 6)
    assert np.all(np.isfinite(errors))
    print(f"max loop-closure error over {poses.shape[0]} poses: {errors.max():.3e} m")
    assert errors.max() <= CLOSURE_TOL_M


def test_platform_pose_error_on_random_poses(robot: Robot, model, poses) -> None:
    err = platform_pose_error(robot, poses, model)
    assert err.position.shape == err.rotation.shape == (poses.shape[0],)
    print(f"max platform error: {err.position.max():.3e} m, {err.rotation.max():.3e} rad")
    assert err.position.max() <= POSE_TOL
    assert err.rotation.max() <= POSE_TOL


def test_spherical_angles_stay_away_from_gimbal_lock(robot: Robot, model, poses) -> None:
    legs = solve_legs(robot, poses)
    iq = model.joints[model.getJointId("leg1_sph_y")].idx_q
    pitch = np.array([configuration(robot, model, legs, n)[iq] for n in range(poses.shape[0])])
    assert np.abs(pitch).max() < math.radians(60)
    assert abs(configuration(robot, model, solve_legs(robot, robot.home_pose))[iq]) < 1e-12


@pytest.mark.parametrize("leg", [2, 4, 6])
def test_perturbed_active_joint_breaks_its_closure(robot: Robot, model, poses, leg: int) -> None:
    legs = solve_legs(robot, poses[:5])
    data = model.createData()
    iq = model.joints[model.getJointId(f"leg{leg}_active")].idx_q
    for n in range(5):
        q = configuration(robot, model, legs, n)
        q[iq] += 1e-3
        errors = closure_errors_at(model, data, q)
        assert errors[leg - 1] > 1e-6  # about a * 1e-3 = 3e-4 m
        others = np.delete(errors, leg - 1)
        assert others.max() <= CLOSURE_TOL_M


def test_perturbed_leg1_breaks_all_other_closures(robot: Robot, model, poses) -> None:
    legs = solve_legs(robot, poses[:1])
    q = configuration(robot, model, legs, 0)
    q[model.joints[model.getJointId("leg1_active")].idx_q] += 1e-3
    errors = closure_errors_at(model, model.createData(), q)
    assert errors[1:].min() > 1e-6


def test_unreachable_poses_give_nan_rows(robot: Robot, model) -> None:
    poses = np.array([robot.home_pose, [0.0, 0.0, 2.0, 0.0, 0.0, 0.0]])
    errors = loop_closure_errors(robot, poses, model)
    assert np.all(np.isfinite(errors[0])) and errors[0].max() <= CLOSURE_TOL_M
    assert np.all(np.isnan(errors[1]))
    pose_err = platform_pose_error(robot, poses, model)
    assert math.isnan(pose_err.position[1]) and math.isnan(pose_err.rotation[1])
    assert pose_err.position[0] <= POSE_TOL


@pytest.mark.parametrize("rpy", [(0.3, math.pi / 2, -0.2), (0.3, -math.pi / 2, 1.1), (0.1, 0.2, 0.3), (0, 0, 0)])
def test_urdf_rpy_round_trip_including_gimbal_lock(rpy) -> None:
    R = rpy_to_matrix(np.array(rpy))
    assert np.abs(rpy_to_matrix(matrix_to_urdf_rpy(R)) - R).max() <= 1e-15 * 10


def test_urdf_inertials_from_dynamics(robot: Robot) -> None:
    def body(mass: float, com: tuple[float, float, float], diag: tuple[float, float, float]) -> BodyInertia:
        return BodyInertia(mass, np.array(com), np.diag(diag))

    dynamics = Dynamics(
        platform=body(1.5, (0.0, 0.0, 0.01), (0.01, 0.01, 0.02)),
        arm=body(0.4, (0.15, 0.0, 0.0), (1e-4, 3e-3, 3e-3)),
        rod=body(0.2, (0.2, 0.0, 0.0), (1e-5, 2.7e-3, 2.7e-3)),
        payload=body(0.5, (0.0, 0.0, 0.05), (1e-3, 1e-3, 1e-3)),
        torque_limits=np.full(6, 12.0),
    )
    heavy = replace(robot, dynamics=dynamics)
    text = urdf_text(heavy)
    assert "PLACEHOLDER" not in text.split("-->")[0]
    model = pin.buildModelFromXML(text)
    arm = model.inertias[model.getJointId("leg3_active")]
    assert arm.mass == 0.4
    assert np.allclose(arm.lever, [0.15, 0.0, 0.0], rtol=0, atol=1e-15)
    # platform and payload are merged into the last spherical joint's body
    assert model.inertias[model.getJointId("leg1_sph_x")].mass == pytest.approx(2.0, abs=1e-12)
    assert model.effortLimit[model.joints[model.getJointId("leg5_active")].idx_v] == 12.0
    assert np.isclose(sum(i.mass for i in model.inertias), 1.5 + 0.5 + 6 * (0.4 + 0.2), rtol=0, atol=1e-12)


def test_write_urdf_is_atomic_and_complete(robot: Robot, tmp_path: Path) -> None:
    target = tmp_path / "hexa.urdf"
    target.write_text("stale")
    assert write_urdf(robot, target) == target
    assert target.read_text("utf-8") == urdf_text(robot)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["hexa.urdf"]
    assert pin.buildModelFromUrdf(str(target)).nq == 21
