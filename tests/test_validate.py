"""``hexa-check validate``: verdicts, findings against independent references, JSON, the gate.

References: the literal 6x6 index (``hexa_check.index.literal``) at the sampled poses; the
closed-form time-optimal 1-DOF stop (written out below) for the braking distance on the z axis.
"""

from __future__ import annotations

import json
import math
import shutil
from pathlib import Path

import numpy as np
import pytest

from hexa_check.cli.main import run
from hexa_check.exit_codes import ExitCode
from hexa_check.gate import exit_code
from hexa_check.index.literal import literal_index
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.loader import load_robot
from hexa_check.validation import validate_file

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "trajectories"
STOP_M = 0.029
HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
FIRST_SEGMENT_LINE = 6  #: HEAD (3 lines), start, "segments:", then the first item

CLEAR = (
    "[0, 0, 400, 0, 0, 0]",
    ["linear: {to: [0, 0, 500, 0, 0, 0], speed: 150}", "dwell: 0.1", "linear: {to: [0, 0, 400, 0, 0, 0], speed: 250}"],
)
TILT = (
    "[0, 0, 440, 0, 0, 0]",
    [
        "linear: {to: [0, 0, 430, 20, 20, 0], speed: 50, angular_speed: 30}",
        "linear: {to: [0, 0, 440, 0, 0, 0], speed: 50, angular_speed: 30}",
    ],
)


def write(folder: Path, name: str, start: str, segments: list[str], extra: str = "") -> Path:
    """A trajectory file (mm, deg); segment k sits on line FIRST_SEGMENT_LINE + k."""
    path = folder / f"{name}.yaml"
    text = HEAD + extra + f"start: {start}\nsegments:\n" + "".join(f"  - {s}\n" for s in segments)
    path.write_text(text, encoding="utf-8")
    return path


def _validate_json(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, dict]:  # type: ignore[type-arg]
    code = run(["validate", *args, "--format", "json"])
    captured = capsys.readouterr()
    return code, json.loads(captured.out)


@pytest.fixture(scope="module")
def hexa_robot():  # type: ignore[no-untyped-def]
    return load_robot("hexa")


# --- verdicts -----------------------------------------------------------------------------------


def test_clear_trajectory_exits_0(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, "clear", *CLEAR)
    assert run(["validate", str(path)]) == ExitCode.SAFE
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("SAFE")
    assert out.splitlines()[-1] == "1 trajectory: 1 safe, 0 unsafe (0 findings), 0 errors"
    result = validate_file(str(path))
    assert result.status == "safe" and result.findings == ()
    assert 0.059 < result.index_min < 0.060  # lowest at z = 400 mm, the home pose (I = 0.0592 m)


def test_index_finding_covers_every_literal_sample_below_threshold(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], hexa_robot
) -> None:  # type: ignore[no-untyped-def]
    path = write(tmp_path, "tilt", *TILT)
    assert run(["validate", str(path)]) == ExitCode.FINDINGS
    assert "UNSAFE" in capsys.readouterr().out
    result = validate_file(str(path))
    sampled = result.sampled
    literal = np.array([literal_index(hexa_robot, pose) for pose in sampled.poses])
    assert literal.shape == (result.samples,)
    below = np.flatnonzero(literal < STOP_M)
    assert below.size > 100
    assert [f.cause for f in result.findings] == ["index"]
    finding = result.findings[0]
    assert finding.start_s <= sampled.times[below[0]]
    assert finding.end_s >= sampled.times[below[-1]]
    assert finding.index_min == pytest.approx(float(literal.min()), abs=1e-10)
    assert finding.index_min_s == pytest.approx(float(sampled.times[np.argmin(literal)]), abs=1e-12)
    assert result.index_min == pytest.approx(float(literal.min()), abs=1e-10)
    # the tilt-in move holds the deepest point: the finding's line is that segment's
    assert finding.line == FIRST_SEGMENT_LINE
    assert finding.lines == (FIRST_SEGMENT_LINE, FIRST_SEGMENT_LINE + 1)


