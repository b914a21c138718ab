"""Actuator torques of the Pinocchio closed-loop model against independent references.

References use only the closed-form kinematics (IK, direct kinematics, Jacobians) and the robot
file's masses, never Pinocchio: potential energy U(q) for the static torques (tau_i = dU/dq_i),
virtual work with J = J_q^-1 J_x for a platform-only robot, and the energy balance
sum_i tau_i q_dot_i = d(T + U)/dt with T from finite differences of every body's motion.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from hexa_check.dynamics import GRAVITY_BASE, actuator_torques, sampled_torques, torque_summary
from hexa_check.errors import HexaCheckError
from hexa_check.kinematics.direct import direct_kinematics
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.jacobians import direct_jacobian, inverse_jacobian_diagonal
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.model import BodyInertia, Robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory.loader import load_trajectory

ROOT = Path(__file__).resolve().parents[1]
GRAVITY = np.array(GRAVITY_BASE)
STATIC_POSES = np.array(
    [
        [0.0, 0.0, 0.40, 0.0, 0.0, 0.0],
        [0.03, -0.02, 0.45, 0.10, -0.05, 0.08],
        [-0.05, 0.04, 0.36, -0.15, 0.12, -0.10],
        [0.0, 0.0, 0.41, 0.30, 0.30, 0.0],  # I = 0.027 m: inside the singular region
    ]
)
STATIC_REL_TOL = 1e-6
DQ_RAD = 1e-5  # joint step of the potential-energy differences (error ~ h^2: 3e-8 at the worst pose)
POWER_REL_TOL = 2e-5  # of the peak |power| (measured 4.1e-6 at DT_S, 1.6e-5 at 1 ms: O(dt^2))
DT_S = 5e-4


def bodies(robot: Robot, poses: np.ndarray) -> list[tuple[BodyInertia, np.ndarray, np.ndarray]]:
    """Every body as (inertia, centre of mass (N, 3) [m], rotation (N, 3, 3)) from the closed form.

    Arm frame: x along the arm, z = u; rod frame: x = s, y = u x s / |u x s| (the universal joint
    of the URDF: rotation about u, then about the cross axis), z = x x y.
    """
    dyn, g = robot.dynamics, robot.geometry
    legs = solve_legs(robot, poses)
    out = []
    for i in range(6):
        x_arm = (legs.elbows[:, i] - g.base_joints[i]) / g.arm_lengths[i]
        u = np.broadcast_to(g.drive_axes[i], x_arm.shape)
        R_arm = np.stack([x_arm, np.cross(u, x_arm), u], axis=-1)
        out.append((dyn.arm, g.base_joints[i] + R_arm @ dyn.arm.com, R_arm))
        s = legs.rods[:, i]
        y_rod = np.cross(u, s)
        y_rod /= np.linalg.norm(y_rod, axis=-1, keepdims=True)
        R_rod = np.stack([s, y_rod, np.cross(s, y_rod)], axis=-1)
        out.append((dyn.rod, legs.elbows[:, i] + R_rod @ dyn.rod.com, R_rod))
    R = rpy_to_matrix(poses[:, 3:])
    for body in (dyn.platform, dyn.payload):
        if body is not None:
            out.append((body, poses[:, :3] + R @ body.com, R))
    return out


def potential_energy(robot: Robot, poses: np.ndarray) -> np.ndarray:
    """U = -sum m g . c [J], shape (N,)."""
    return -sum(body.mass * (com @ GRAVITY) for body, com, _ in bodies(robot, poses))


def kinetic_energy(robot: Robot, poses: np.ndarray, dt: float) -> np.ndarray:
    """T [J], shape (N - 2,), at the interior samples: velocities by central differences in time."""
    total = np.zeros(poses.shape[0] - 2)
    for body, com, R in bodies(robot, poses):
        v = (com[2:] - com[:-2]) / (2 * dt)
        W = (R[2:] - R[:-2]) / (2 * dt) @ np.swapaxes(R[1:-1], 1, 2)  # skew(omega), to O(dt^2)
        omega = 0.5 * np.stack([W[:, 2, 1] - W[:, 1, 2], W[:, 0, 2] - W[:, 2, 0], W[:, 1, 0] - W[:, 0, 1]], -1)
        omega_body = np.einsum("nji,nj->ni", R[1:-1], omega)
        spin = np.einsum("ni,ij,nj->n", omega_body, body.inertia, omega_body)
        total += 0.5 * body.mass * np.sum(v * v, -1) + 0.5 * spin
    return total


def at_rest(robot: Robot, pose: np.ndarray):
    return actuator_torques(robot, np.tile(pose, (2, 1)), [0.0, 1.0], np.zeros((2, 6)), np.zeros((2, 6)))


@pytest.mark.parametrize("pose", STATIC_POSES, ids=["home", "shifted", "tilted", "singular-region"])
def test_static_torques_are_the_gradient_of_potential_energy(hexa: Robot, pose: np.ndarray) -> None:
    result = at_rest(hexa, pose)
    assert np.array_equal(result.torques, result.gravity_torques)  # at rest there is only gravity
    q = solve_legs(hexa, pose[None]).joints[0]
    dU = np.empty(6)
    for i in range(6):
        step = np.zeros(6)
        step[i] = DQ_RAD
        found = direct_kinematics(hexa, np.stack([q + step, q - step]), guess=pose)
        assert found.ok.all()
        U_plus, U_minus = potential_energy(hexa, found.poses)
        dU[i] = (U_plus - U_minus) / (2 * DQ_RAD)
    error = np.abs(result.torques[0] - dU).max() / np.abs(dU).max()
    assert error < STATIC_REL_TOL, (result.torques[0], dU, error)


def test_static_torques_by_virtual_work_with_massless_legs(hexa: Robot) -> None:
    """Platform and payload only: J^T tau = -w_g with J = J_q^-1 J_x and w_g the weight wrench (ray order)."""
    dyn = hexa.dynamics
    massless = BodyInertia(0.0, np.zeros(3), np.zeros((3, 3)))
    robot = replace(hexa, dynamics=replace(dyn, arm=massless, rod=massless))
    legs = solve_legs(robot, STATIC_POSES)
    J = direct_jacobian(legs) / inverse_jacobian_diagonal(robot, legs)[..., None]
    for n, pose in enumerate(STATIC_POSES):
        R = rpy_to_matrix(pose[3:])
        mass = dyn.platform.mass + dyn.payload.mass
        com = pose[:3] + R @ (dyn.platform.mass * dyn.platform.com + dyn.payload.mass * dyn.payload.com) / mass
        weight = mass * GRAVITY
        expected = np.linalg.solve(J[n].T, -np.concatenate([np.cross(com, weight), weight]))
        got = at_rest(robot, pose).torques[0]
        assert np.abs(got - expected).max() <= 1e-9 * np.abs(expected).max()


@pytest.fixture(scope="module")
def swing(hexa: Robot):
    """A 1.5 s multi-axis swing, I >= 0.037 m; platform accelerations up to 4.6 m/s^2 and 28 rad/s^2."""
    t = np.arange(0.0, 1.5 + DT_S / 2, DT_S)
    w = 2 * np.pi * np.array([1.0, 1.3, 1.7, 1.1, 1.9, 0.8])
    amplitude = np.array([0.04, 0.03, 0.04, 0.25, 0.2, 0.3])
    poses = np.array([0.0, 0.0, 0.42, 0.0, 0.0, 0.0]) + amplitude * np.sin(np.outer(t, w) + 0.3)
    return t, poses, actuator_torques(hexa, poses, t)


def test_power_balance_along_a_trajectory(hexa: Robot, swing) -> None:
    t, poses, result = swing
    assert result.valid.all()
    q_dot = np.gradient(solve_legs(hexa, poses).joints, t, axis=0)
    power = np.sum(result.torques * q_dot, axis=1)[2:-2]
    energy = kinetic_energy(hexa, poses, DT_S) + potential_energy(hexa, poses)[1:-1]
    dE_dt = (energy[2:] - energy[:-2]) / (2 * DT_S)
    residual = np.abs(power - dE_dt).max() / np.abs(power).max()
    assert residual < POWER_REL_TOL, residual
    # the check sees the inertia: gravity torques alone miss the balance by far
    gravity_power = np.sum(result.gravity_torques * q_dot, axis=1)[2:-2]
    assert np.abs(gravity_power - dE_dt).max() / np.abs(power).max() > 100 * POWER_REL_TOL


def test_given_rates_match_differenced_rates(hexa: Robot, swing) -> None:
    t, poses, result = swing
    q = solve_legs(hexa, poses).joints
    q_dot = (q[2:] - q[:-2]) / (2 * DT_S)
    q_ddot = (q[2:] - 2 * q[1:-1] + q[:-2]) / DT_S**2
    given = actuator_torques(hexa, poses[1:-1], t[1:-1], q_dot, q_ddot)
    assert np.abs(given.torques - result.torques[1:-1]).max() < 1e-9 * np.abs(result.torques).max()


def test_gravity_torques_grow_as_the_index_falls(hexa: Robot) -> None:
    """Paper Fig. 3 move (roll and pitch to 20 deg at z = 410 mm): I from 0.061 m to 0.020 m."""
    sampled = sample_trajectory(hexa, load_trajectory(ROOT / "trajectories" / "fig3_escape.yaml"))
    result = sampled_torques(sampled)
    assert result.valid.all()
    peak = np.abs(result.gravity_torques).max(axis=1)
    index = result.index
    assert index[0] > 0.06 and index.min() < 0.02
    assert peak[np.argmin(index)] > 3.0 * peak[0]  # 6.3 N m against 1.8 N m
    assert np.corrcoef(1.0 / index, peak)[0, 1] > 0.99  # |tau| grows like 1/I
    bands = torque_summary(result)["by_index"]
    assert [b["index_to_m"] for b in bands] == [0.029, 0.031, None]
    assert bands[0]["gravity_max_abs"] > bands[1]["gravity_max_abs"] > bands[2]["gravity_max_abs"]


def test_torques_blow_up_like_one_over_the_index(hexa: Robot) -> None:
    """At rest, z = 410 mm, roll = pitch from 10 to 27 deg: I falls from 0.043 m to 0.0011 m.

    max |tau| * I stays near 0.125 N m m (|tau| ~ 1/I): 2.8 N m at 10 deg, 4.2 N m at 16 deg
    (I = 0.029 m), 33 N m at 26 deg (over the built-in 30 N m), 113 N m at 27 deg.
    """
    tilts = np.radians([10.0, 16.0, 20.0, 24.0, 26.0, 27.0])
    poses = np.array([[0.0, 0.0, 0.41, a, a, 0.0] for a in tilts])
    result = actuator_torques(hexa, poses, np.arange(6.0), np.zeros((6, 6)), np.zeros((6, 6)))
    peaks = np.abs(result.torques).max(axis=1)
    assert np.all(np.diff(result.index) < 0) and np.all(np.diff(peaks) > 0)
    assert result.index[-1] < 0.002 and peaks[-1] > 100.0
    product = peaks * result.index
    assert product.max() / product.min() < 1.25, product
    assert result.over_limit.any(axis=1).tolist() == [False] * 4 + [True] * 2
    assert np.all(np.diff(result.condition) > 0)


def test_over_limit_mask_and_summary(hexa: Robot, swing) -> None:
    t, poses, result = swing
    assert np.isfinite(result.torques).all()
    assert not result.over_limit.any()  # 30 N m in the built-in file
    low = replace(hexa, dynamics=replace(hexa.dynamics, torque_limits=np.full(6, 1.5)))
    flagged = actuator_torques(low, poses, t)
    assert np.array_equal(flagged.over_limit, np.abs(flagged.torques) > 1.5)
    assert 0 < flagged.over_limit.sum() < flagged.over_limit.size
    summary = torque_summary(flagged)
    peaks = np.abs(flagged.torques).max(axis=0)
    assert summary["unit"] == "N m" and summary["limits"] == [1.5] * 6
    assert np.allclose(summary["max_abs"], peaks, rtol=0, atol=0)
    for j, time in enumerate(summary["time_of_max_s"]):
        assert abs(flagged.torques[np.searchsorted(t, time), j]) == peaks[j]
    spans = summary["over_limit_spans"]
    assert sum(1 for s in spans if s["actuator"] == 1) >= 1
    for span in spans:
        rows = (t >= span["start_s"]) & (t <= span["end_s"])
        assert flagged.over_limit[rows, span["actuator"] - 1].all()
        assert span["peak_abs"] == np.abs(flagged.torques[rows, span["actuator"] - 1]).max()
    assert sum(np.count_nonzero((t >= s["start_s"]) & (t <= s["end_s"])) for s in spans) == flagged.over_limit.sum()


def test_unreachable_pose_is_not_evaluated_and_fails_closed(hexa: Robot) -> None:
    poses = np.array([[0, 0, 0.40, 0, 0, 0], [0, 0, 0.90, 0, 0, 0], [0, 0, 0.40, 0, 0, 0]], dtype=float)
    result = actuator_torques(hexa, poses, [0.0, 0.1, 0.2], np.zeros((3, 6)), np.zeros((3, 6)))
    assert result.valid.tolist() == [True, False, True]
    assert np.isnan(result.torques[1]).all() and result.over_limit[1].all() and not result.over_limit[0].any()
    assert torque_summary(result)["unevaluable_samples"] == 1


def test_robot_without_dynamics_is_an_error(hexa: Robot) -> None:
    with pytest.raises(HexaCheckError, match="no 'dynamics' block"):
        actuator_torques(replace(hexa, dynamics=None), STATIC_POSES, [0.0, 1.0, 2.0, 3.0])
    with pytest.raises(HexaCheckError, match="strictly increasing"):
        actuator_torques(hexa, STATIC_POSES, [0.0, 1.0, 1.0, 3.0])
