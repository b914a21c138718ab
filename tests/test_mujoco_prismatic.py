"""The MuJoCo model and backend of the 6-UPS and 6-PUS built-ins (hexapod, linear_hexa): the model
loads and closes at home, a placed assembly sits at the pose, the shipped programmes are tracked,
and the backend's static actuator forces agree with the literal statics (tests/test_prismatic_forces.py).
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from hexa_check.backends.mujoco_backend import MujocoBackend, compiled_model  # noqa: E402
from hexa_check.cli.main import run  # noqa: E402
from hexa_check.dynamics.torques import actuator_torques  # noqa: E402
from hexa_check.kinematics.direct import direct_kinematics  # noqa: E402
from hexa_check.kinematics.inverse import solve_legs  # noqa: E402
from hexa_check.physics.mjcf import mjcf_text  # noqa: E402
from hexa_check.robot.loader import load_robot  # noqa: E402
from hexa_check.robot.servo import Servo  # noqa: E402
from hexa_check.simulation import simulate_trajectory  # noqa: E402
from hexa_check.trajectory import load_trajectory  # noqa: E402
from hexa_check.validation import ValidationOptions, validate_file  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_prismatic_forces import OFFSETS, literal_static_forces, platform_only, potential_gradient  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PROGRAMMES = {"hexapod": "hexapod_safe", "linear_hexa": "linear_hexa_safe"}
#: Platform tracking bound on the shipped safe programmes [m] (measured 4 um on both)
TRACKING_BOUND_M = 5e-5
CLOSURE_BOUND_M = 1e-4
#: Cycles a static hold runs before the forces are read: the hexapod turned by 69 deg (near Fichter's
#: singularity, I = 0.11 m) is soft in yaw (it sags 1.2 deg) and settles within 2e-5 after 1.5 s
HOLD_CYCLES = 2000


@pytest.fixture(scope="module", params=["hexapod", "linear_hexa"])
def robot(request):  # type: ignore[no-untyped-def]
    return load_robot(request.param)


@pytest.fixture(scope="module")
def runs(robot):  # type: ignore[no-untyped-def]
    trajectory = load_trajectory(str(ROOT / "trajectories" / f"{PROGRAMMES[robot.name]}.yaml"))
    return tuple(simulate_trajectory(robot, trajectory, ValidationOptions(backend=b)) for b in ("kinematic", "mujoco"))


def test_mjcf_loads_with_slides_and_closes_at_home(robot) -> None:  # type: ignore[no-untyped-def]
    model = mujoco.MjModel.from_xml_string(mjcf_text(robot))
    assert (model.nq, model.nv, model.neq, model.nu) == (25, 24, 6, 18)  # 18 tree dofs + free platform
    active = [model.joint(f"leg{i}_active") for i in range(1, 7)]
    assert all(j.type[0] == mujoco.mjtJoint.mjJNT_SLIDE for j in active)
    limits = np.array([model.jnt_actfrcrange[j.id] for j in active])
    assert np.array_equal(limits, np.tile([-1, 1], (6, 1)) * robot.dynamics.torque_limits[:, None])
    dyn = robot.dynamics
    total = dyn.platform.mass + dyn.payload.mass + 6 * (dyn.arm.mass + dyn.rod.mass)
    assert abs(float(model.body_mass.sum()) - total) < 1e-9
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)  # qpos0: the home assembly
    site = data.site
    gaps = [np.linalg.norm(site(f"leg{i}_rod_end").xpos - site(f"platform_joint{i}").xpos) for i in range(1, 7)]
    assert max(gaps) < 1e-12, gaps
    q_home = solve_legs(robot, robot.home_pose).joints[0]
    assert np.abs(data.qpos[[j.qposadr[0] for j in active]] - q_home).max() < 1e-15  # the value is q itself
    assert np.abs(data.xpos[model.body("platform").id] - robot.home_pose[:3]).max() < 1e-15


def test_placed_assembly_closes_every_loop_and_sits_at_the_pose(robot) -> None:  # type: ignore[no-untyped-def]
    backend = MujocoBackend(robot, robot.period_s, compiled_model(robot))
    pose = robot.home_pose + OFFSETS[robot.name][2]
    q = solve_legs(robot, pose).joints[0]
    backend._place(q)
    data = backend.data
    c = backend.compiled
    gaps = data.site_xpos[c.rod_sites] - data.site_xpos[c.platform_sites]
    assert np.abs(gaps).max() < 1e-12
    assert np.abs(data.qpos[c.active_qpos] - q).max() < 1e-9  # the direct kinematics' tolerance
    assert np.abs(data.xpos[c.platform_body] - pose[:3]).max() < 1e-9


@pytest.mark.parametrize("axis", range(6), ids=["x", "y", "z", "roll", "pitch", "yaw"])
def test_mass_matrix_gives_the_kinetic_energy_of_every_body(robot, axis: int) -> None:  # type: ignore[no-untyped-def]
    """1/2 v^T M v of the MJCF (every body, closed loops) against the kinetic energy written out with numpy
    (tests/test_prismatic_forces.py) for a twist of the platform along one pose axis at a tilted pose."""
    from test_prismatic_forces import _no_axial_inertia, kinetic_energy

    from hexa_check.robot.model import BodyInertia

    robot = _no_axial_inertia(robot)
    if robot.name == "linear_hexa":  # the sliders do not rotate: no inertia needed
        robot = replace(robot, dynamics=replace(robot.dynamics, arm=BodyInertia(0.5, np.zeros(3), np.zeros((3, 3)))))
    backend = MujocoBackend(robot, robot.period_s, compiled_model(robot))
    model, data = backend.compiled.model, backend.data
    dt = 1e-6
    step = 0.01 * dt * np.eye(6)[axis]  # 10 mm/s or 10 mrad/s
    pose = robot.home_pose + OFFSETS[robot.name][2]
    poses = np.array([pose - step, pose, pose + step])
    configurations = []
    for p in poses:
        backend._place(solve_legs(robot, p).joints[0])
        configurations.append(data.qpos.copy())
    v = np.zeros(model.nv)
    mujoco.mj_differentiatePos(model, v, 2 * dt, configurations[0], configurations[2])
    data.qpos[:] = configurations[1]
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)
    expected = kinetic_energy(robot, poses, dt)[0]
    ratio = 0.5 * v @ M @ v / expected
    assert abs(ratio - 1) < 1e-6  # measured <= 2.4e-8 (finite differences of the numpy form)


@pytest.mark.parametrize("n", range(4), ids=["home", "shifted", "tilted", "turned"])
def test_static_forces_agree_with_the_potential_energy_gradient(robot, n: int) -> None:  # type: ignore[no-untyped-def]
    """Held at rest, PD only (no feed-forward): MuJoCo's actuator forces against dU/dq (numpy and the
    closed form, tests/test_prismatic_forces.py) and Pinocchio, at the pose where the robot actually
    stands (it sags by F / kp)."""
    held_robot = replace(robot, servo=Servo(2e5, 2e3, 1e-3, feedforward=False))
    backend = MujocoBackend(held_robot, robot.period_s, compiled_model(held_robot))
    pose = robot.home_pose + OFFSETS[robot.name][n]
    q = solve_legs(robot, pose).joints[0]
    backend.start(q)
    for _ in range(HOLD_CYCLES):
        measured = backend.cycle(q)
    sagged = direct_kinematics(robot, measured[None, :], guess=pose).poses[0]
    held = backend.log.torques[-1]
    expected = potential_gradient(robot, sagged)
    assert np.abs(held - expected).max() < 1e-4 * np.abs(expected).max(), (held, expected)
    rest = np.zeros((2, 6))
    pinocchio = actuator_torques(robot, np.tile(sagged, (2, 1)), [0, 1], rest, rest).torques[0]
    assert np.abs(pinocchio - expected).max() < 1e-6 * np.abs(expected).max()
    # the legs' own weight is in MuJoCo's forces: the platform-only statics differ
    assert np.abs(literal_static_forces(platform_only(robot), sagged) - held).max() > 1e-2 * np.abs(held).max()


def test_shipped_programme_is_tracked(runs) -> None:  # type: ignore[no-untyped-def]
    kinematic, physics = runs
    assert kinematic.status == physics.status == "safe"
    p = physics.physics
    assert 0 < p["tracking_error_max_m"] < TRACKING_BOUND_M
    assert p["loop_closure_error_max_m"] < CLOSURE_BOUND_M
    assert p["effort_unit"] == "N" and p["saturated_cycles"] == 0
    # the supervisor's I from the simulated joints follows the ideal run's
    n = min(kinematic.log["index"].size, physics.log["index"].size)
    assert np.abs(kinematic.log["index"][:n] - physics.log["index"][:n]).max() < 1e-4
    # MuJoCo's servo forces along the programme against Pinocchio's inverse dynamics of the samples
    assert kinematic.torques["unit"] == "N"
    samples = physics.sampled
    rows = np.arange(50, samples.times.size)  # past the first 50 ms (servo transient)
    reference = actuator_torques(
        samples.robot,
        samples.poses[rows],
        samples.times[rows],
        samples.joint_velocity[rows],
        samples.joint_acceleration[rows],
    ).torques
    simulated = physics.log["torque_nm"][rows]
    error = np.abs(simulated - reference).max()
    # measured 0.57 % (hexapod) and 0.80 % (linear_hexa) of the peak with the cycle-averaged applied force
    assert error < 0.015 * np.abs(reference).max(), (error, np.abs(reference).max())


def test_cli_mjcf_and_simulate_say_forces(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "model.xml"
    assert run(["robot", "mjcf", "--robot", robot.name, "-o", str(out)]) == 0
    mujoco.MjModel.from_xml_path(str(out))
    path = str(ROOT / "trajectories" / f"{PROGRAMMES[robot.name]}.yaml")
    cmd = [sys.executable, "-m", "hexa_check.cli.main", "simulate", path, "--robot", robot.name, "--backend", "mujoco"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "force max [N] " in done.stdout and " N), saturated in 0 cycles" in done.stdout, done.stdout
    assert "joints max" not in done.stdout and " mm, loop closure max" in done.stdout


def test_replay_with_mujoco(robot, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    path = str(ROOT / "trajectories" / f"{PROGRAMMES[robot.name]}.yaml")
    samples = validate_file(path, ValidationOptions(escapes=False)).sampled
    # the log goes on for 0.5 s at the last pose, as a recording of a robot that comes to rest
    # does: replay audits the simulated robot, and a log cut while it still settles (the servos
    # lag the commands) ends in motion, which is an ``uncertified`` finding
    joints = np.vstack([samples.joints[:-1], np.repeat(samples.joints[-1:], 500, axis=0)])
    times = 1e-3 * np.arange(joints.shape[0])  # one row per 1 kHz cycle (the programme ends mid-cycle)
    log = tmp_path / "log.csv"
    rows = ["# units: m", "t,q1,q2,q3,q4,q5,q6"]
    rows += [",".join(repr(float(v)) for v in (t, *q)) for t, q in zip(times, joints, strict=True)]
    log.write_text("\n".join(rows) + "\n")
    out = tmp_path / "replay.json"
    args = ["replay", str(log), "--robot", robot.name, "--backend", "mujoco", "--format", "json", "-o", str(out)]
    assert run(args) == 0
    entry = json.loads(out.read_text())["trajectories"][0]
    assert entry["backend"] == "mujoco" and entry["status"] == "safe"
    assert 0 < entry["tracking_error_max_m"] < TRACKING_BOUND_M
    assert entry["loop_closure_error_max_m"] < CLOSURE_BOUND_M
