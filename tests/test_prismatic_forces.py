"""Actuator forces [N] of 6-UPS and 6-PUS robots (the kinematic backend's torque check) against
independent references that use numpy and the robot file only, never Pinocchio:

- massless legs: the statics of the platform written out literally from the leg lines,
  sum_i t_i [C_i x s_i; s_i] = -[c x m g; m g] (the leg tensions, J^-T of the weight wrench), and on a
  6-PUS robot the slider force F_i = t_i (s_i . u_i) (the rail takes the rest);
- legs with mass: F_i = dU/dq_i, central differences of the potential energy through the direct
  kinematics;
- in motion: the power balance sum_i F_i q_dot_i = d(T + U)/dt along a multi-axis swing, T from
  finite differences of every body's motion (leg bodies with no inertia about their own axis, so
  their spin, which the universal joint fixes, carries no energy).
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pinocchio")

from hexa_check.cli.main import run
from hexa_check.dynamics import GRAVITY_BASE, actuator_torques, torque_summary
from hexa_check.errors import InputError
from hexa_check.kinematics.direct import direct_kinematics
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.loader import load_robot, parse_robot
from hexa_check.robot.model import BodyInertia, PusGeometry, Robot
from hexa_check.yaml_source import load_yaml_text

ROOT = Path(__file__).resolve().parents[1]
GRAVITY = np.array(GRAVITY_BASE)
MASSLESS = BodyInertia(0.0, np.zeros(3), np.zeros((3, 3)))
#: per robot: home-relative static poses [m, rad] (home, shifted, tilted, yawed)
OFFSETS = {
    "hexapod": np.array(
        [
            [0, 0, 0, 0, 0, 0],
            [0.05, -0.04, 0.1, 0.1, -0.05, 0.2],
            [-0.08, 0.06, -0.05, -0.15, 0.12, -0.3],
            [0.0, 0.0, 0.1, 0.0, 0.0, 1.2],
        ]
    ),
    "linear_hexa": np.array(
        [
            [0, 0, 0, 0, 0, 0],
            [0.02, -0.02, 0.03, 0.08, -0.05, 0.1],
            [-0.03, 0.02, -0.02, -0.12, 0.1, -0.15],
            [0.0, 0.0, 0.0, 0.3, 0.3, 0.0],
        ]
    ),
}
DQ_M = 1e-6  # leg / slider step of the potential-energy differences [m]
DT_S = 5e-4
POWER_REL_TOL = 2e-5


def rotation(rpy: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll), written out here (not the package's)."""
    r, p, y = rpy
    Rx = np.array([[1, 0, 0], [0, math.cos(r), -math.sin(r)], [0, math.sin(r), math.cos(r)]])
    Ry = np.array([[math.cos(p), 0, math.sin(p)], [0, 1, 0], [-math.sin(p), 0, math.cos(p)]])
    Rz = np.array([[math.cos(y), -math.sin(y), 0], [math.sin(y), math.cos(y), 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def leg_lines(robot: Robot, pose: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(C (6, 3), s (6, 3), B (6, 3)) at ``pose``: platform joints, unit leg (rod) directions from B to C,
    and the base-side joints (6-UPS: A_i; 6-PUS: the slider, from the closed form q = d.u + b sqrt(...))."""
    g = robot.geometry
    C = pose[:3] + g.platform_joints @ rotation(pose[3:]).T
    if isinstance(g, PusGeometry):
        d = C - g.rail_points
        du = np.sum(d * g.rail_directions, axis=1)
        q = du + g.slider_branch * np.sqrt(du**2 - np.sum(d * d, axis=1) + g.rod_lengths**2)
        B = g.rail_points + q[:, None] * g.rail_directions
    else:
        B = g.base_joints
    s = (C - B) / np.linalg.norm(C - B, axis=1, keepdims=True)
    return C, s, B


def at_rest(robot: Robot, pose: np.ndarray):  # type: ignore[no-untyped-def]
    return actuator_torques(robot, np.tile(pose, (2, 1)), [0.0, 1.0], np.zeros((2, 6)), np.zeros((2, 6)))


def platform_only(robot: Robot) -> Robot:
    return replace(robot, dynamics=replace(robot.dynamics, arm=MASSLESS, rod=MASSLESS))


def literal_static_forces(robot: Robot, pose: np.ndarray) -> np.ndarray:
    """Actuator forces [N] (6,) holding the platform and payload at ``pose`` with massless legs."""
    dyn = robot.dynamics
    C, s, _ = leg_lines(robot, pose)
    W = np.vstack([np.cross(C, s).T, s.T])  # columns: unit leg wrenches [C_i x s_i; s_i]
    R = rotation(pose[3:])
    parts = [b for b in (dyn.platform, dyn.payload) if b is not None]
    mass = sum(b.mass for b in parts)
    com = pose[:3] + R @ sum(b.mass * b.com for b in parts) / mass
    weight = mass * GRAVITY
    tension = np.linalg.solve(W, -np.concatenate([np.cross(com, weight), weight]))
    g = robot.geometry
    return tension * np.sum(s * g.rail_directions, axis=1) if isinstance(g, PusGeometry) else tension


def bodies(robot: Robot, poses: np.ndarray) -> list[tuple[BodyInertia, np.ndarray, np.ndarray | None, np.ndarray]]:
    """Every body as (inertia, centre of mass (N, 3), rotation (N, 3, 3) or None, axis (N, 3)).

    Leg bodies (rotation None) have their centres of mass on their x axis (the built-ins do), so the
    centre is the joint plus com_x times the axis: 6-UPS cylinder from A_i along s_i, piston from C_i
    along s_i; 6-PUS slider at B_i + R_rail com (it does not rotate), rod from B_i along s_i.
    """
    dyn, g = robot.dynamics, robot.geometry
    lines = [leg_lines(robot, p) for p in poses]
    C, s, B = (np.stack([line[k] for line in lines]) for k in range(3))
    out = []
    for i in range(6):
        assert np.allclose(dyn.arm.com[1:], 0) and np.allclose(dyn.rod.com[1:], 0)
        if isinstance(g, PusGeometry):
            u = np.broadcast_to(g.rail_directions[i], B[:, i].shape)
            out.append((dyn.arm, B[:, i] + dyn.arm.com[0] * u, None, u))
            out.append((dyn.rod, B[:, i] + dyn.rod.com[0] * s[:, i], None, s[:, i]))
        else:
            out.append((dyn.arm, B[:, i] + dyn.arm.com[0] * s[:, i], None, s[:, i]))
            out.append((dyn.rod, C[:, i] + dyn.rod.com[0] * s[:, i], None, s[:, i]))
    R = np.stack([rotation(p[3:]) for p in poses])
    for body in (dyn.platform, dyn.payload):
        if body is not None:
            out.append((body, poses[:, :3] + R @ body.com, R, R[:, :, 0]))
    return out


def potential_energy(robot: Robot, poses: np.ndarray) -> np.ndarray:
    """U = -sum m g . c [J], shape (N,)."""
    return -sum(body.mass * (com @ GRAVITY) for body, com, _, _ in bodies(robot, poses))


def kinetic_energy(robot: Robot, poses: np.ndarray, dt: float) -> np.ndarray:
    """T [J], shape (N - 2,), at the interior samples, velocities by central differences in time.

    Leg bodies: translation plus the tumbling of their axis, 1/2 I_perp |x cross x_dot|^2 (their
    inertia about the axis must be zero, see the module docstring); the platform and payload: full.
    """
    total = np.zeros(poses.shape[0] - 2)
    for body, com, R, axis in bodies(robot, poses):
        v = (com[2:] - com[:-2]) / (2 * dt)
        total += 0.5 * body.mass * np.sum(v * v, -1)
        if R is None:
            assert body.inertia[0, 0] == 0.0 and body.inertia[1, 1] == body.inertia[2, 2]
            omega = np.cross(axis[1:-1], (axis[2:] - axis[:-2]) / (2 * dt))
            total += 0.5 * body.inertia[1, 1] * np.sum(omega * omega, -1)
            continue
        Wm = (R[2:] - R[:-2]) / (2 * dt) @ np.swapaxes(R[1:-1], 1, 2)  # skew(omega), to O(dt^2)
        omega = 0.5 * np.stack([Wm[:, 2, 1] - Wm[:, 1, 2], Wm[:, 0, 2] - Wm[:, 2, 0], Wm[:, 1, 0] - Wm[:, 0, 1]], -1)
        omega_body = np.einsum("nji,nj->ni", R[1:-1], omega)
        total += 0.5 * np.einsum("ni,ij,nj->n", omega_body, body.inertia, omega_body)
    return total


@pytest.fixture(scope="module", params=["hexapod", "linear_hexa"])
def robot(request) -> Robot:  # type: ignore[no-untyped-def]
    return load_robot(request.param)


def test_builtins_carry_masses_and_force_limits(robot: Robot) -> None:
    dyn = robot.dynamics
    assert dyn is not None and dyn.payload is not None and dyn.platform.mass > 0
    assert robot.effort_unit == "N" and robot.effort_name == "force"
    expected = {"hexapod": 1500.0, "linear_hexa": 300.0}[robot.name]
    assert np.array_equal(dyn.torque_limits, np.full(6, expected))


@pytest.mark.parametrize("n", range(4), ids=["home", "shifted", "tilted", "turned"])
def test_static_forces_with_massless_legs_are_the_literal_statics(robot: Robot, n: int) -> None:
    pose = robot.home_pose + OFFSETS[robot.name][n]
    light = platform_only(robot)
    expected = literal_static_forces(light, pose)
    result = at_rest(light, pose)
    assert result.unit == "N" and result.valid.all()
    assert np.array_equal(result.torques, result.gravity_torques)  # at rest there is only gravity
    assert np.abs(result.torques[0] - expected).max() <= 1e-9 * np.abs(expected).max(), (result.torques[0], expected)


def potential_gradient(robot: Robot, pose: np.ndarray) -> np.ndarray:
    """dU/dq [N] (6,) at ``pose`` by central differences of the leg (slider) values through the
    direct kinematics: the static actuator forces."""
    q = solve_legs(robot, pose[None]).joints[0]
    dU = np.empty(6)
    for i in range(6):
        step = np.zeros(6)
        step[i] = DQ_M
        found = direct_kinematics(robot, np.stack([q + step, q - step]), guess=pose)
        assert found.ok.all()
        U_plus, U_minus = potential_energy(robot, found.poses)
        dU[i] = (U_plus - U_minus) / (2 * DQ_M)
    return dU


@pytest.mark.parametrize("n", range(4), ids=["home", "shifted", "tilted", "turned"])
def test_static_forces_are_the_gradient_of_potential_energy(robot: Robot, n: int) -> None:
    pose = robot.home_pose + OFFSETS[robot.name][n]
    result = at_rest(robot, pose)
    dU = potential_gradient(robot, pose)
    error = np.abs(result.torques[0] - dU).max() / np.abs(dU).max()
    assert error < 1e-6, (result.torques[0], dU, error)
    # the legs' own weight matters: the platform-only statics differ by more than the tolerance
    assert np.abs(literal_static_forces(platform_only(robot), pose) - dU).max() > 1e-3 * np.abs(dU).max()


def _no_axial_inertia(robot: Robot) -> Robot:
    """The leg bodies without inertia about their own axis (see :func:`kinetic_energy`)."""
    dyn = robot.dynamics

    def strip(b: BodyInertia) -> BodyInertia:
        return BodyInertia(b.mass, b.com, np.diag([0.0, b.inertia[1, 1], b.inertia[1, 1]]))

    return replace(robot, dynamics=replace(dyn, arm=strip(dyn.arm), rod=strip(dyn.rod)))


def test_power_balance_along_a_swing(robot: Robot) -> None:
    robot = _no_axial_inertia(robot)
    if robot.name == "linear_hexa":  # the slider is a block: no rotation, its inertia unused
        robot = replace(robot, dynamics=replace(robot.dynamics, arm=BodyInertia(0.5, np.zeros(3), np.zeros((3, 3)))))
    t = np.arange(0.0, 1.5 + DT_S / 2, DT_S)
    w = 2 * np.pi * np.array([1.0, 1.3, 1.7, 1.1, 1.9, 0.8])
    amplitude = {"hexapod": [0.05, 0.04, 0.05, 0.12, 0.1, 0.2], "linear_hexa": [0.02, 0.02, 0.03, 0.1, 0.1, 0.15]}
    poses = robot.home_pose + np.array(amplitude[robot.name]) * np.sin(np.outer(t, w) + 0.3)
    result = actuator_torques(robot, poses, t)
    assert result.valid.all()
    q_dot = np.gradient(solve_legs(robot, poses).joints, t, axis=0)
    power = np.sum(result.torques * q_dot, axis=1)[2:-2]
    energy = kinetic_energy(robot, poses, DT_S) + potential_energy(robot, poses)[1:-1]
    dE_dt = (energy[2:] - energy[:-2]) / (2 * DT_S)
    residual = np.abs(power - dE_dt).max() / np.abs(power).max()
    assert residual < POWER_REL_TOL, residual
    gravity_power = np.sum(result.gravity_torques * q_dot, axis=1)[2:-2]  # the check sees the inertia
    assert np.abs(gravity_power - dE_dt).max() / np.abs(power).max() > 100 * POWER_REL_TOL


def test_summary_and_findings_say_forces_in_newtons(robot: Robot) -> None:
    from hexa_check.torque_check import torque_findings

    weak = replace(robot, dynamics=replace(robot.dynamics, torque_limits=np.full(6, 1.0)))
    t = np.arange(0.0, 0.01, 0.001)
    poses = np.tile(robot.home_pose, (t.size, 1))
    summary, findings = torque_findings(weak, t, poses, np.full(t.size, 7, dtype=np.int64), 0.029)
    assert summary is not None and summary["unit"] == "N"
    assert len(findings) == 6 and findings[0].message.startswith("actuator 1 force ")
    assert " N (limit 1.0 N) from t = 0.000 s" in findings[0].message
    assert torque_summary(at_rest(robot, robot.home_pose))["unit"] == "N"


def test_three_samples_give_the_static_forces_at_rest() -> None:
    """Three equal samples (rates by differences): the accelerations are 0, not uninitialised memory
    (every architecture: the Hexa's torques too)."""
    for name in ("hexa", "hexapod"):
        robot = load_robot(name)
        result = actuator_torques(robot, np.tile(robot.home_pose, (3, 1)), [0.0, 0.001, 0.002])
        assert np.abs(result.torques - at_rest(robot, robot.home_pose).torques[0]).max() < 1e-9, name


def _robot_text(name: str) -> str:
    return (ROOT / "hexa_check" / "robot" / "builtin" / f"{name}.yaml").read_text()


@pytest.mark.parametrize(
    ("name", "edit", "expected"),
    [
        ("hexapod", ("  force: 1500", "  force: -3"), "actuators.force: expected positive limits [N]"),
        ("hexapod", ("  piston: {mass: 1,", "  pistn: {mass: 1,"), "pistn"),
        ("linear_hexa", ("  slider: {mass: 0.5,", "  slider: {mass: -0.5,"), "dynamics.slider.mass"),
        ("hexapod", ("  cylinder: {mass: 3, com: [0.2, 0, 0]", "  cylinder: {mass: 3, com: [0.2, 0]"), "cylinder.com"),
    ],
)
def test_bad_dynamics_is_a_located_input_error(name: str, edit: tuple[str, str], expected: str) -> None:
    text = _robot_text(name)
    assert edit[0] in text
    bad = text.replace(edit[0], edit[1])
    line = next(n for n, row in enumerate(bad.splitlines(), 1) if edit[1] in row)
    with pytest.raises(InputError) as info:
        parse_robot(load_yaml_text(bad, "robot.yaml"), "robot.yaml")
    message = str(info.value)
    assert message.startswith(f"robot.yaml:{line}:") and expected in message, message


def test_force_limit_without_masses_is_refused(capsys, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    text = _robot_text("hexapod")
    path = tmp_path / "robot.yaml"
    path.write_text(text[: text.index("# Masses [kg]")])
    assert run(["robot", "show", "--robot", str(path)]) == 2
    err = capsys.readouterr().err
    line = text.splitlines().index("  force: 1500") + 1
    assert f"robot.yaml:{line}: actuators.force: force limits need masses to be checked; add a dynamics block " in err
    assert "(platform, cylinder, piston)" in err and "Traceback" not in err


@pytest.mark.parametrize(
    ("name", "keys"),
    [
        ("hexapod", ["platform", "cylinder", "piston", "payload", "force_limits"]),
        ("linear_hexa", ["platform", "slider", "rod", "payload", "force_limits"]),
        ("hexa", ["platform", "arm", "rod", "payload", "torque_limits"]),
    ],
)
def test_robot_show_json_names_the_bodies_as_the_file(name: str, keys: list[str]) -> None:
    dynamics = load_robot(name).as_json()["dynamics"]
    assert list(dynamics) == keys
    assert dynamics[keys[-1]] == [{"hexapod": 1500.0, "linear_hexa": 300.0, "hexa": 30.0}[name]] * 6
