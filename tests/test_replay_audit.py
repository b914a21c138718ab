"""replay audits a joint log under validate's policy, certified between rows under a stated assumption.

Each test fails on 0.1.0's replay (independent stops only, no reaction time, no certificate):
both declared stop models, the controller-rate floor, a dip between 100 Hz rows, the reaction
time, a velocity kink the per-row estimate misses; and the certificate is checked against dense
direct kinematics of smooth joint motions that obey the assumption.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.exit_codes import ExitCode
from hexa_check.options import ValidationOptions
from hexa_check.replay import replay_file
from hexa_check.robot.loader import load_robot
from hexa_check.validation import validate_file

ROOT = Path(__file__).resolve().parents[1]
HEXA = (ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml").read_text()


def _write_log(path: Path, times: np.ndarray, joints: np.ndarray) -> Path:
    rows = ["# units: rad", "t,q1,q2,q3,q4,q5,q6"]
    rows += [",".join(repr(float(v)) for v in (t, *q)) for t, q in zip(times, joints, strict=True)]
    path.write_text("\n".join(rows) + "\n")
    return path


def _robot_file(path: Path, **changes: str) -> Path:
    """The built-in hexa with some lines replaced: {old: new}."""
    text = HEXA
    for old, new in changes.items():
        assert old in text
        text = text.replace(old, new)
    path.write_text(text)
    return path


@pytest.fixture(scope="module")
def approach(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, object]:
    """The joint log of braking_fast_approach (1 kHz, as validate samples it) and its validation."""
    validated = validate_file(
        str(ROOT / "trajectories" / "braking_fast_approach.yaml"), ValidationOptions(escapes=False)
    )
    samples = validated.sampled
    assert samples is not None
    log = _write_log(tmp_path_factory.mktemp("approach") / "approach.csv", samples.times, samples.joints)
    return log, validated


def _json(capsys: pytest.CaptureFixture[str], argv: list[str]) -> tuple[int, dict]:  # type: ignore[type-arg]
    """Exit code and the first trajectory entry of a ``--format json`` run (checked against the schema)."""
    import jsonschema

    from hexa_check.report.report_schema import report_schema

    code = run(argv)
    report = json.loads(capsys.readouterr().out)
    assert [e.message for e in jsonschema.Draft202012Validator(report_schema()).iter_errors(report)] == []
    return code, report["trajectories"][0]


def test_replay_checks_every_declared_stop_model(approach, capsys, tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    log, _ = approach
    code, entry = _json(capsys, ["replay", str(log), "--format", "json"])
    assert code == ExitCode.FINDINGS
    assert entry["stop_model"] == "path+independent" and entry["stop_models"] == ["path", "independent"]
    assert entry["policy"]["stop_models"] == ["path", "independent"] and entry["policy"]["warnings"] == []
    assert entry["policy"]["reaction_samples"] == 1 and entry["certified"] is False
    assert entry["certificate_assumption"].startswith(
        "between logged rows each joint accelerates at most at the robot's motion limit (|qdd| <= 1800 deg/s^2)"
    )
    braking = [s for s in entry["segments"] if s["cause"] == "braking"]
    assert braking and "independent" in braking[0]["stop_models"]  # per finding, which model fails
    # the path model brakes along the log's own path: its stops are checked too (uncertified ones name it)
    assert any("path" in s["stop_models"] for s in entry["segments"])
    # --stop-model restricts, and the report says so
    code, entry = _json(capsys, ["replay", str(log), "--format", "json", "--stop-model", "independent"])
    assert entry["stop_models"] == ["independent"]
    assert entry["policy"]["warnings"] == [
        "--stop-model independent: only independent stops are checked, not the path stops the robot or the "
        "programme asks for"
    ]
    # a configuration adds a model (never removes one)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "hexa-check.toml").write_text('stop_model = "phase"\n')
    code, entry = _json(capsys, ["replay", str(log), "--format", "json"])
    assert entry["stop_models"] == ["path", "independent", "phase"]
    assert entry["policy"]["sources"]["stop_models"].endswith("hexa-check.toml:1")


def test_a_log_coarser_than_the_controller_is_refused(approach, capsys, tmp_path) -> None:  # type: ignore[no-untyped-def]
    _, validated = approach
    samples = validated.sampled
    coarse = _write_log(tmp_path / "coarse.csv", samples.times[::2], samples.joints[::2])  # 500 Hz
    assert run(["replay", str(coarse)]) == ExitCode.ERROR
    out = capsys.readouterr()
    assert (
        f"{coarse}:4: the log's rows are 2 ms apart (500 Hz), below the controller rate of robot builtin:hexa "
        "(1000 Hz): a stop can be tripped at every controller cycle and replay checks stops from logged rows only; "
        "expected a row every 1 ms or less" in out.out + out.err
    )
    # the same rows for a robot whose controller runs at 500 Hz: audited
    slow = _robot_file(tmp_path / "slow.yaml", **{"controller: {rate_hz: 1000,": "controller: {rate_hz: 500,"})
    result = replay_file(str(coarse), ValidationOptions(robot=str(slow)))
    assert result.status == "unsafe" and result.rate_hz == pytest.approx(500)


def test_cycles_missing_from_a_log_are_a_finding(tmp_path) -> None:  # type: ignore[no-untyped-def]
    validated = validate_file(str(ROOT / "trajectories" / "pick_place_safe.yaml"), ValidationOptions(escapes=False))
    samples = validated.sampled
    keep = np.ones(samples.times.size, dtype=bool)
    keep[1000:1003] = False  # three controller cycles not logged
    log = _write_log(tmp_path / "gap.csv", samples.times[keep], samples.joints[keep])
    result = replay_file(str(log))
    assert result.status == "unsafe" and result.certified is False
    (gap,) = result.findings
    assert gap.cause == "uncertified" and gap.lines == (1002, 1003)  # rows 999 and 1003 (two header lines)
    assert gap.start_s == pytest.approx(0.999) and gap.end_s == pytest.approx(1.003)
    assert "are 4 ms apart, 4 controller periods of 1 ms" in gap.message


def _turn_log(tmp_path: Path, rate_hz: float, qdd: float) -> tuple[Path, np.ndarray, float]:
    """A joint motion that turns back (at rest) at a pose of low I half-way between two rows:
    q(t) = q_b - (q_b - q_a) (1 - cos(w (t - t_m))) / 2, |qdd| <= qdd [rad/s^2]. Returns the log,
    its joint function's turn time t_m [s] and rows."""
    from hexa_check.kinematics.inverse import leg_limits

    robot = load_robot("hexa")
    pa = np.array([0, 0, 0.43, np.radians(-5), np.radians(26), 0])
    pb = np.array([0, 0, 0.43, np.radians(-5), np.radians(28), 0])
    qa, qb = leg_limits(robot, pa[None]).joints[0], leg_limits(robot, pb[None]).joints[0]
    w = np.sqrt(2 * qdd / np.abs(qb - qa).max())
    half = np.pi / w
    t_m = np.ceil(half * rate_hz) / rate_hz + 0.5 / rate_hz

    def q(t: np.ndarray) -> np.ndarray:
        u = np.clip(t - t_m, -half, half)
        return np.asarray(qb - (qb - qa)[None] * (1 - np.cos(w * u))[:, None] / 2)

    rows = np.arange(0, round(2 * t_m * rate_hz) + 1) / rate_hz
    log = _write_log(tmp_path / "turn.csv", rows, q(rows))
    return log, q(np.linspace(0, 2 * t_m, 20001)), float(t_m)


