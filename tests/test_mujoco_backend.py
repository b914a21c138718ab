"""The MuJoCo physics backend: model, agreement with the kinematic backend and Pinocchio, physical findings.

Models are compiled once per robot and options (``compiled_model``); runs are shared through
module-scoped fixtures.
"""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from hexa_check.backends.mujoco_backend import MujocoBackend, compiled_model  # noqa: E402
from hexa_check.cli.main import run  # noqa: E402
from hexa_check.dynamics.torques import actuator_torques  # noqa: E402
from hexa_check.index.measure import singularity_index  # noqa: E402
from hexa_check.kinematics.direct import direct_kinematics  # noqa: E402
from hexa_check.kinematics.inverse import solve_legs  # noqa: E402
from hexa_check.physics.mjcf import SOLREF_STEPS, TIMESTEP_S, ModelOptions, mjcf_text  # noqa: E402
from hexa_check.replay import replay_file  # noqa: E402
from hexa_check.robot.loader import load_robot  # noqa: E402
from hexa_check.robot.servo import Servo  # noqa: E402
from hexa_check.simulation import simulate_file, simulate_trajectory  # noqa: E402
from hexa_check.supervisor import STATES  # noqa: E402
from hexa_check.trajectory import load_trajectory  # noqa: E402
from hexa_check.validation import ValidationOptions, validate_file  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ("fig3_escape", "braking_fast_approach", "singular_crossing", "pick_place_safe")
STOP, RUN = STATES.index("stop"), STATES.index("run")
#: Loop-closure bound on every shipped programme [m] (the connect equalities' softness).
CLOSURE_BOUND_M = 1e-4


def _stiff(robot):  # type: ignore[no-untyped-def]
    """Ample torque (no clamp) and stiff servos: kp 30000 N m/rad, kd 100 N m s/rad, feed-forward."""
    return replace(robot, servo=Servo(3e4, 100.0, 1e-3), dynamics=replace(robot.dynamics, torque_limits=None))


@pytest.fixture(scope="module")
def hexa():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


@pytest.fixture(scope="module")
def stiff_runs(hexa):  # type: ignore[no-untyped-def]
    robot = _stiff(hexa)
    out = {}
    for name in SHIPPED:
        trajectory = load_trajectory(str(ROOT / "trajectories" / f"{name}.yaml"))
        out[name] = tuple(
            simulate_trajectory(robot, trajectory, ValidationOptions(backend=b)) for b in ("kinematic", "mujoco")
        )
    return out


@pytest.fixture(scope="module")
def default_runs():  # type: ignore[no-untyped-def]
    return {name: simulate_file(str(ROOT / "trajectories" / f"{name}.yaml"), ValidationOptions(backend="mujoco"))
            for name in SHIPPED}  # fmt: skip


def _stop_distance(log: dict) -> float:  # type: ignore[type-arg]
    rows = np.flatnonzero(log["state"] == STOP)
    return float(np.linalg.norm(log["pose"][rows[-1], :3] - log["pose"][rows[0], :3]))


# --- the model ---------------------------------------------------------------------------------