def test_fast_approach_is_a_braking_finding_and_slow_is_safe(tmp_path: Path) -> None:
    fast = SHIPPED / "braking_fast_approach.yaml"
    result = validate_file(str(fast))
    assert result.status == "unsafe"
    assert {f.cause for f in result.findings} == {"braking"}
    assert result.index_min >= STOP_M
    for finding in result.findings:
        assert finding.index_min >= STOP_M
        assert finding.stop_index_min < STOP_M
        assert finding.line == 12  # the 300 mm/s approach
        assert "path stays above 0.029 m, but a stop from" in finding.message
    assert run(["validate", str(fast)]) == ExitCode.FINDINGS
    slow = tmp_path / "braking_slow_approach.yaml"
    slow.write_text(fast.read_text(encoding="utf-8").replace("speed: 300", "speed: 100"), encoding="utf-8")
    assert "speed: 300" not in slow.read_text(encoding="utf-8")
    # at 100 mm/s no stop reaches the threshold, but the stops pass 0.2-0.9 mm above it: proven
    # clear by the direction-aware window bound (it was `uncertified` with the joint-box bound alone)
    assert run(["validate", str(slow)]) == ExitCode.SAFE
    slow_result = validate_file(str(slow))
    assert slow_result.status == "safe" and slow_result.certified is True and not slow_result.findings
    assert 0 < slow_result.certified_margin_m < 0.9e-3  # measured: 0.08 mm


# --- fast vs slow through the same region: the closed-form stop on the z axis --------------------


def stop_displacement_1d(v0: float, a0: float, a_max: float, j_max: float) -> float:
    """Displacement [rad] of the time-optimal jerk-limited stop to rest from (v0, a0), |a0| <= a_max.

    Phases: jerk -j_max to the peak deceleration a_p, hold a_p (a_p = -a_max only if the peak
    would exceed it), jerk +j_max back to 0; written in the frame where the end motion is positive.
    """
    sign = 1.0 if v0 + a0 * abs(a0) / (2 * j_max) >= 0 else -1.0
    v, a = sign * v0, sign * a0
    # velocity bookkeeping: v + (a^2 - a_p^2) / (2 j) + a_p t_hold - a_p^2 / (2 j) = 0
    peak = math.sqrt(max(j_max * v + 0.5 * a * a, 0.0))
    hold = 0.0
    if peak > a_max:
        peak = a_max
        hold = (v + 0.5 * a * a / j_max - a_max**2 / j_max) / a_max
    x = 0.0
    for duration, jerk in (((a + peak) / j_max, -j_max), (hold, 0.0), (peak / j_max, j_max)):
        x += v * duration + a * duration**2 / 2 + jerk * duration**3 / 6
        v, a = v + a * duration + jerk * duration**2 / 2, a + jerk * duration
    assert abs(v) < 1e-9 and abs(a) < 1e-6, (v, a)
    return sign * x


def _z_at_threshold(robot) -> float:  # type: ignore[no-untyped-def]
    """z [m] on the z axis (x = y = 0, level) where the literal index equals 0.029 m (bisection)."""
    lo, hi = 0.18, 0.25
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if literal_index(robot, [0, 0, mid, 0, 0, 0]) < STOP_M else (lo, mid)
    return 0.5 * (lo + hi)


def _dz_dq(robot, z: float) -> float:  # type: ignore[no-untyped-def]
    """dz/dq [m/rad] of the pure-z inverse kinematics (central difference, leg 1)."""
    h = 1e-6
    poses = np.array([[0, 0, z - h, 0, 0, 0], [0, 0, z + h, 0, 0, 0]], dtype=float)
    q = solve_legs(robot, poses).joints[:, 0]
    return 2 * h / (q[1] - q[0])


@pytest.fixture(scope="module")
def vertical_runs(tmp_path_factory: pytest.TempPathFactory) -> dict[int, object]:
    """speed [mm/s] -> result of a pure vertical move z = 400 -> 150 mm (towards the base)."""
    folder = tmp_path_factory.mktemp("vertical")
    runs = {}
    for speed in (100, 400):
        segments = [f"linear: {{to: [0, 0, 150, 0, 0, 0], speed: {speed}}}"]
        path = write(folder, f"up_{speed}", "[0, 0, 400, 0, 0, 0]", segments)
        runs[speed] = validate_file(str(path))
    return runs


