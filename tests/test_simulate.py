"""The sim backend: supervised replay (run, stop, escape, hold) and joint-log replay."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hexa_check.backends.base import Backend
from hexa_check.backends.sim import SimBackend
from hexa_check.cli.main import run
from hexa_check.replay import replay_file
from hexa_check.simulation import simulate_file
from hexa_check.supervisor import STATES
from hexa_check.validation import ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
FIG3 = str(ROOT / "trajectories" / "fig3_escape.yaml")
SAFE = str(ROOT / "trajectories" / "pick_place_safe.yaml")


@pytest.fixture(scope="module")
def fig3():  # type: ignore[no-untyped-def]
    return simulate_file(FIG3), validate_file(FIG3, ValidationOptions(escapes=False))


def test_trip_at_the_first_sample_below_the_stop_threshold(fig3) -> None:  # type: ignore[no-untyped-def]
    sim, validated = fig3
    samples = validated.sampled
    first_below = int(np.flatnonzero(~(samples.index >= 0.029))[0])
    stop = next(e for e in sim.events if e.state == "stop")
    assert stop.t_s == pytest.approx(samples.times[first_below], abs=1e-12)
    assert stop.index < 0.029 <= samples.index[first_below - 1]
    assert [e.state for e in sim.events] == ["run", "stop", "escape", "hold"]
    assert sim.status == "unsafe"


def test_at_rest_after_the_stop_and_escape_to_release(fig3) -> None:  # type: ignore[no-untyped-def]
    sim, _ = fig3
    log = sim.log
    states = log["state"]
    stop_rows = np.flatnonzero(states == STATES.index("stop"))
    joints = log["joints"]
    last_speed = np.abs(joints[stop_rows[-1]] - joints[stop_rows[-2]]).max() / 1e-3
    first_speed = np.abs(joints[stop_rows[0]] - joints[stop_rows[0] - 1]).max() / 1e-3
    assert last_speed < 1e-3 * first_speed  # the stop ends at rest
    hold = sim.events[-1]
    assert hold.state == "hold" and hold.index >= 0.031
    assert log["t"][-1] == pytest.approx(hold.t_s, abs=1e-9)
    # the rest of the programme is not executed
    assert log["t"][-1] < validate_file(FIG3, ValidationOptions(escapes=False)).duration_s + 5.0


def test_escape_keeps_locked_axes(tmp_path) -> None:  # type: ignore[no-untyped-def]
    sim = simulate_file(FIG3, ValidationOptions(locks=("z", "yaw")))
    log = sim.log
    escaping = np.flatnonzero(log["state"] == STATES.index("escape"))
    start = escaping[0] - 1  # the standstill pose
    for axis in (2, 5):
        assert np.abs(log["pose"][escaping, axis] - log["pose"][start, axis]).max() <= 1e-9
    assert sim.events[-1].index >= 0.031


def test_safe_programme_replays_to_its_end_without_stop() -> None:
    sim = simulate_file(SAFE)
    validated = validate_file(SAFE, ValidationOptions(escapes=False))
    assert sim.status == "safe"
    assert [e.state for e in sim.events] == ["run"]
    assert sim.log["t"][-1] == pytest.approx(validated.duration_s, abs=1e-9)
    assert np.nanmin(sim.log["index"]) == pytest.approx(validated.index_min, abs=1e-9)


def test_simulate_cli_json_events_and_logs(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    code = run(["simulate", FIG3, SAFE, "--format", "json", "--log-dir", str(tmp_path)])
    assert code == 1
    data = json.loads(capsys.readouterr().out)
    events = data["trajectories"][0]["events"]
    assert [e["state"] for e in events] == ["run", "stop", "escape", "hold"]
    assert all(len(e["pose"]) == 6 and isinstance(e["t_s"], float) for e in events)
    assert data["trajectories"][1]["status"] == "safe"
    csv = (tmp_path / "fig3_escape.sim.csv").read_text().splitlines()
    assert csv[0].startswith("t_s,state,index_m,x_m")
    npz = np.load(tmp_path / "fig3_escape.sim.npz")
    assert npz["pose"].shape == (len(csv) - 1, 6)


def _textbook_joints(robot, pose: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    """Joint angles [rad] (6,) at ``pose`` by the textbook atan2/acos formula (index/literal.py's IK)."""
    from hexa_check.kinematics.rotation import rpy_to_matrix

    g = robot.hexa
    R = rpy_to_matrix(pose[3:])
    q = np.empty(6)
    for i in range(6):
        d = pose[:3] + R @ g.platform_joints[i] - g.base_joints[i]
        e1, e2 = g.arm_zero[i], np.cross(g.drive_axes[i], g.arm_zero[i])
        a, rod = g.arm_lengths[i], g.rod_lengths[i]
        P, Q, K = 2 * a * d @ e1, 2 * a * d @ e2, d @ d + a * a - rod * rod
        q[i] = np.arctan2(Q, P) + g.elbow_branch * np.arccos(K / np.hypot(P, Q))
    return np.angle(np.exp(1j * q))  # wrapped to (-pi, pi]


def test_sim_backend_follows_the_programme_by_independent_figures() -> None:
    """A run on the sim backend against figures computed without it: at every 50th controller cycle
    the logged joints are the textbook IK of the programmed pose and the logged index the literal
    6x6 form (index/literal.py) at it (0.1.0 only checked that the identity backend returned its input)."""
    from hexa_check.index.literal import literal_index
    from hexa_check.robot.loader import load_robot

    backend: Backend = SimBackend(1e-3)  # the protocol: mypy checks the assignment
    backend.close()
    sim = simulate_file(SAFE)
    samples = validate_file(SAFE, ValidationOptions(escapes=False)).sampled
    robot = load_robot("hexa")
    log = sim.log
    assert log["t"].shape == samples.times.shape
    np.testing.assert_allclose(log["t"], samples.times, atol=1e-12)
    rows = np.arange(0, log["t"].size, 50)
    for k in rows:
        wrapped = np.angle(np.exp(1j * (log["joints"][k] - _textbook_joints(robot, samples.poses[k]))))
        assert np.abs(wrapped).max() < 1e-9, k
        np.testing.assert_allclose(log["pose"][k], samples.poses[k], atol=1e-9)
        assert log["index"][k] == pytest.approx(literal_index(robot, samples.poses[k]), rel=1e-9, abs=1e-12)


def _write_log(path: Path, times: np.ndarray, joints: np.ndarray, unit: str = "deg") -> None:
    scale = 180 / np.pi if unit == "deg" else 1.0
    rows = [f"# units: {unit}", "t,q1,q2,q3,q4,q5,q6"]
    rows += [",".join(repr(float(v)) for v in (t, *(q * scale))) for t, q in zip(times, joints, strict=False)]
    path.write_text("\n".join(rows) + "\n")


@pytest.mark.parametrize("name", ["fig3_escape", "braking_fast_approach", "singular_crossing", "pick_place_safe"])
def test_replaying_a_joint_log_reproduces_validate(tmp_path, name: str) -> None:  # type: ignore[no-untyped-def]
    # replay runs validate's check under the same policy (path + independent stops, reaction time)
    options = ValidationOptions(escapes=False)
    validated = validate_file(str(ROOT / "trajectories" / f"{name}.yaml"), options)
    samples = validated.sampled
    log = tmp_path / f"{name}.csv"
    _write_log(log, samples.times, samples.joints)
    replayed = replay_file(str(log))
    assert replayed.status == validated.status
    assert replayed.stop_models == validated.stop_models == ("path", "independent")
    # the log's certificate (joint motion between rows) is weaker than the programmed path's: its
    # segments may begin a little sooner and it may add ``uncertified`` ones, never drop a finding
    matched = [f for f in replayed.findings if f.cause != "uncertified"]
    assert [f.cause for f in matched] == [f.cause for f in validated.findings if f.cause != "uncertified"]
    for a, b in zip(matched, validated.findings, strict=False):
        assert b.start_s - 10e-3 <= a.start_s <= b.start_s + 2e-3 and b.end_s - 10e-3 <= a.end_s <= b.end_s + 30e-3
        assert a.line >= 3  # a line of the log file
    assert np.nanmax(np.abs(replayed.sampled.poses - samples.poses)) < 1e-9
    assert replayed.index_min == pytest.approx(validated.index_min, abs=1e-9)
    assert replayed.certified == validated.certified
    if validated.certified_margin_m is not None:  # proven a little less far (not more) than along the path
        assert replayed.certified_margin_m is not None
        assert validated.certified_margin_m - 1e-3 <= replayed.certified_margin_m <= validated.certified_margin_m + 1e-4


def test_replay_reports_a_branch_jump(tmp_path) -> None:  # type: ignore[no-untyped-def]
    validated = validate_file(SAFE, ValidationOptions(escapes=False))
    joints = validated.sampled.joints[:400].copy()
    joints[200:, 2] += 1.2  # a leg jumps by 69 deg between two cycles
    log = tmp_path / "jump.csv"
    _write_log(log, validated.sampled.times[:400], joints)
    replayed = replay_file(str(log))
    assert replayed.status == "unsafe"
    assert any(f.cause == "unreachable" and "direct kinematics" in f.message for f in replayed.findings)


def test_replay_cli(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    validated = validate_file(SAFE, ValidationOptions(escapes=False))
    log = tmp_path / "log.csv"
    _write_log(log, validated.sampled.times, validated.sampled.joints, unit="rad")
    assert run(["replay", str(log)]) == 0
    # a replay's SAFE is certified between the log's rows and says under which assumption
    out = capsys.readouterr().out
    assert "certified: yes, proven I >= " in out
    assert "certificate assumes: between logged rows each joint accelerates at most at the robot's motion limit" in out
    assert run(["replay", str(log), "--units", "deg"]) == 2  # the file says rad


def test_a_torque_finding_makes_a_simulated_run_unsafe(tmp_path: Path, capsys) -> None:  # type: ignore[no-untyped-def]
    """No trip, but the motors cannot deliver the torque: the run is unsafe (exit 1), as in replay."""
    weak = tmp_path / "weak.yaml"
    text = (ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()
    assert "  torque: 30\n" in text
    weak.write_text(text.replace("  torque: 30\n", "  torque: 1\n"))
    programme = tmp_path / "cycle.yaml"
    programme.write_text(Path(SAFE).read_text())
    assert run(["simulate", str(programme), "--robot", str(weak), "--format", "json"]) == 1
    report = json.loads(capsys.readouterr().out)["trajectories"][0]
    assert report["status"] == "unsafe"
    assert {s["cause"] for s in report["segments"]} == {"torque"}
    assert not any(e["state"] == "stop" for e in report["events"])  # the supervisor never tripped
    assert run(["simulate", str(programme), "--format", "json"]) == 0  # 30 N m motors: safe


def test_simulate_refuses_a_rate_below_the_robots_controller_rate(capsys) -> None:  # type: ignore[no-untyped-def]
    """The gate's policy (hexa_check.policy): as validate, simulate never runs below the robot's
    controller rate; the error is one line and exit code 2."""
    code = run(["simulate", FIG3, "--rate", "500"])
    captured = capsys.readouterr()
    assert code == 2
    text = captured.out + captured.err
    assert "--rate 500 is below the controller rate of robot builtin:hexa (1000 Hz)" in text
    assert "Traceback" not in text
    assert run(["simulate", FIG3, "--rate", "1000", "--format", "json"]) == 1  # the robot's own rate: runs


@pytest.mark.parametrize("reaction_s", [0.0, 0.001, 0.005])
def test_the_stop_begins_one_reaction_time_after_the_trip(reaction_s: float) -> None:
    """ISO 13855 (docs/domain.md): the supervisor sees I below the threshold at cycle k and the
    stop begins ceil(reaction / period) cycles later; the programme runs on meanwhile (logged as
    "run"), then the stop's first setpoint follows one period after it begins."""
    from dataclasses import replace

    from hexa_check.robot.loader import load_robot
    from hexa_check.simulation import simulate_trajectory
    from hexa_check.trajectory import load_trajectory

    robot = replace(load_robot("hexa"), reaction_time_s=reaction_s)
    sim = simulate_trajectory(robot, load_trajectory(FIG3))
    log = sim.log
    seen = next(e for e in sim.events if e.state == "stop")  # the cycle that saw I < 0.029 m
    cycles = round(reaction_s / 1e-3)
    running = log["t"][log["state"] == STATES.index("run")]
    assert running[-1] == pytest.approx(seen.t_s + cycles * 1e-3, abs=1e-12)
    first_stop = log["t"][log["state"] == STATES.index("stop")][0]
    assert first_stop == pytest.approx(seen.t_s + (cycles + 1) * 1e-3, abs=1e-12)
    assert ("after the" in seen.note) == (cycles > 0)


def test_the_supervisor_trips_at_a_configurations_raised_threshold(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """A config's stop threshold of 0.056 m: validate found the safe programme unsafe there,
    simulate still tripped at 0.029 m and called it safe (an audit's case)."""
    (tmp_path / "hexa-check.toml").write_text("stop_threshold = 0.056\nrelease_threshold = 0.058\n")
    monkeypatch.chdir(tmp_path)
    assert run(["simulate", SAFE, "--format", "json", "-o", str(tmp_path / "s.json")]) == 1
    capsys.readouterr()
    report = json.loads((tmp_path / "s.json").read_text())["trajectories"][0]
    samples = validate_file(SAFE, ValidationOptions(escapes=False)).sampled
    first_below = int(np.flatnonzero(~(samples.index >= 0.056))[0])
    stop = next(e for e in report["events"] if e["state"] == "stop")
    assert stop["t_s"] == pytest.approx(samples.times[first_below], abs=1e-12)