def test_mjcf_structure_masses_gravity_and_closures(hexa, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    out = tmp_path / "hexa.xml"
    assert run(["robot", "mjcf", "-o", str(out)]) == 0
    model = mujoco.MjModel.from_xml_path(str(out))
    kinds = [int(model.jnt_type[j]) for j in range(model.njnt)]
    assert kinds.count(mujoco.mjtJoint.mjJNT_HINGE) == 18 and kinds.count(mujoco.mjtJoint.mjJNT_FREE) == 1
    assert model.nv == 24 and model.neq == 6 and model.nu == 18
    assert all(model.eq_type[k] == mujoco.mjtEq.mjEQ_CONNECT for k in range(6))
    assert model.eq_solref[:, 0] == pytest.approx(SOLREF_STEPS * TIMESTEP_S)
    assert model.opt.timestep == TIMESTEP_S <= 0.5e-3
    assert np.allclose(model.opt.gravity, [0.0, 0.0, 9.81])  # +z from the base towards the platform: down
    dyn = hexa.dynamics
    expected = 6 * (dyn.arm.mass + dyn.rod.mass) + dyn.platform.mass + dyn.payload.mass
    assert model.body_subtreemass[0] == pytest.approx(expected, rel=1e-9)
    light = mujoco.MjModel.from_xml_string(mjcf_text(hexa, ModelOptions(payload=False)))
    assert light.body_subtreemass[0] == pytest.approx(expected - dyn.payload.mass, rel=1e-9)
    # servo clamp from actuators.torque, on the joint (the sum of kp, kd and feed-forward)
    active = [model.joint(f"leg{i}_active").id for i in range(1, 7)]
    assert np.all(model.jnt_actfrclimited[active]) and np.allclose(model.jnt_actfrcrange[active], [-30.0, 30.0])


def test_placed_assembly_closes_every_loop_and_sits_at_the_pose(hexa) -> None:  # type: ignore[no-untyped-def]
    backend = MujocoBackend(hexa, hexa.period_s, compiled_model(hexa))
    pose = np.array([0.02, -0.01, 0.43, 0.1, -0.05, 0.2])
    backend._place(solve_legs(hexa, pose).joints[0])
    data, c = backend.data, backend.compiled
    gaps = np.linalg.norm(data.site_xpos[c.rod_sites] - data.site_xpos[c.platform_sites], axis=1)
    assert gaps.max() < 1e-12
    assert np.linalg.norm(data.xpos[c.platform_body] - pose[:3]) < 1e-12


def test_robot_mjcf_needs_masses(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    text = (ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()
    text = text.split("\ndynamics:")[0].replace("  torque: 30\n", "")
    robot = tmp_path / "bare.yaml"
    robot.write_text(text)
    assert run(["robot", "mjcf", "--robot", str(robot)]) == 2
    assert "no 'dynamics' block" in capsys.readouterr().err


# --- agreement with the kinematic backend ------------------------------------------------------


@pytest.mark.parametrize("name", SHIPPED)
def test_stiff_servos_match_the_kinematic_backend(stiff_runs, name: str) -> None:  # type: ignore[no-untyped-def]
    kinematic, physics = stiff_runs[name]
    assert physics.backend == "mujoco" and kinematic.backend == "kinematic"
    trips = [[e.t_s for e in r.events if e.state == "stop"] for r in (kinematic, physics)]
    assert trips[0] == trips[1]  # the same trip sample (or none)
    k, m = kinematic.log, physics.log
    if trips[0]:
        assert abs(_stop_distance(k) - _stop_distance(m)) < 0.5e-3
    # cycle by cycle while running and stopping: the pose the supervisor sees, and MuJoCo's platform
    rows = np.flatnonzero(k["state"] <= STOP)
    assert np.max(np.linalg.norm(k["pose"][rows, :3] - m["pose"][rows, :3], axis=1)) < 0.5e-3
    assert np.max(np.linalg.norm(k["pose"][rows, :3] - m["platform_positions"][rows], axis=1)) < 0.5e-3
    assert np.linalg.norm(k["pose"][-1, :3] - m["pose"][-1, :3]) < 0.5e-3  # where it holds


def test_stiff_runs_fail_without_the_stiffness(hexa) -> None:  # type: ignore[no-untyped-def]
    """The agreement above is the servo's doing: soft servos without feed-forward lag and trip later."""
    soft = replace(_stiff(hexa), servo=Servo(3000.0, 30.0, 1e-3, feedforward=False))
    trajectory = load_trajectory(str(ROOT / "trajectories" / "fig3_escape.yaml"))
    physics = simulate_trajectory(soft, trajectory, ValidationOptions(backend="mujoco"))
    assert [e.t_s for e in physics.events if e.state == "stop"] != [1.21]
    assert physics.physics["tracking_error_max_m"] > 0.5e-3  # type: ignore[operator]


@pytest.mark.parametrize("name", SHIPPED)
def test_loop_closure_error_below_the_bound(default_runs, name: str) -> None:  # type: ignore[no-untyped-def]
    result = default_runs[name]
    closure = result.log["closure_error_m"]
    assert closure.size == result.log["t"].size
    assert 0.0 < result.physics["loop_closure_error_max_m"] == closure.max() < CLOSURE_BOUND_M


# --- torques against Pinocchio's closed-loop inverse dynamics ----------------------------------


@pytest.mark.parametrize(("feedforward", "bound"), [(True, 0.005), (False, 0.015)])
def test_torques_agree_with_pinocchio_along_a_slow_programme(hexa, feedforward: bool, bound: float) -> None:  # type: ignore[no-untyped-def]
    """fig3_escape's slow tilt (run phase): MuJoCo's servo torques vs Pinocchio, gravity included in both.

    Without feed-forward the torques are the PD's reaction alone, so the agreement is physics, not
    a copy of the feed-forward.
    """
    robot = replace(_stiff(hexa), servo=Servo(3e4, 100.0, 1e-3, feedforward=feedforward))
    trajectory = load_trajectory(str(ROOT / "trajectories" / "fig3_escape.yaml"))
    physics = simulate_trajectory(robot, trajectory, ValidationOptions(backend="mujoco"))
    validated = validate_file(str(ROOT / "trajectories" / "fig3_escape.yaml"), ValidationOptions(escapes=False))
    samples = validated.sampled
    rows = np.flatnonzero(physics.log["state"] == RUN)[50:]  # past the first 50 ms (servo transient)
    reference = actuator_torques(
        robot, samples.poses[rows], samples.times[rows], samples.joint_velocity[rows], samples.joint_acceleration[rows]
    ).torques
    simulated = physics.log["torque_nm"][rows]
    error = np.abs(simulated - reference).max()
    scale = np.abs(reference).max()
    assert scale > 1.5  # N m: gravity dominates this slow programme
    assert error < bound * scale  # measured: 0.05 % of the 4.3 N m peak with feed-forward, 0.8 % without


def test_static_torque_under_payload_grows_as_the_index_falls(hexa) -> None:  # type: ignore[no-untyped-def]
    """Held at rest (PD only, no feed-forward) along fig3's tilt: |tau| max grows as I falls, like Pinocchio."""
    robot = replace(hexa, servo=Servo(3e4, 100.0, 1e-3, feedforward=False))
    tilt = np.radians(np.linspace(2.0, 22.0, 8))
    poses = np.column_stack([np.zeros(8), np.zeros(8), np.linspace(0.43, 0.408, 8), tilt, tilt, np.zeros(8)])
    index = singularity_index(robot, poses)
    assert np.all(np.diff(index) < 0) and index[-1] < 0.029
    model = compiled_model(robot)
    held, sagged = [], []
    for pose in poses:
        backend = MujocoBackend(robot, robot.period_s, model)
        q = solve_legs(robot, pose).joints[0]
        backend.start(q)
        for _ in range(50):
            measured = backend.cycle(q)
        held.append(np.abs(backend.log.torques[-1]).max())
        sagged.append(direct_kinematics(robot, measured[None, :], guess=pose).poses[0])
    simulated = np.array(held)
    # Pinocchio at the pose where the robot actually stands (it sags by tau / kp; near the singular
    # region that sag moves the pose enough to change the torque by several per cent)
    rest = np.zeros((8, 6))
    reference = np.abs(actuator_torques(robot, np.array(sagged), np.arange(8.0), rest, rest).torques).max(1)
    commanded = np.abs(actuator_torques(robot, poses, np.arange(8.0), rest, rest).torques).max(1)
    assert np.all(np.diff(simulated) > 0) and np.all(np.diff(commanded) > 0)  # both grow as I falls
    assert np.corrcoef(simulated, 1.0 / index)[0, 1] > 0.99  # the 1/I trend Pinocchio shows
    assert np.corrcoef(commanded, 1.0 / index)[0, 1] > 0.99
    assert np.abs(simulated - reference).max() < 0.01 * reference.max()


# --- the torque-limited stop -------------------------------------------------------------------


@pytest.fixture(scope="module")
def weak():  # type: ignore[no-untyped-def]
    path = str(ROOT / "tests" / "data" / "torque_limited_stop.yaml")
    return simulate_file(path), simulate_file(path, ValidationOptions(backend="mujoco"))


def test_torque_limit_makes_the_real_stop_longer_and_cross_below(weak) -> None:  # type: ignore[no-untyped-def]
    kinematic, physics = weak
    robot = load_robot(str(ROOT / "tests" / "data" / "hexa_weak_drives.yaml"))
    assert robot.dynamics.torque_limits.max() == 6.0
    k_rows = np.flatnonzero(kinematic.log["state"] == STOP)
    assert np.nanmin(kinematic.log["index"][k_rows]) >= 0.029  # the kinematic stop stays clear
    stop = physics.physics["stop"]
    real, kin = stop["realised"], stop["kinematic"]
    assert kin["index_min"] >= 0.029 > real["index_min"]
    assert real["duration_s"] > kin["duration_s"]
    assert kin["duration_s"] == pytest.approx(k_rows.size * 1e-3, abs=1.5e-3)  # the kinematic backend's own stop
    crossing = [f for f in physics.findings if f.cause == "torque" and "realised stop" in f.message]
    assert len(crossing) == 1
    text = crossing[0].message
    assert f"{real['duration_s'] * 1e3:.0f} ms" in text and f"{kin['duration_s'] * 1e3:.0f} ms" in text
    assert f"I = {real['index_min']:.4f} m" in text and "stays clear" in text
    assert crossing[0].line == 12  # the fast approach
    assert physics.physics["saturated_cycles"] > 0
    assert not any("realised stop" in f.message for f in kinematic.findings)


def test_tracking_finding_located_at_the_line(hexa, tmp_path: Path) -> None:  # type: ignore[no-untyped-def]
    """A soft servo (kp 300 N m/rad, no feed-forward) cannot hold the tolerance: `tracking` at the move's line."""
    robot = replace(hexa, servo=Servo(300.0, 10.0, 1e-3, feedforward=False))
    trajectory = load_trajectory(str(ROOT / "trajectories" / "pick_place_safe.yaml"))
    result = simulate_trajectory(robot, trajectory, ValidationOptions(backend="mujoco"))
    tracking = [f for f in result.findings if f.cause == "tracking"]
    assert tracking and result.status == "unsafe"
    lines = {step.line for step in trajectory.steps}
    assert all(f.line in lines for f in tracking)
    worst = result.log["tracking_error_m"].max()
    assert worst > 1e-3 and f"{worst * 1e3:.2f} mm" in " ".join(f.message for f in tracking)


# --- reports and the command line --------------------------------------------------------------


def test_simulate_json_fields(tmp_path: Path) -> None:
    out = tmp_path / "sim.json"
    path = str(ROOT / "trajectories" / "fig3_escape.yaml")
    assert run(["simulate", path, "--backend", "mujoco", "--format", "json", "-o", str(out)]) == 1
    entry = json.loads(out.read_text())["trajectories"][0]
    assert entry["backend"] == "mujoco"
    assert 0 < entry["tracking_error_max_m"] < 1e-3
    assert 0 < entry["loop_closure_error_max_m"] < CLOSURE_BOUND_M
    assert len(entry["torque_max_nm"]) == 6 and all(0 < v <= 30.0 for v in entry["torque_max_nm"])
    assert [e["state"] for e in entry["events"]] == ["run", "stop", "escape", "hold"]
    assert set(entry["physics"]["stop"]) == {"realised", "kinematic"}
    out_k = tmp_path / "kin.json"
    assert run(["simulate", path, "--format", "json", "-o", str(out_k)]) == 1
    kin = json.loads(out_k.read_text())["trajectories"][0]
    assert kin["backend"] == "kinematic" and kin["tracking_error_max_m"] == 0.0 == kin["loop_closure_error_max_m"]
    assert len(kin["torque_max_nm"]) == 6 and "physics" not in kin


def test_log_dir_has_the_physics_columns(tmp_path: Path) -> None:
    path = str(ROOT / "trajectories" / "fig3_escape.yaml")
    assert run(["simulate", path, "--backend", "mujoco", "--log-dir", str(tmp_path), "--format", "json"]) == 1
    rows = (tmp_path / "fig3_escape.sim.csv").read_text().splitlines()
    header = rows[0].split(",")
    assert header[-8:] == ["tracking_error_m", "closure_error_m"] + [f"tau{i}_nm" for i in range(1, 7)]
    last = dict(zip(header, rows[-1].split(","), strict=True))
    assert 0.0 <= float(last["closure_error_m"]) < CLOSURE_BOUND_M and abs(float(last["tau1_nm"])) < 30.0
    npz = np.load(tmp_path / "fig3_escape.sim.npz")
    assert npz["tracking_error_m"].shape == (len(rows) - 1,) and npz["torque_nm"].shape == (len(rows) - 1, 6)


@pytest.mark.parametrize(
    ("servo", "expected"),
    [
        ("{stiffness: -5}", "actuators.servo.stiffness"),
        ("{feedforward: 1}", "actuators.servo.feedforward: expected true or false"),
        ("{stifness: 5}", "stifness"),
    ],
)
def test_bad_servo_block_is_an_input_error(tmp_path: Path, capsys, servo: str, expected: str) -> None:  # type: ignore[no-untyped-def]
    text = (ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()
    robot = tmp_path / "robot.yaml"
    robot.write_text(text.replace("  torque: 30\n", f"  torque: 30\n  servo: {servo}\n"))
    assert run(["robot", "mjcf", "--robot", str(robot)]) == 2
    err = capsys.readouterr().err
    line = text.splitlines().index("  torque: 30") + 2
    assert err.startswith(f"{robot}:{line}:") and expected in err and "Traceback" not in err


def test_terminal_and_html_show_the_physics(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = str(ROOT / "tests" / "data" / "torque_limited_stop.yaml")
    assert run(["simulate", path, "--backend", "mujoco", "--html", str(tmp_path)]) == 1
    text = capsys.readouterr().out
    assert "physics (mujoco, 0.25 ms steps): tracking max" in text
    assert "stop: realised" in text and "; kinematic" in text
    page = (tmp_path / "torque_limited_stop.html").read_text()
    assert "<dt>backend</dt><dd>mujoco</dd>" in page and "loop closure max" in page and "stop: realised" in page


def test_replay_with_mujoco_compares_with_the_log(tmp_path: Path) -> None:
    validated = validate_file(str(ROOT / "trajectories" / "pick_place_safe.yaml"), ValidationOptions(escapes=False))
    samples = validated.sampled
    log = tmp_path / "log.csv"
    rows = ["# units: rad", "t,q1,q2,q3,q4,q5,q6"]
    rows += [",".join(repr(float(v)) for v in (t, *q)) for t, q in zip(samples.times, samples.joints, strict=True)]
    log.write_text("\n".join(rows) + "\n")
    result = replay_file(str(log), ValidationOptions(backend="mujoco"))
    assert result.backend == "mujoco" and result.status == "safe"
    assert 0 < result.physics["tracking_error_max_m"] < 1e-3  # type: ignore[operator]
    assert 0 < result.physics["joint_tracking_error_max_rad"] < 2e-3  # type: ignore[operator]
    assert result.physics["loop_closure_error_max_m"] < CLOSURE_BOUND_M  # type: ignore[operator]
    # the audited joints are the simulated ones, not the log's
    assert 0 < np.abs(result.sampled.joints - samples.joints).max() < 2e-3
    out = tmp_path / "replay.json"
    assert run(["replay", str(log), "--backend", "mujoco", "--format", "json", "-o", str(out)]) == 0
    assert json.loads(out.read_text())["trajectories"][0]["backend"] == "mujoco"


def test_replay_with_mujoco_needs_an_even_log(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    log = tmp_path / "uneven.csv"
    q = "0.9,0.9,0.9,0.9,0.9,0.9"
    log.write_text(f"# units: rad\nt,q1,q2,q3,q4,q5,q6\n0.000,{q}\n0.001,{q}\n0.002,{q}\n0.010,{q}\n0.011,{q}\n")
    assert run(["replay", str(log), "--backend", "mujoco"]) == 2
    err = capsys.readouterr()
    assert f"{log}:6:" in err.out + err.err and "one row per controller cycle" in err.out + err.err


def test_the_realised_stop_is_compared_with_the_stop_the_supervisor_commanded(tmp_path: Path) -> None:
    """The linear Hexa tilting past its threshold (margin 1.2 mm): the supervisor commands a path
    stop, but the physics block compared MuJoCo's with a per-axis one (lowest I 0.0284 m against
    the path stop's 0.0288 m) and raised a false ``tracking`` finding (an audit's case).
    Reference: the kinematic backend's run of the same programme, whose stop is the ideal one."""
    path = tmp_path / "tilt.yaml"
    path.write_text(
        "version: 1\nrobot: linear_hexa\nunits: {length: mm, angle: deg}\nmargin: 1.2\n"
        "start: [0, 0, 500, 0, 0, 0]\nsegments:\n  - linear: {to: [0, 0, 500, 0, 60, 0], angular_speed: 30}\n"
        "  - dwell: 0.2\n"
    )
    physics = simulate_file(str(path), ValidationOptions(backend="mujoco"))
    ideal = simulate_file(str(path), ValidationOptions(backend="kinematic"))
    assert "tracking" not in [f.cause for f in physics.findings]
    kinematic_stop = physics.physics["stop"]["kinematic"]  # type: ignore[index]
    stop_event = next(e for e in ideal.events if e.state == "stop")
    ideal_low = float(np.nanmin(ideal.log["index"][ideal.log["t"] >= stop_event.t_s]))  # type: ignore[index]
    assert kinematic_stop["index_min"] == pytest.approx(ideal_low, abs=2e-5)