def test_fast_segment_starts_higher_than_slow(vertical_runs) -> None:  # type: ignore[no-untyped-def]
    fast, slow = vertical_runs[400].findings, vertical_runs[100].findings
    assert [f.cause for f in fast] == [f.cause for f in slow] == ["index"]
    assert fast[0].start_pose[2] > slow[0].start_pose[2] + 0.004
    assert fast[0].start_s < slow[0].start_s
    np.testing.assert_allclose(fast[0].start_pose[[0, 1, 3, 4, 5]], 0.0, atol=1e-12)


@pytest.mark.parametrize("speed", [100, 400])
def test_segment_start_lies_one_stop_above_the_threshold(vertical_runs, hexa_robot, speed: int) -> None:  # type: ignore[no-untyped-def]
    result = vertical_runs[speed]
    finding = result.findings[0]
    sampled = result.sampled
    # the first trip whose stop truly reaches the threshold; the finding begins at or before it, at
    # the first trip not proven clear between its cycles (the certified latest safe trip)
    from hexa_check.braking.check import STOP_INDEX

    k = int(np.flatnonzero(result.braking.reason == STOP_INDEX)[0]) - 1  # the latest trip that stays clear
    assert finding.start_sample - 1 <= k
    assert finding.latest_safe_trip_s == pytest.approx(float(sampled.times[finding.start_sample - 1]), abs=1e-12)
    b = k + result.policy.reaction_samples  # the stop begins one reaction time after the trip
    assert result.policy.reaction_samples == 1  # default: one controller period
    qd, qdd = sampled.joint_velocity[b], sampled.joint_acceleration[b]
    np.testing.assert_allclose(qd, qd[0], rtol=1e-6)  # on the z axis all joints move alike
    np.testing.assert_allclose(qdd, qdd[0], rtol=1e-4, atol=1e-6)
    lim = hexa_robot.braking_limits
    dq = stop_displacement_1d(float(qd[0]), float(qdd[0]), float(lim.acceleration[0]), float(lim.jerk[0]))
    reaction_m = abs(sampled.poses[b, 2] - sampled.poses[k, 2])  # the programme runs on meanwhile
    closed_form_m = reaction_m + abs(dq * _dz_dq(hexa_robot, float(sampled.poses[b, 2])))
    assert result.braking.distance_m[k] == pytest.approx(closed_form_m, rel=0.05)
    # the stop stays on the z axis and ends (just) above the z where I = 0.029 m
    end = result.braking.end_poses[k]
    np.testing.assert_allclose(end[[0, 1, 3, 4, 5]], 0.0, atol=1e-9)
    z_threshold = _z_at_threshold(hexa_robot)
    step_m = abs(sampled.poses[k, 2] - sampled.poses[k + 1, 2])  # one controller cycle of travel
    assert end[2] >= z_threshold - 1e-9
    assert sampled.poses[k + 1, 2] - z_threshold == pytest.approx(closed_form_m, rel=0.05, abs=step_m)


# --- other causes ------------------------------------------------------------------------------


def test_limits_finding_reports_the_step_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    segments = ["dwell: 0.05", "linear: {to: [0, 0, 500, 0, 0, 0], speed: 5000}"]
    path = write(tmp_path, "too_fast", "[0, 0, 400, 0, 0, 0]", segments)
    assert run(["validate", str(path)]) == ExitCode.FINDINGS
    assert f"too_fast.yaml:{FIRST_SEGMENT_LINE + 1}: limits" in capsys.readouterr().out
    result = validate_file(str(path))
    assert [(f.cause, f.line) for f in result.findings] == [("limits", FIRST_SEGMENT_LINE + 1)]
    assert "limit 180 deg/s" in result.findings[0].message
    assert result.findings[0].start_s == pytest.approx(0.05, abs=1e-3)


