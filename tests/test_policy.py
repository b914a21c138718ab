"""The gate's policy (issues 10 and 11): only the robot file sets the floor; every report says what was checked.

- the rate: never below the robot's controller rate (file, config, --rate), higher is fine;
- the reaction time: a stop begins r samples after the trip, the latest safe trip moves earlier;
- the stop models: the robot's always, a programme or a config only adds, --stop-model warns;
- the thresholds: a file may raise them, only the command line may lower them (with a warning);
- which robot, by path and hash; the policy in the terminal, JSON, JUnit and GitHub outputs;
- angles, units and locks that used to pass silently.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest
import yaml

from hexa_check.cli.main import run
from hexa_check.exit_codes import ExitCode
from hexa_check.validation import ValidationOptions, validate_file

ROOT = Path(__file__).resolve().parents[1]
SINGULAR = ROOT / "trajectories" / "singular_crossing.yaml"
FAST = ROOT / "trajectories" / "braking_fast_approach.yaml"
BUILTIN = ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml"


def _robot_file(folder: Path, name: str = "robot.yaml", **changes: object) -> Path:
    """The built-in robot as a file, with ``changes`` as dotted keys (``controller.rate_hz=500``)."""
    doc = yaml.safe_load(BUILTIN.read_text("utf-8"))
    for dotted, value in changes.items():
        *parents, key = dotted.split("__")
        block = doc
        for parent in parents:
            block = block.setdefault(parent, {})
        block[key] = value
    path = folder / name
    path.write_text(yaml.safe_dump(doc, sort_keys=False), encoding="utf-8")
    return path


def _copy(source: Path, folder: Path, extra: str = "", robot: Path | None = None) -> Path:
    text = source.read_text("utf-8")
    if robot is not None:
        text = text.replace("robot: hexa", f"robot: {robot}")
    path = folder / source.name
    path.write_text(text + extra, encoding="utf-8")
    return path


def _run(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str, str]:
    code = run(list(args))
    captured = capsys.readouterr()
    assert "Traceback" not in captured.out + captured.err
    assert "internal error" not in captured.out + captured.err
    return code, captured.out, captured.err


def _json(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, dict]:  # type: ignore[type-arg]
    code, out, _ = _run(capsys, "validate", *args, "--format", "json", "--no-escape")
    return code, json.loads(out)["trajectories"][0]


# --- the controller rate is the robot's ----------------------------------------------------------


def test_rate_option_below_the_robot_is_refused(capsys: pytest.CaptureFixture[str]) -> None:
    code, _out, err = _run(capsys, "validate", str(SINGULAR), "--rate", "2", "--no-escape")
    assert code == ExitCode.ERROR
    assert err.splitlines() == [
        "<command line>: --rate 2 is below the controller rate of robot builtin:hexa (1000 Hz): the gate samples "
        "at least as often as the controller checks; expected 1000 Hz or more"
    ]


def test_rate_in_the_file_below_the_robot_is_refused_at_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _copy(SINGULAR, tmp_path, "rate: 1\n")
    line = path.read_text("utf-8").splitlines().index("rate: 1") + 1
    code, _, err = _run(capsys, "validate", str(path), "--no-escape")
    assert code == ExitCode.ERROR
    assert err.startswith(f"{path}:{line}: rate: 1 Hz is below the controller rate of robot builtin:hexa")


def test_rate_in_the_config_below_the_robot_is_refused_at_its_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = _copy(SINGULAR, tmp_path)
    (tmp_path / "hexa-check.toml").write_text("# project\nrate = 1\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    code, _, err = _run(capsys, "validate", str(path), "--no-escape")
    assert code == ExitCode.ERROR
    assert err.startswith(f"{tmp_path / 'hexa-check.toml'}:2: rate: 1 Hz is below the controller rate")


def test_a_higher_rate_is_allowed_and_reported(capsys: pytest.CaptureFixture[str]) -> None:
    code, report = _json(capsys, str(SINGULAR), "--rate", "2000")
    assert code == ExitCode.FINDINGS
    assert report["rate_hz"] == 2000.0
    assert report["policy"]["rate_hz"] == 2000.0 and report["policy"]["robot_rate_hz"] == 1000.0
    assert report["policy"]["sources"]["rate"] == "command line"


@pytest.mark.parametrize("rate", ["1500", "1000.5", "2500.5"])
def test_a_rate_that_is_not_a_whole_multiple_of_the_controllers_is_refused(
    capsys: pytest.CaptureFixture[str], rate: str
) -> None:
    """At 1500 Hz on a 1 kHz controller every other controller cycle (t = 1, 3, 5 ms ...) is no
    sample: no stop from it would be checked (an audit's case)."""
    code, _out, err = _run(capsys, "validate", str(SINGULAR), "--rate", rate, "--no-escape")
    assert code == ExitCode.ERROR
    (line,) = err.splitlines()
    assert line.startswith(f"<command line>: --rate {float(rate):g} is not a whole multiple of the controller rate")
    assert "expected e.g." in line


def test_a_whole_multiple_samples_every_controller_cycle(capsys: pytest.CaptureFixture[str]) -> None:
    code, report = _json(capsys, str(SINGULAR), "--rate", "3000")
    assert code == ExitCode.FINDINGS and report["rate_hz"] == 3000.0
    samples = validate_file(str(SINGULAR), ValidationOptions(rate_hz=3000.0, escapes=False)).sampled
    cycles = np.arange(0.0, samples.duration_s, 1e-3)
    assert np.abs(samples.times[np.searchsorted(samples.times, cycles - 1e-12)] - cycles).max() < 1e-12


def test_a_reaction_shorter_than_one_period_is_a_policy_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    robot = _robot_file(tmp_path, supervision__reaction_time_s=0)
    path = _copy(FAST, tmp_path, robot=robot)
    code, report = _json(capsys, str(path))
    assert code == ExitCode.FINDINGS
    (warning,) = report["policy"]["warnings"]
    assert warning.startswith(
        f"supervision.reaction_time_s 0 ms of robot {robot} is shorter than one controller period"
    )
    code, out, _ = _run(capsys, "validate", str(path), "--no-escape")
    assert "warning: supervision.reaction_time_s 0 ms" in out


def test_the_robot_file_sets_the_floor(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    robot = _robot_file(tmp_path, controller__rate_hz=500)
    ok = _copy(SINGULAR, tmp_path, "rate: 500\n", robot=robot)
    assert validate_file(str(ok)).rate_hz == 500.0  # the robot's own rate, written in the programme
    slow = tmp_path / "slow.yaml"
    slow.write_text(ok.read_text("utf-8").replace("rate: 500", "rate: 400"), encoding="utf-8")
    result = validate_file(str(slow))
    assert result.status == "error"
    assert f"rate: 400 Hz is below the controller rate of robot {robot} (500 Hz)" in (result.error or "")


# --- reaction time -------------------------------------------------------------------------------

VERTICAL = """\
version: 1
robot: {robot}
units: {{length: mm, angle: deg}}
start: [0, 0, 400, 0, 0, 0]
segments:
  - linear: {{to: [0, 0, 150, 0, 0, 0], speed: 200}}
"""


@pytest.fixture(scope="module")
def vertical(tmp_path_factory: pytest.TempPathFactory) -> dict[float, object]:
    """reaction time [s] -> result of a vertical move towards the base (I falls monotonically)."""
    folder = tmp_path_factory.mktemp("reaction")
    out = {}
    for reaction in (0.0, 0.001, 0.005):
        robot = _robot_file(folder, f"r{reaction}.yaml", supervision__reaction_time_s=reaction)
        path = folder / f"up_{reaction}.yaml"
        path.write_text(VERTICAL.format(robot=robot), encoding="utf-8")
        out[reaction] = validate_file(str(path), None)
    return out


def test_reaction_zero_is_the_braking_check_alone(vertical) -> None:  # type: ignore[no-untyped-def]
    """Reaction 0: the latest safe trip is the last sample before the first whose own stop fails
    (under any declared model: path and independent for hexa)."""
    from hexa_check.braking.check import check_braking
    from hexa_check.braking.combine import combine_stops

    result = vertical[0.0]
    assert result.policy.reaction_samples == 0
    own, _ = combine_stops([check_braking(result.sampled, m) for m in result.policy.stop_models])
    first_unsafe = int(np.flatnonzero(~own.safe | (result.sampled.index < 0.029))[0])
    finding = result.findings[0]
    assert finding.start_sample == first_unsafe
    assert finding.latest_safe_trip_s == pytest.approx(float(result.sampled.times[first_unsafe - 1]), abs=1e-12)
    np.testing.assert_array_equal(result.braking.reason, own.reason)  # unchanged


@pytest.mark.parametrize(("reaction", "r"), [(0.001, 1), (0.005, 5)])
def test_reaction_moves_the_latest_safe_trip_earlier_by_r_samples(vertical, reaction: float, r: int) -> None:  # type: ignore[no-untyped-def]
    base, late = vertical[0.0].findings[0], vertical[reaction].findings[0]
    assert vertical[reaction].policy.reaction_samples == r
    assert late.start_sample == base.start_sample - r
    period = 1e-3
    assert late.latest_safe_trip_s == pytest.approx(base.latest_safe_trip_s - r * period, abs=1e-9)
    # the trip's stop is the stop begun r samples later, plus the path covered meanwhile (closed form:
    # a straight vertical move, so the travel adds up along z)
    samples = vertical[reaction].sampled
    k = late.start_sample - 1
    travel_m = abs(samples.poses[k + r, 2] - samples.poses[k, 2])
    stop_from_later = vertical[0.0].braking
    expected = travel_m + float(stop_from_later.distance_m[k + r])
    assert late.latest_safe_stop_distance_m == pytest.approx(expected, rel=1e-9)
    assert late.latest_safe_stop_time_s == pytest.approx(
        r * period + float(stop_from_later.duration_s[k + r]), abs=1e-12
    )


def test_reaction_window_past_the_end_ends_at_rest() -> None:
    """A trip within r samples of the end: the programme ends at rest, the stop is the last sample's."""
    from hexa_check.braking.reaction import _forward_any, _forward_min

    values = np.array([5.0, 4.0, 6.0, 1.0, 7.0, 3.0])
    low, at = _forward_min(values, 2)
    np.testing.assert_array_equal(low, [4.0, 1.0, 1.0, 1.0, 3.0, 3.0])
    np.testing.assert_array_equal(at, [1, 3, 3, 3, 5, 5])
    for r in range(0, 9):  # against the literal window minimum
        low, _ = _forward_min(values, r)
        np.testing.assert_array_equal(low, [values[k : k + r + 1].min() for k in range(values.size)])
    flags = np.array([False, False, False, True, False, False])
    np.testing.assert_array_equal(_forward_any(flags, 2), [False, True, True, True, False, False])


def test_reaction_time_is_documented_and_defaults_to_one_period(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    _, out, _ = _run(capsys, "robot", "show", "--robot", "hexa", "--json")
    assert json.loads(out)["reaction_time_s"] == 0.001
    assert "reaction_time_s: 0.001" in BUILTIN.read_text("utf-8")
    robot = _robot_file(tmp_path, controller__rate_hz=250)
    doc = yaml.safe_load(robot.read_text("utf-8"))
    del doc["supervision"]["reaction_time_s"]
    robot.write_text(yaml.safe_dump(doc), encoding="utf-8")
    _code, out, _ = _run(capsys, "robot", "show", "--robot", str(robot), "--json")
    assert json.loads(out)["reaction_time_s"] == 0.004


# --- stop models ---------------------------------------------------------------------------------


def test_a_programme_cannot_pick_a_weaker_stop_model(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _copy(FAST, tmp_path, "stop_model: phase\n")
    code, report = _json(capsys, str(path))
    assert code == ExitCode.FINDINGS
    assert report["status"] == "unsafe"
    assert report["stop_models"] == ["path", "independent", "phase"]
    braking = [s for s in report["segments"] if s["cause"] == "braking"]
    assert braking and all("independent" in s["stop_models"] for s in braking)


def test_a_config_stop_model_adds_to_the_robot(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = _copy(FAST, tmp_path)
    (tmp_path / "hexa-check.toml").write_text('stop_model = "phase"\n', encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    code, report = _json(capsys, str(path))
    assert code == ExitCode.FINDINGS
    assert report["policy"]["stop_models"] == ["path", "independent", "phase"]
    assert report["policy"]["config_file"] == str(tmp_path / "hexa-check.toml")
    assert report["policy"]["sources"]["stop_models"] == f"{tmp_path / 'hexa-check.toml'}:1"


def test_stop_model_option_restricts_with_a_warning_in_every_format(capsys: pytest.CaptureFixture[str]) -> None:
    warning = "--stop-model phase: only phase stops are checked, not the path+independent stops"
    _, out, _ = _run(capsys, "validate", str(FAST), "--stop-model", "phase", "--no-escape")
    assert f"warning: {warning}" in out  # the option is explicit, and it shows
    _, report = _json(capsys, str(FAST), "--stop-model", "phase")
    assert any(w.startswith(warning) for w in report["policy"]["warnings"])
    # the independent stops' braking finding is gone: phase stops end above the threshold (their
    # 0.9 mm are not proven between cycles, so what remains is uncertified, never braking)
    causes = {s["cause"] for s in report["segments"]}
    assert "braking" not in causes and report["stop_models"] == ["phase"]
    _, default = _json(capsys, str(FAST))
    assert "braking" in {s["cause"] for s in default["segments"]}
    _, out, _ = _run(capsys, "validate", str(FAST), "--stop-model", "phase", "--no-escape", "--format", "junit")
    props = {p.get("name"): p.get("value") for p in ET.fromstring(out).iter("property")}
    assert props["warning"].startswith(warning)
    _, out, _ = _run(capsys, "validate", str(FAST), "--stop-model", "phase", "--no-escape", "--format", "github")
    assert any(line.startswith("::warning ") and warning in line for line in out.splitlines())


def test_robot_stops_list_is_always_checked(tmp_path: Path) -> None:
    robot = _robot_file(tmp_path, controller__stops=["phase", "independent"])
    result = validate_file(str(_copy(FAST, tmp_path, robot=robot)))
    assert result.status == "unsafe"
    assert result.stop_models == ("phase", "independent")
    assert all(f.stop_models for f in result.findings if f.cause == "braking")


def test_combined_stops_take_the_worst_model_per_sample() -> None:
    from hexa_check.braking.check import STOP_CLEAR, STOP_INDEX, BrakingResult
    from hexa_check.braking.combine import combine_stops, failing_models

    def result(model: str, index_min: list[float], reason: list[int]) -> BrakingResult:
        n = len(index_min)
        return BrakingResult(
            model=model,
            duration_s=np.arange(n, dtype=float),
            end_joints=np.zeros((n, 6)),
            end_poses=np.zeros((n, 6)),
            end_index=np.array(index_min),
            index_min=np.array(index_min),
            index_min_time_s=np.zeros(n),
            evaluated=np.ones(n, dtype=bool),
            reason=np.array(reason, dtype=np.int8),
            distance_m=np.array([1.0 if model == "a" else 2.0] * n),
            joint_travel_rad=np.zeros(n),
            index_bound=np.array(index_min),
        )

    a = result("a", [0.05, 0.02, 0.04], [STOP_CLEAR, STOP_INDEX, STOP_CLEAR])
    b = result("b", [0.04, 0.03, math.nan], [STOP_CLEAR, STOP_INDEX, 3])
    combined, choice = combine_stops([a, b])
    np.testing.assert_array_equal(choice, [1, 0, 1])  # lowest I; an unsafe one first; NaN is worst
    np.testing.assert_array_equal(combined.safe, [True, False, False])
    np.testing.assert_array_equal(combined.distance_m, [2.0, 1.0, 2.0])
    assert combined.model == "a+b"
    assert failing_models([a, b], 0, 0) == () and failing_models([a, b], 2, 2) == ("b",)


# --- thresholds ----------------------------------------------------------------------------------


def test_a_config_cannot_lower_the_stop_threshold(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = _copy(FAST, tmp_path)
    (tmp_path / "hexa-check.toml").write_text("stop_threshold = 0.000001\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    code, _out, err = _run(capsys, "validate", str(path), "--no-escape")
    assert code == ExitCode.ERROR
    assert err.startswith(
        f"{tmp_path / 'hexa-check.toml'}:1: stop_threshold: 1e-06 m is below robot builtin:hexa's 0.029 m"
    )
    assert "--stop-threshold on the command line" in err


def test_a_config_may_raise_the_thresholds(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    path = _copy(SINGULAR, tmp_path)
    (tmp_path / "hexa-check.toml").write_text("stop_threshold = 0.030\nrelease_threshold = 0.033\n", encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    code, report = _json(capsys, str(path))
    assert code == ExitCode.FINDINGS
    policy = report["policy"]
    assert (policy["stop_threshold_m"], policy["release_threshold_m"]) == (0.030, 0.033)
    assert policy["sources"]["stop_threshold"] == f"{tmp_path / 'hexa-check.toml'}:1"
    assert policy["config_file"] == str(tmp_path / "hexa-check.toml")
    assert policy["warnings"] == []


def test_lowering_a_threshold_takes_the_command_line_and_shows(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "validate", str(FAST), "--stop-threshold", "0.02", "--no-escape")
    assert code == ExitCode.SAFE
    assert "warning: --stop-threshold 0.02 m is below robot builtin:hexa's stop threshold 0.029 m" in out
    _, report = _json(capsys, str(FAST), "--stop-threshold", "0.02")
    assert report["policy"]["stop_threshold_m"] == 0.02
    assert report["policy"]["warnings"][0].startswith("--stop-threshold 0.02 m is below")
    _, out, _ = _run(capsys, "validate", str(FAST), "--stop-threshold", "0.02", "--no-escape", "--format", "github")
    assert sum(line.startswith("::warning ") for line in out.splitlines()) == 1


def test_thresholds_copied_from_a_metre_file_into_a_mm_robot_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    text = BUILTIN.read_text("utf-8").replace("units: {length: m, angle: deg}", "units: {length: mm, angle: deg}")
    for key, value in (("base_radius", 200), ("base_pair_spacing", 100), ("platform_radius", 100)):
        text = text.replace(f"{key}: 0.{value // 100}", f"{key}: {value}")
    text = text.replace("platform_pair_spacing: 0.1", "platform_pair_spacing: 100")
    text = text.replace("arm_length: 0.3", "arm_length: 300").replace("rod_length: 0.4", "rod_length: 400")
    text = text.replace("home: [0, 0, 0.4, 0, 0, 0]", "home: [0, 0, 400, 0, 0, 0]")
    text = text.replace("linear_speed: 0.02", "linear_speed: 20")
    text = text.replace("com: [0.15, 0, 0]", "com: [150, 0, 0]").replace("com: [0.2, 0, 0]", "com: [200, 0, 0]")
    text = text.replace("com: [0, 0, 0.05]", "com: [0, 0, 50]")
    path = tmp_path / "mm.yaml"
    path.write_text(text, encoding="utf-8")
    line = text.splitlines().index("  stop_threshold: 0.029") + 1
    code, _, err = _run(capsys, "robot", "show", "--robot", str(path))
    assert code == ExitCode.ERROR
    assert err.startswith(f"{path}:{line}: supervision.stop_threshold: 0.029 mm (29 um) is implausibly small")
    assert "did you mean 29?" in err
    path.write_text(
        text.replace("stop_threshold: 0.029", "stop_threshold: 29").replace(
            "release_threshold: 0.031", "release_threshold: 31"
        )
    )
    code, out, _ = _run(capsys, "robot", "show", "--robot", str(path), "--json")
    assert code == ExitCode.SAFE and json.loads(out)["stop_threshold"] == pytest.approx(0.029)
    metre = tmp_path / "m.yaml"  # the reverse slip: a metre file with millimetre figures
    metre_text = BUILTIN.read_text("utf-8").replace("stop_threshold: 0.029", "stop_threshold: 29")
    metre.write_text(metre_text.replace("release_threshold: 0.031", "release_threshold: 31"))
    code, _, err = _run(capsys, "robot", "show", "--robot", str(metre))
    assert code == ExitCode.ERROR and "supervision.stop_threshold: 29 m is implausibly large" in err


# --- which robot, and the policy in every output -------------------------------------------------


def test_a_local_robot_named_hexa_is_named_by_its_path_and_hash(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    local = tmp_path / "hexa.yaml"
    local.write_text(BUILTIN.read_text("utf-8").replace("stop_threshold: 0.029", "stop_threshold: 0.0295"))
    path = _copy(SINGULAR, tmp_path, robot=Path("hexa.yaml"))
    _, report = _json(capsys, str(path))
    _, builtin = _json(capsys, str(SINGULAR))
    assert builtin["robot"] == "builtin:hexa"
    assert report["robot"] == str(tmp_path / "hexa.yaml")
    import hashlib

    assert report["robot_sha256"] == hashlib.sha256(local.read_bytes()).hexdigest() != builtin["robot_sha256"]
    assert report["policy"]["robot_name"] == "hexa"


def test_the_policy_is_in_every_output(capsys: pytest.CaptureFixture[str]) -> None:
    _, out, _ = _run(capsys, "validate", str(SINGULAR), "--no-escape")
    header = next(line for line in out.splitlines() if line.startswith("  policy: "))
    for part in ("robot builtin:hexa (sha256 ", "stop 0.029 m", "release 0.031 m", "margin 0 m", "rate 1000 Hz",
                 "stops path+independent", "reaction 1 ms (1 sample)"):  # fmt: skip
        assert part in header, part
    _, report = _json(capsys, str(SINGULAR))
    assert set(report["policy"]) >= {
        "robot", "robot_sha256", "rate_hz", "stop_threshold_m", "release_threshold_m", "margin_m",
        "stop_models", "reaction_time_s", "config_file", "sources", "warnings",
    }  # fmt: skip
    _, out, _ = _run(capsys, "validate", str(SINGULAR), "--no-escape", "--format", "junit")
    props = {p.get("name"): p.get("value") for p in ET.fromstring(out).iter("property")}
    assert props["robot"] == "builtin:hexa" and props["stop_models"] == "path+independent"
    assert props["rate_hz"] == "1000"
    _, out, _ = _run(capsys, "validate", str(SINGULAR), "--no-escape", "--format", "github")
    assert out.splitlines()[0].startswith("::notice file=") and "robot builtin:hexa" in out.splitlines()[0]


# --- angles, units, locks ------------------------------------------------------------------------

PROGRAMME = """\
version: 1
robot: hexa
units: {{length: mm, angle: {angle}}}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {{to: {to}, {timing}}}
"""


@pytest.mark.parametrize(
    ("angle", "to", "timing", "fragment"),
    [
        ("rad", "[0, 0, 420, 0, 31.4, 0]", "duration: 2", "pitch 31.4 rad is beyond +-2 pi rad (+-360 deg)"),
        ("deg", "[0, 0, 420, 0, 0, 360]", "duration: 2", "yaw changes by 360 deg in one move (a full turn)"),
        ("deg", "[0, 0, 420, 0, 0, 360]", "angular_speed: 30", "split the move into 4 linear moves"),
        ("deg", "[0, 0, 420, 0, 0, -200]", "duration: 2", "yaw changes by -200 deg in one move (180 deg or more)"),
        ("deg", "[0, 0, 420, 0, 0, 180]", "duration: 2", "rotates by a half turn (180 deg)"),
    ],
)  # fmt: skip
def test_wrapped_or_ambiguous_angles_are_errors(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], angle: str, to: str, timing: str, fragment: str
) -> None:
    path = tmp_path / "turn.yaml"
    path.write_text(PROGRAMME.format(angle=angle, to=to, timing=timing), encoding="utf-8")
    code, _, err = _run(capsys, "validate", str(path), "--no-escape")
    assert code == ExitCode.ERROR
    assert len(err.splitlines()) == 1 and err.startswith(f"{path}:6: segments[0].linear.to: ")
    assert fragment in err
    assert "Ruckig" not in err


def test_an_orientation_across_180_deg_is_the_short_turn(tmp_path: Path) -> None:
    """170 deg to -170 deg written as orientations (within (-180, 180]) is the 20 deg turn, not an error."""
    from hexa_check.trajectory import load_trajectory

    path = tmp_path / "wrap.yaml"
    text = PROGRAMME.format(angle="deg", to="[0, 0, 420, 0, 0, -170]", timing="duration: 2")
    path.write_text(text.replace("start: [0, 0, 420, 0, 0, 0]", "start: [0, 0, 420, 0, 0, 170]"))
    assert load_trajectory(path).steps[0].target[5] == pytest.approx(np.radians(-170))


def test_a_turn_under_180_deg_still_passes(tmp_path: Path) -> None:
    path = tmp_path / "turn.yaml"
    path.write_text(PROGRAMME.format(angle="deg", to="[0, 0, 420, 0, 0, 30]", timing="angular_speed: 30"))
    assert validate_file(str(path)).status == "safe"


def test_inspect_hints_at_the_units(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "inspect", "--pose", "0", "0", "400", "0", "20", "0")
    assert code == ExitCode.FINDINGS
    assert "hint: the pose is read in m,rad; as mm,deg it is reachable: try --units mm,deg" in out
    code, out, _ = _run(capsys, "inspect", "--pose", "0", "0", "900", "0", "20", "0", "--units", "mm,deg")
    assert "hint" not in out  # out of reach whatever the units


def test_a_start_in_the_wrong_length_unit_is_an_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "cm.yaml"
    path.write_text(PROGRAMME.format(angle="deg", to="[10, 0, 420, 0, 0, 0]", timing="speed: 100").replace("mm", "cm"))
    code, _out, err = _run(capsys, "validate", str(path))
    assert code == ExitCode.ERROR
    assert err.startswith(f"{path}:4: start: [0, 0, 420, 0, 0, 0] in cm,deg is out of reach of robot builtin:hexa")
    assert "read as mm,deg it is reachable" in err


def test_no_dash_or_nan_figures_in_the_terminal_header() -> None:
    from hexa_check.report.terminal import render_terminal
    from hexa_check.validation import TrajectoryResult

    result = TrajectoryResult(file="x.yaml", status="unsafe", samples=3, rate_hz=1000.0, index_min=None)
    text = render_terminal([result], plain=True)
    assert "lowest I not evaluable" in text and "lowest I - m" not in text and "nan" not in text


def test_an_escape_from_an_unresolved_pose_says_why_instead_of_nan(tmp_path: Path) -> None:
    from hexa_check.escape import escape
    from hexa_check.report.terminal import render_terminal
    from hexa_check.robot.loader import load_robot

    way_out = escape(load_robot("hexa"), np.array([0.0, 0.0, 4.2, 0.0, 0.0, 0.0]))
    assert not way_out.ok and not math.isfinite(way_out.final_index)
    path = tmp_path / "deep.yaml"
    path.write_text(PROGRAMME.format(angle="deg", to="[0, 0, 900, 0, 0, 0]", timing="duration: 1"))
    result = validate_file(str(path), None)
    # the first failure on the way down is the universal cone (z = 652 mm), reach ends later
    assert result.findings and result.findings[0].cause == "joint_limit"
    assert "cannot be reached" in result.findings[0].message
    from dataclasses import replace

    text = render_terminal([replace(result, escapes=(way_out,) * len(result.findings))], plain=True)
    assert "nan" not in text
    assert "no escape: the start pose cannot be evaluated" in text


@pytest.mark.parametrize(
    "args",
    [
        ["escape", "--pose", "0", "0", "410", "20", "20", "0", "--units", "mm,deg", "--lock", "x,y,z,roll,pitch,yaw"],
        ["validate", str(SINGULAR), "--lock", "x,y,z", "--lock", "roll,pitch,yaw"],
        ["simulate", str(SINGULAR), "--lock", "x,y,z,roll,pitch,yaw"],
    ],
)
def test_six_locks_are_one_error_everywhere(capsys: pytest.CaptureFixture[str], args: list[str]) -> None:
    code, out, err = _run(capsys, *args)
    assert code == ExitCode.ERROR
    assert err.splitlines() == [
        "<command line>: --lock: all six axes locked; an escape could not move, expected at most five"
    ]
    assert "gradient vanishes" not in out + err


def test_lock_sources_share_one_parser_and_message(tmp_path: Path) -> None:
    from hexa_check.config import read_config
    from hexa_check.errors import InputError
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import load_trajectory

    robot = _robot_file(tmp_path, supervision__escape__lock=["z", "z"])
    with pytest.raises(InputError, match=r"supervision\.escape\.lock\[1\]: axis 'z' listed twice"):
        load_robot(str(robot))
    config = tmp_path / "hexa-check.toml"
    config.write_text('locks = ["z", "z"]\n')
    with pytest.raises(InputError, match=r"locks\[1\]: axis 'z' listed twice"):
        read_config(config)
    trajectory = tmp_path / "t.yaml"
    trajectory.write_text(
        PROGRAMME.format(angle="deg", to="[10, 0, 420, 0, 0, 0]", timing="speed: 100") + "lock: [z, z]\n"
    )
    with pytest.raises(InputError, match=r"lock\[1\]: axis 'z' listed twice"):
        load_trajectory(trajectory)
    robot = _robot_file(tmp_path, "six.yaml", supervision__escape__lock=["x", "y", "z", "roll", "pitch", "yaw"])
    with pytest.raises(InputError, match=r"supervision\.escape\.lock: all six axes locked"):
        load_robot(str(robot))


def test_a_robot_set_by_the_config_is_named_with_its_source(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    robot = _robot_file(tmp_path, "cell.yaml")
    (tmp_path / "hexa-check.toml").write_text('robot = "cell.yaml"\n', encoding="utf-8")
    monkeypatch.chdir(tmp_path)
    _, out, _ = _run(capsys, "validate", str(SINGULAR), "--no-escape")
    header = next(line for line in out.splitlines() if line.startswith("  policy: "))
    assert f"robot {robot} (sha256 " in header and f"[{tmp_path / 'hexa-check.toml'}:1]" in header
    assert f"config {tmp_path / 'hexa-check.toml'}" in header


def test_parallel_jobs_carry_the_policy(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = _run(capsys, "validate", str(SINGULAR), str(FAST), "-j", "2", "--no-escape", "--format", "json")
    assert code == ExitCode.FINDINGS
    reports = json.loads(out)["trajectories"]
    assert [r["policy"]["robot"] for r in reports] == ["builtin:hexa", "builtin:hexa"]


# --- one rule, one place ------------------------------------------------------------------------------


def test_the_stop_threshold_is_the_robots_plus_the_files_margin() -> None:
    from dataclasses import replace

    from hexa_check.policy import stop_threshold
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import load_trajectory

    robot = replace(load_robot("hexa"), stop_threshold_m=0.0125)
    plain = load_trajectory(Path(__file__).parent / "data" / "golden_safe.yaml")
    assert plain.margin_m is None
    assert stop_threshold(robot, plain) == 0.0125  # no margin: the robot's own
    assert stop_threshold(robot, replace(plain, margin_m=0.004)) == 0.0125 + 0.004


def test_the_stop_threshold_formula_is_written_once() -> None:
    """braking/check.py, braking/path_check.py and simulation.py each wrote it out (issue 12)."""
    package = Path(__file__).resolve().parents[1] / "hexa_check"
    writers = sorted(
        p.relative_to(package).as_posix()
        for p in package.rglob("*.py")
        if "stop_threshold_m + (" in p.read_text(encoding="utf-8")
    )
    assert writers == ["policy.py"]


def test_one_list_of_report_formats() -> None:
    import click

    from hexa_check import config, vocabulary
    from hexa_check.cli.main import cli
    from hexa_check.report import core

    assert config.FORMATS is vocabulary.FORMATS and core.FORMATS is vocabulary.FORMATS
    validate = cli.get_command(click.Context(cli), "validate")
    assert validate is not None
    option = next(p for p in validate.params if p.name == "fmt")
    assert isinstance(option.type, click.Choice)
    assert tuple(option.type.choices) == vocabulary.FORMATS


def test_a_configured_robot_that_replaces_the_programmes_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """A config's ``robot`` with a lower stop threshold and one stop model turned an unsafe
    programme safe without a warning (an audit's case); the same robot as the programme's is
    none."""
    weak = _robot_file(tmp_path, "weak.yaml", supervision__stop_threshold=0.020, controller__stops=["independent"])
    (tmp_path / "hexa-check.toml").write_text(f'robot = "{weak}"\n')
    path = _copy(FAST, tmp_path)
    monkeypatch.chdir(tmp_path)
    code, report = _json(capsys, str(path))
    assert code == ExitCode.SAFE  # the weak robot's verdict, shown:
    (warning,) = report["policy"]["warnings"]
    assert warning.startswith(f"robot {weak} ({tmp_path / 'hexa-check.toml'}:1) replaces the robot the programme")
    (tmp_path / "hexa-check.toml").write_text('robot = "hexa"\n')
    code, report = _json(capsys, str(path))
    assert code == ExitCode.FINDINGS and report["policy"]["warnings"] == []


def test_a_command_line_threshold_below_the_configurations_is_a_warning(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """Only a value below the robot's was a warning: one between the robot's and a
    configuration's raised threshold lowered it silently (an audit's case)."""
    (tmp_path / "hexa-check.toml").write_text("stop_threshold = 0.031\nrelease_threshold = 0.033\n")
    path = _copy(FAST, tmp_path)
    monkeypatch.chdir(tmp_path)
    _code, report = _json(capsys, str(path), "--stop-threshold", "0.030")
    (warning,) = report["policy"]["warnings"]
    assert warning == (
        f"--stop-threshold 0.03 m is below the stop threshold 0.031 m of {tmp_path / 'hexa-check.toml'}:1: "
        "this run checks less than the configuration asks"
    )


def test_the_highest_rate_asked_for_holds(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A programme asking for 3000 Hz was sampled at 2000 Hz when --rate (or a config) said so:
    a lower rate than the programme's, silently (an audit's case)."""
    path = _copy(SINGULAR, tmp_path, "rate: 3000\n")
    line = path.read_text("utf-8").splitlines().index("rate: 3000") + 1
    _code, report = _json(capsys, str(path), "--rate", "2000")
    assert report["rate_hz"] == 3000.0 and report["policy"]["sources"]["rate"] == f"{path}:{line}"
    _code, report = _json(capsys, str(path), "--rate", "4000")
    assert report["rate_hz"] == 4000.0 and report["policy"]["sources"]["rate"] == "command line"


def test_a_configurations_threshold_that_breaks_the_hysteresis_is_located_there(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], monkeypatch: pytest.MonkeyPatch
) -> None:
    """It was located at ``<command line>`` (an audit's case)."""
    (tmp_path / "hexa-check.toml").write_text("# stricter\nstop_threshold = 0.035\n")
    monkeypatch.chdir(tmp_path)
    code, _out, err = _run(capsys, "validate", str(SINGULAR), "--no-escape")
    assert code == ExitCode.ERROR
    assert err.startswith(f"{tmp_path / 'hexa-check.toml'}:2: release threshold 0.031 m must be more than the stop")