def test_a_dip_between_coarse_rows_is_caught(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A robot whose controller runs at 100 Hz; the motion's I is lowest 5 ms from either row."""
    from hexa_check.index.measure import index_with_status
    from hexa_check.kinematics.direct import direct_kinematics

    robot = load_robot("hexa")
    log, dense_joints, t_m = _turn_log(tmp_path, 100.0, 0.2)
    dense = direct_kinematics(robot, dense_joints, guess=np.array([0, 0, 0.43, -0.087, 0.454, 0]))
    dense_index, _ = index_with_status(robot, dense.poses)
    from hexa_check.joint_log import read_joint_log

    rows = read_joint_log(log)
    rows_index, _ = index_with_status(robot, direct_kinematics(robot, rows.joints, guess=dense.poses[0]).poses)
    rows_min = float(rows_index.min())
    assert dense_index.min() < rows_min - 5e-7  # the dip lies between two rows
    threshold = dense_index.min() + 0.3 * (rows_min - dense_index.min())  # below every row, above the dip
    coarse = _robot_file(
        tmp_path / "coarse.yaml",
        **{
            "controller: {rate_hz: 1000,": "controller: {rate_hz: 100,",
            "stop_threshold: 0.029": f"stop_threshold: {threshold:.12f}",
            "release_threshold: 0.031": f"release_threshold: {threshold + 0.002:.12f}",
        },
    )
    # the per-axis stops alone: every row and every stop clear, the path between two rows not proven
    result = replay_file(str(log), ValidationOptions(robot=str(coarse), stop_model="independent"))
    assert result.status == "unsafe" and result.certified is False
    (finding,) = result.findings
    assert finding.cause == "uncertified" and finding.start_s <= t_m <= finding.end_s
    assert "between samples I is proven only above" in finding.message or (
        "between samples no lower bound of I could be proven" in finding.message
    )
    # every declared model: still not safe there
    result = replay_file(str(log), ValidationOptions(robot=str(coarse)))
    assert result.status == "unsafe"
    assert any(f.cause == "uncertified" and f.start_s <= t_m <= f.end_s for f in result.findings)


def test_reaction_time_moves_the_latest_safe_trip(approach, tmp_path) -> None:  # type: ignore[no-untyped-def]
    log, validated = approach
    slow = _robot_file(tmp_path / "slow.yaml", **{"reaction_time_s: 0.001": "reaction_time_s: 0.02"})
    quick = replay_file(str(log), ValidationOptions(stop_model="independent"))
    late = replay_file(str(log), ValidationOptions(robot=str(slow), stop_model="independent"))
    assert quick.policy is not None and late.policy is not None
    assert (quick.policy.reaction_samples, late.policy.reaction_samples) == (1, 20)
    first = next(f for f in quick.findings if f.cause == "braking")
    later = next(f for f in late.findings if f.cause == "braking")
    assert first.latest_safe_trip_s is not None and later.latest_safe_trip_s is not None
    # the stop begins 20 cycles after the trip instead of 1: the trip must come 19 cycles sooner
    assert first.latest_safe_trip_s - later.latest_safe_trip_s == pytest.approx(0.019, abs=1e-9)
    # and validate says the same of the programme (one policy)
    assert first.latest_safe_trip_s == pytest.approx(validated.findings[0].latest_safe_trip_s, abs=1e-9)


def test_a_velocity_kink_breaks_the_assumption(tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    """At rest, then at once 1.5 A h: the second difference is 1.5 A, the per-row estimate
    (central differences of central differences) only 0.75 A."""
    robot = load_robot("hexa")
    accel = float(robot.motion_limits.acceleration[2])
    times = np.arange(400) / 1000.0
    from hexa_check.kinematics.inverse import leg_limits

    joints = np.tile(leg_limits(robot, robot.home_pose[None]).joints[0], (times.size, 1))
    joints[200:, 2] += 1.5 * accel * 1e-3 * (times[200:] - times[199])  # from row 199 on: 1.5 A h
    log = _write_log(tmp_path / "kink.csv", times, joints)
    code, entry = _json(capsys, ["replay", str(log), "--format", "json"])
    assert code == ExitCode.FINDINGS and entry["certified"] is False
    # (the path stop cannot follow the corner either: a ``braking`` finding of the path model)
    # (and the log ends in motion: its last stops are ``uncertified``)
    assert {s["cause"] for s in entry["segments"]} <= {"limits", "braking", "torque", "uncertified"}
    assert all(s["start_s"] > 0.39 for s in entry["segments"] if s["cause"] == "uncertified")
    kink = next(s for s in entry["segments"] if s["cause"] == "limits")
    assert kink["cause"] == "limits" and kink["lines"] == [201, 203]  # rows 198..200 (row 0 at line 3)
    assert kink["message"].startswith(
        "rows at lines 201-203 imply leg 3 accelerates at 2700 deg/s^2 or more between t = 0.198 and 0.200 s "
        "(second difference; limit 1800 deg/s^2): the log breaks the assumption"
    )
    # a jump in velocity the per-row rates see as well: a ``limits`` finding (and its torque), not certified
    joints[200:, 2] += 10 * accel * 1e-3 * (times[200:] - times[199])
    code, entry = _json(capsys, ["replay", str(_write_log(tmp_path / "jump.csv", times, joints)), "--format", "json"])
    assert code == ExitCode.FINDINGS and entry["certified"] is False
    assert entry["segments"][0]["cause"] == "limits"


def _dense_check(robot, times: np.ndarray, joint_fn, per_period: int, guess: np.ndarray) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Replay-certificate bounds of the log ``joint_fn(times)`` against dense direct kinematics:
    the worst (bound - dense minimum) per period of I [m], cone and joint margins [rad], the share
    of proven periods and the median slack of I [m]."""
    from hexa_check.index.measure import index_with_status
    from hexa_check.joint_log import JointLog
    from hexa_check.kinematics.direct import direct_kinematics
    from hexa_check.kinematics.inverse import leg_limits
    from hexa_check.log_certificate import certify_log
    from hexa_check.replay import samples_from_log

    log = JointLog("dense.csv", times, joint_fn(times), np.arange(times.size) + 3)
    samples, failed = samples_from_log(robot, log, guess)
    assert not failed.any()
    certificate = certify_log(samples, robot.stop_threshold_m)
    fine = np.linspace(times[0], times[-1], (times.size - 1) * per_period + 1)
    dense = direct_kinematics(robot, joint_fn(fine), guess=samples.poses[0])
    index, _ = index_with_status(robot, dense.poses)
    limits = leg_limits(robot, dense.poses)
    cone = np.minimum(
        robot.universal_cone_half_angle - limits.universal_angle,
        robot.spherical_cone_half_angle - limits.spherical_angle,
    ).min(axis=1)
    joint = limits.joint_margin.min(axis=1)
    periods = np.arange(times.size - 1)
    window = periods[:, None] * per_period + np.arange(per_period + 1)[None, :]
    over = {
        "index": float(np.max(certificate.index_bound - index[window].min(axis=1))),
        "cone": float(np.max(certificate.cone_bound - cone[window].min(axis=1))),
        "joint": float(np.max(certificate.joint_bound - joint[window].min(axis=1))),
    }
    proven = np.isfinite(certificate.index_bound)
    over["proven"] = float(proven.mean())
    over["slack"] = float(np.median(index[window].min(axis=1)[proven] - certificate.index_bound[proven]))
    return over


@pytest.mark.parametrize("rate_hz", [1000.0, 250.0])
def test_the_certificate_holds_against_dense_sampling(rate_hz: float) -> None:
    """Smooth joint motions at 95 % of the acceleration limit (every joint a sine, random phases
    and frequencies), sampled 40 times per row period: no proven bound exceeds the dense minimum."""
    robot = load_robot("hexa")
    accel = robot.motion_limits.acceleration
    rng = np.random.default_rng(12)
    from hexa_check.kinematics.inverse import leg_limits

    for trial in range(3):
        centre = np.array([0.0, 0.0, 0.42, *np.radians(rng.uniform(-12, 12, 3))])
        q0 = leg_limits(robot, centre[None]).joints[0]
        omega = rng.uniform(30.0, 60.0, 6)  # [rad/s]
        amplitude = 0.95 * accel / omega**2  # |qdd| = 0.95 A
        phase = rng.uniform(0, 2 * np.pi, 6)

        def joint_fn(t: np.ndarray, q0=q0, amplitude=amplitude, omega=omega, phase=phase) -> np.ndarray:  # type: ignore[no-untyped-def]
            return np.asarray(q0 + amplitude * (np.sin(omega * t[:, None] + phase) - np.sin(phase)))

        times = np.arange(int(0.6 * rate_hz) + 1) / rate_hz
        over = _dense_check(robot, times, joint_fn, 40, centre)
        assert over["index"] <= 1e-12 and over["cone"] <= 1e-12 and over["joint"] <= 1e-12, (trial, over)
        # informative (measured: at 1 kHz every period proven, median slack 1.1-1.7 mm; at 250 Hz
        # 79-100 % proven, 5.9-9.3 mm): the proven I within this of the dense minimum (median)
        if rate_hz == 1000.0:
            assert over["proven"] == 1.0 and over["slack"] < 2.5e-3, (trial, over)
        else:
            assert over["proven"] >= 0.75 and over["slack"] < 12e-3, (trial, over)


@pytest.mark.parametrize("rate_hz", [100.0, 1000.0])
def test_rows_at_rest_do_not_hide_an_oscillation(rate_hz: float) -> None:
    """Every row at the same pose, but between rows each joint swings by A h^2 / pi^2 (a sine of
    period 2 h at the acceleration limit) in the direction that lowers I fastest: the dense I dips
    between every two rows (measured: 0.40-0.46 mm at 100 Hz, 4.0-4.5 um at 1 kHz off home), and
    every proven bound lies below the dip. A certificate that took the rows' own I (no chord
    deviation A h^2 / 8, no remainder A h / 2) would not."""
    from hexa_check.index.measure import index_with_status
    from hexa_check.joint_log import JointLog
    from hexa_check.kinematics.direct import direct_kinematics
    from hexa_check.kinematics.inverse import leg_limits
    from hexa_check.log_certificate import certify_log
    from hexa_check.replay import samples_from_log

    robot = load_robot("hexa")
    accel = robot.motion_limits.acceleration
    h = 1.0 / rate_hz
    for pose in ([0, 0, 0.42, 0, 0, 0], [0, 0, 0.42, 0.2, 0.15, 0.1], [0, 0, 0.43, -0.087, 0.42, 0]):
        pose = np.array(pose, dtype=float)
        q0 = leg_limits(robot, pose[None]).joints[0]
        steps = q0 + 1e-6 * np.vstack([np.eye(6), -np.eye(6)])  # dI/dq by central differences
        ends, _ = index_with_status(robot, direct_kinematics(robot, steps, guess=pose).poses)
        swing = -np.sign(ends[:6] - ends[6:]) * accel * h * h / np.pi**2  # |qdd| = A at the swing's peak

        def joint_fn(t: np.ndarray, q0=q0, swing=swing) -> np.ndarray:  # type: ignore[no-untyped-def]
            return np.asarray(q0 + swing * np.sin(np.pi * t[:, None] / h))

        times = np.arange(21) * h
        samples, failed = samples_from_log(robot, JointLog("rest.csv", times, joint_fn(times), np.arange(21) + 3), pose)
        assert not failed.any()
        certificate = certify_log(samples, robot.stop_threshold_m)
        fine = np.linspace(0.0, times[-1], 20 * 40 + 1)
        dense, _ = index_with_status(robot, direct_kinematics(robot, joint_fn(fine), guess=pose).poses)
        lowest = dense[np.arange(20)[:, None] * 40 + np.arange(41)[None, :]].min(axis=1)
        dip = samples.index[0] - lowest.min()
        assert dip > (2e-5 if rate_hz == 100.0 else 2e-7)  # the swing is real (home: 27 um, 0.27 um)
        assert (certificate.index_bound <= lowest).all(), (pose, certificate.index_bound - lowest)
        assert np.isfinite(certificate.index_bound).all()


def test_a_log_that_ends_in_motion_does_not_pass_its_last_stops(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """A log cut at 1.5 s of pick_place_safe (the joints at 17 deg/s): the stops tripped in its last
    rows run past its end (the path stop would take the end as a rest point, as a programme's)."""
    validated = validate_file(str(ROOT / "trajectories" / "pick_place_safe.yaml"), ValidationOptions(escapes=False))
    samples = validated.sampled
    whole = replay_file(str(_write_log(tmp_path / "whole.csv", samples.times, samples.joints)))
    assert whole.status == "safe" and whole.certified is True  # it ends at rest
    cut = replay_file(str(_write_log(tmp_path / "cut.csv", samples.times[:1500], samples.joints[:1500])))
    assert cut.status == "unsafe" and cut.certified is False
    (end,) = cut.findings
    assert end.cause == "uncertified" and end.end_s == pytest.approx(1.499) and end.lines[1] == 1502
    assert 1.48 < end.start_s < 1.498  # the path stops from there reach the end (about 11 ms of path)
    assert end.message.startswith("the log ends in motion (leg 5 at 17 deg/s at line 1502): the stops tripped")
    # per-axis stops only: just the reaction time's rows
    alone = replay_file(str(tmp_path / "cut.csv"), ValidationOptions(stop_model="independent"))
    (end,) = alone.findings
    assert end.start_s == pytest.approx(1.498)


def test_a_broken_assumption_is_named_with_the_difference_that_breaks_it(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """A log moving at 10 deg/s from its first row, replayed in MuJoCo (whose robot starts at rest):
    the row that breaks the certificate's assumption is a per-row ``limits`` finding, and the
    finding for its neighbours named their own small second difference, "564 deg/s^2 ... (limit
    1800 deg/s^2)" (an audit's case). Every figure such a finding names is beyond the limit."""
    pytest.importorskip("mujoco")
    times = np.arange(201) * 1e-3
    start = np.radians([41.74, 42.22, 42.52, 41.88, 42.75, 42.95])
    joints = start + np.radians(10.0) * times[:, None]
    log = _write_log(tmp_path / "moving.csv", times, joints)
    report = tmp_path / "r.json"
    run(["replay", str(log), "--backend", "mujoco", "--format", "json", "-o", str(report)])
    import json
    import re

    segments = json.loads(report.read_text())["trajectories"][0]["segments"]
    named = [re.search(r"accelerates at (\d+) deg/s\^2 or more.*limit (\d+) deg/s\^2", s["message"]) for s in segments]
    figures = [(float(m.group(1)), float(m.group(2))) for m in named if m]
    assert figures, [s["message"] for s in segments]
    assert all(value > limit for value, limit in figures), figures


def test_a_limits_finding_of_a_log_is_at_the_row_of_its_worst_rate(tmp_path: Path) -> None:
    """A log whose joints speed up smoothly to 1.05x their velocity limit at t = 0.3 s (the
    platform moves up): the run of rows over the limit begins about 0.1 s earlier, and the finding
    named that first row (an audit's case, 45-300 lines before the fault). Reference: the row of
    the largest central difference."""
    times = np.arange(601) * 1e-3
    limit = load_robot("hexa").motion_limits.velocity[0]
    speed = 1.05 * limit * np.exp(-(((times - 0.3) / 0.1) ** 2))  # [rad/s]
    q = np.radians(25.0) + np.concatenate([[0.0], np.cumsum((speed[1:] + speed[:-1]) / 2 * 1e-3)])
    log = _write_log(tmp_path / "fast.csv", times, np.column_stack([q] * 6))
    result = replay_file(str(log), ValidationOptions(escapes=False))
    (finding,) = result.findings
    assert finding.cause == "limits" and "velocity (limit 180 deg/s) at t = 0.300 s" in finding.message
    worst = int(np.argmax(np.abs(np.gradient(q, times))))
    assert finding.line == worst + 3  # two lines before the rows: the units comment and the header
    assert finding.start_s < times[worst] - 0.05  # the run begins well before its worst row