@pytest.mark.parametrize("speed", [200, 400])
def test_unreachable_pose_in_a_programme(tmp_path: Path, capsys: pytest.CaptureFixture[str], speed: int) -> None:
    """At 400 mm/s the last reachable sample has qd = 37 rad/s, qdd = 48000 rad/s^2 (IK near a leg
    singularity); its Ruckig stop must not turn the programme into an internal error. On the way
    up leg 1's universal joint leaves its 70 deg cone (z = 652 mm) before the legs stop closing
    (z = 700 mm): the finding is named after what fails first (issue 10, finding 4)."""
    segments = [f"linear: {{to: [0, 0, 900, 0, 0, 0], speed: {speed}}}"]
    path = write(tmp_path, "too_deep", "[0, 0, 400, 0, 0, 0]", segments)
    code = run(["validate", str(path), "--format", "json"])
    captured = capsys.readouterr()
    assert "internal error" not in captured.err
    assert code == ExitCode.FINDINGS
    (trajectory,) = json.loads(captured.out)["trajectories"]
    assert [(s["cause"], s["line"]) for s in trajectory["segments"]] == [("joint_limit", FIRST_SEGMENT_LINE)]
    segment = trajectory["segments"][0]
    assert segment["end_s"] == pytest.approx(trajectory["duration_s"], abs=1e-9)
    assert 0.6 < segment["start_pose"][2] < 0.9
    assert "a joint leaves its limits (leg 1): universal joint 70." in segment["message"]
    assert "deg from its cone axis (70 deg cone, " in segment["message"]
    assert "the pose cannot be reached by every leg" in segment["message"]


def test_joint_limit_pose(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    # found with inspect: x = 350 mm at z = 400 mm is reachable, I > 0.029 m, legs 5 and 6 beyond 100 deg
    code = run(["inspect", "--pose", "350", "0", "400", "0", "0", "0", "--units", "mm,deg", "--json"])
    pose = json.loads(capsys.readouterr().out)
    assert code == ExitCode.FINDINGS
    assert (pose["reachable"], pose["within_limits"]) == (True, False)
    assert pose["index"] > STOP_M
    path = write(tmp_path, "far_out", "[0, 0, 400, 0, 0, 0]", ["linear: {to: [350, 0, 400, 0, 0, 0], speed: 200}"])
    assert run(["validate", str(path)]) == ExitCode.FINDINGS
    result = validate_file(str(path))
    assert [(f.cause, f.line) for f in result.findings] == [("joint_limit", FIRST_SEGMENT_LINE)]
    assert "a joint leaves its limits (leg 6)" in result.findings[0].message
    assert result.findings[0].end_s == pytest.approx(result.duration_s, abs=1e-12)


# --- JSON, several files, jobs, errors, -o ------------------------------------------------------

TRAJECTORY_KEYS = {"file", "status", "samples", "rate_hz", "duration_s", "index_min", "segments"}
SEGMENT_KEYS = {"start_s", "end_s", "start_pose", "cause", "index_min", "stop_index_min", "latest_safe_trip_s", "line"}


@pytest.fixture()
def programme_dir(tmp_path: Path) -> Path:
    """A folder with a safe, an index and a braking trajectory."""
    folder = tmp_path / "programmes"
    folder.mkdir()
    write(folder, "a_clear", *CLEAR)
    write(folder, "b_tilt", *TILT)
    shutil.copy(SHIPPED / "braking_fast_approach.yaml", folder / "c_braking.yaml")
    return folder


def test_json_keys_for_several_files_and_a_glob(
    tmp_path: Path, programme_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    single = write(tmp_path, "single", *CLEAR)
    code, report = _validate_json(capsys, str(single), str(programme_dir / "*.yaml"))
    assert code == ExitCode.FINDINGS
    assert report["format_version"] == 1
    files = [Path(t["file"]).name for t in report["trajectories"]]
    assert files == ["single.yaml", "a_clear.yaml", "b_tilt.yaml", "c_braking.yaml"]
    assert [t["status"] for t in report["trajectories"]] == ["safe", "safe", "unsafe", "unsafe"]
    for trajectory in report["trajectories"]:
        assert set(trajectory) >= TRAJECTORY_KEYS
        assert trajectory["rate_hz"] == 1000.0
        assert trajectory["samples"] == pytest.approx(trajectory["duration_s"] * 1000, abs=2)
        for segment in trajectory["segments"]:
            assert set(segment) >= SEGMENT_KEYS
            assert len(segment["start_pose"]) == 6
            assert segment["start_s"] <= segment["end_s"] <= trajectory["duration_s"]
    tilt, braking = report["trajectories"][2], report["trajectories"][3]
    assert [(s["cause"], s["line"]) for s in tilt["segments"]] == [("index", FIRST_SEGMENT_LINE)]
    assert [(s["cause"], s["line"]) for s in braking["segments"]] == [("braking", 12)]
    clear = report["trajectories"][1]
    assert braking["certified"] is False and clear["certified"] is True and clear["certified_margin_m"] > 0
    assert braking["segments"][0]["latest_safe_trip_s"] < braking["segments"][0]["start_s"]
    assert braking["segments"][0]["stop_index_min"] < STOP_M <= braking["segments"][0]["index_min"]


def test_jobs_2_gives_the_same_json_as_jobs_1(programme_dir: Path, capsys: pytest.CaptureFixture[str]) -> None:
    pattern = str(programme_dir / "*.yaml")
    code_1, serial = _validate_json(capsys, pattern, "--jobs", "1")
    code_2, parallel = _validate_json(capsys, pattern, "--jobs", "2")
    assert code_1 == code_2 == ExitCode.FINDINGS
    assert len(serial["trajectories"]) == 3
    assert parallel == serial


def test_bad_file_among_good_ones_exits_2_and_reports_all(
    tmp_path: Path, programme_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = write(tmp_path, "bad", "[0, 0, 400, 0, 0, 0]", ["linear: {to: [0, 0, 450, 0, 0, 0], sped: 100}"])
    good = [str(programme_dir / "a_clear.yaml"), str(programme_dir / "b_tilt.yaml")]
    code, report = _validate_json(capsys, good[0], str(bad), good[1])
    assert code == ExitCode.ERROR
    assert [t["status"] for t in report["trajectories"]] == ["safe", "error", "unsafe"]
    error = report["trajectories"][1]
    assert error["file"] == str(bad)
    assert error["line"] == FIRST_SEGMENT_LINE
    assert "sped" in error["error"]
    assert report["trajectories"][2]["segments"][0]["cause"] == "index"


def test_output_file_and_summary_on_stderr(
    tmp_path: Path, programme_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "reports" / "validate.json"
    out.parent.mkdir()
    code = run(["validate", str(programme_dir / "*.yaml"), "--format", "json", "-o", str(out)])
    captured = capsys.readouterr()
    assert code == ExitCode.FINDINGS
    assert captured.out == ""
    assert captured.err == "3 trajectories: 1 safe, 2 unsafe (2 findings), 0 errors\n"
    report = json.loads(out.read_text(encoding="utf-8"))
    assert [t["status"] for t in report["trajectories"]] == ["safe", "unsafe", "unsafe"]


@pytest.mark.parametrize(
    ("statuses", "expected"),
    [([], 2), (["safe"], 0), (["safe", "unsafe"], 1), (["unsafe", "error"], 2), (["error"], 2)],
)
def test_gate_table(statuses: list[str], expected: int) -> None:
    assert exit_code(statuses) == expected
    assert exit_code(iter(statuses)) == expected  # any iterable, consumed once


def test_rate_2000_doubles_the_sample_count(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    segments = ["linear: {to: [0, 0, 450, 0, 0, 0], duration: 0.5}", "dwell: 0.25"]
    path = write(tmp_path, "timed", "[0, 0, 400, 0, 0, 0]", segments)
    _, base = _validate_json(capsys, str(path))
    _, double = _validate_json(capsys, str(path), "--rate", "2000")
    n1, n2 = base["trajectories"][0]["samples"], double["trajectories"][0]["samples"]
    assert (n1, double["trajectories"][0]["rate_hz"]) == (751, 2000.0)
    assert abs(n2 - 2 * n1) <= 1
    assert double["trajectories"][0]["duration_s"] == pytest.approx(base["trajectories"][0]["duration_s"], abs=1e-12)
