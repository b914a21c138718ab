"""Bad input never crashes, never passes, never writes: exit 2 and one ``file:line: message`` line.

The corpus lives in ``tests/corpus/`` (trajectories, robots, joint logs). Every text file there
starts with two comment lines: ``# <what is wrong>`` and ``# expect: [FILE:]LINE: FRAGMENT``
(``LINE`` is ``-`` when no line is knowable; ``FILE`` names another file than the case itself,
relative to it, e.g. the CSV a trajectory reads). Cases that cannot carry a header (empty files,
binary garbage, a 70 MB file, alias bombs, directories, dangling symlinks) are made in tmp_path.

Each case checks: exit code 2; exactly one line that locates the error, ``FILE:LINE: ...``, with
the expected fragment; no traceback and no "internal error"; nothing written (no proposal, no
URDF); the input files unchanged (SHA-256 before and after).

A run whose every input is bad writes nothing and prints one stderr line per input; a bad file
among good ones is an ``error`` entry of the report that is written (see
tests/test_validate.py::test_bad_file_among_good_ones_exits_2_and_reports_all).
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import os
import re
import stat
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

import pytest

from hexa_check.cli.main import COMMANDS, run
from hexa_check.errors import InputError
from hexa_check.exit_codes import ExitCode
from hexa_check.joint_log import read_joint_log
from hexa_check.validation import validate_file

CORPUS = Path(__file__).parent / "corpus"
LOCATED = re.compile(r"^(?:ERROR\s+)?(?P<file>.+?)(?::(?P<line>\d+))?: (?P<message>.+)$")
GOOD_TRAJECTORY = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
"""
GOOD_LOG = "# units: deg\nt,q1,q2,q3,q4,q5,q6\n0.000,10,20,30,40,50,60\n0.001,10.1,20,30,40,50,60\n"
QUICK_S = 5.0  #: an input error is found within this [s], even for a 70 MB file or an alias bomb


@dataclass(frozen=True)
class Case:
    """One corpus file and the error it must produce."""

    path: Path
    what: str
    file: Path  #: the file the error must name
    line: int | None
    fragment: str

    @property
    def id(self) -> str:
        return self.path.stem


def _read_case(path: Path) -> Case:
    first, second = path.read_bytes().decode("latin-1").splitlines()[:2]
    expect = second.removeprefix("# expect: ")
    where, fragment = expect.split(": ", 1)
    other, _, line = where.rpartition(":")
    return Case(
        path=path,
        what=first.removeprefix("# "),
        file=(path.parent / other) if other else path,
        line=None if line == "-" else int(line),
        fragment=fragment,
    )


def _cases(folder: str, ext: str) -> list[Case]:
    paths = sorted((CORPUS / folder).glob(f"*.{ext}"))
    return [_read_case(p) for p in paths if "# expect: valid" not in p.read_text("latin-1")]


TRAJECTORY_CASES = _cases("trajectories", "yaml")
ROBOT_CASES = _cases("robots", "yaml")
LOG_CASES = _cases("joint_logs", "csv")

#: corpus cases that fail because of a bug in existing code (reported on issue 7)
KNOWN_BUGS: dict[str, str] = {}  #: corpus cases failing because of a known bug (none open)


def _params(cases: list[Case]) -> list[object]:
    return [
        pytest.param(c, id=c.id, marks=pytest.mark.xfail(strict=True, reason=KNOWN_BUGS[c.id]))
        if c.id in KNOWN_BUGS
        else pytest.param(c, id=c.id)
        for c in cases
    ]


def _digest(*paths: Path) -> dict[Path, str]:
    return {p: hashlib.sha256(p.read_bytes()).hexdigest() for p in paths if p.is_file()}


def _same_file(a: str | Path, b: str | Path) -> bool:
    """Same path once normalised (a dangling symlink included), or the same file on disk."""
    if os.path.normpath(os.path.abspath(a)) == os.path.normpath(os.path.abspath(b)):
        return True
    return Path(a).exists() and Path(b).exists() and os.path.samefile(a, b)


def _located_lines(text: str, file: Path) -> list[re.Match[str]]:
    """The lines of ``text`` that locate an error in ``file`` (same file, however spelt)."""
    hits = []
    for line in text.splitlines():
        match = LOCATED.match(line.strip())
        if match and _same_file(match["file"], file):
            hits.append(match)
    return hits


def _assert_clean(out: str, err: str) -> None:
    assert "Traceback" not in out + err
    assert "internal error" not in out + err


def _assert_one_located(text: str, file: Path, line: int | None, fragment: str) -> str:
    hits = _located_lines(text, file)
    assert len(hits) == 1, f"expected one line locating {file}, got:\n{text}"
    match = hits[0]
    assert match["line"] == (None if line is None else str(line)), match.group(0)
    assert fragment in match["message"], match.group(0)
    return match["message"]


# --- trajectory files: hexa-check validate -------------------------------------------------------


@pytest.mark.parametrize("case", _params(TRAJECTORY_CASES))
def test_bad_trajectory_exits_2_with_one_located_line(
    case: Case, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = _digest(case.path, case.file)
    proposals = tmp_path / "proposals"
    out = tmp_path / "report.json"
    out.write_text("previous report\n")
    code = run(["validate", str(case.path), "--format", "json", "-o", str(out), "--propose", str(proposals)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR, captured.out + captured.err
    _assert_clean(captured.out, captured.err)
    assert captured.out == ""
    assert len(captured.err.splitlines()) == 1, captured.err
    _assert_one_located(captured.err, case.file, case.line, case.fragment)
    assert not proposals.exists() or not any(proposals.iterdir())
    assert out.read_text() == "previous report\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["report.json"]
    assert _digest(case.path, case.file) == before


@pytest.mark.parametrize("case", TRAJECTORY_CASES[:6], ids=lambda c: c.id)
def test_bad_trajectory_among_good_ones_is_an_error_entry(
    case: Case, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import json

    good = tmp_path / "good.yaml"
    good.write_text(GOOD_TRAJECTORY)
    out = tmp_path / "report.json"
    code = run(["validate", str(case.path), str(good), "--format", "json", "-o", str(out)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    trajectory, clear = json.loads(out.read_text("utf-8"))["trajectories"]
    assert clear["status"] == "safe"
    assert trajectory["status"] == "error"
    assert trajectory["line"] == case.line
    assert case.fragment in trajectory["error"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.yaml", "report.json"]  # no temporary file left


def test_bad_trajectory_leaves_an_existing_report_untouched(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    case = next(c for c in TRAJECTORY_CASES if c.id == "negative_speed")
    out = tmp_path / "report.json"
    out.write_text("previous report\n", encoding="utf-8")
    code = run(["validate", str(case.path), "--format", "json", "-o", str(out)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert out.read_text("utf-8") == "previous report\n"
    _assert_one_located(captured.err, case.file, case.line, case.fragment)


def test_corpus_is_large_and_every_case_differs_from_a_valid_file() -> None:
    assert len(TRAJECTORY_CASES) >= 61
    assert len(ROBOT_CASES) >= 20
    assert len(LOG_CASES) >= 20
    assert len({c.id for c in TRAJECTORY_CASES}) == len(TRAJECTORY_CASES)
    valid_robot = CORPUS / "robots" / "valid.yaml"
    assert run(["robot", "show", "--robot", str(valid_robot), "--json"]) == ExitCode.SAFE


def test_valid_programme_with_unreachable_pose_is_a_finding(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Out of reach inside a valid programme: exit 1 with a finding, not a crash. On the way up a
    passive cone is left first (z = 652 mm), so the finding is a 'joint_limit' one whose message
    says where reach ends (z = 700 mm)."""
    path = tmp_path / "deep.yaml"
    text = GOOD_TRAJECTORY.replace("[10, 0, 420, 0, 0, 0], speed: 100", "[0, 0, 900, 0, 0, 0], duration: 1")
    path.write_text(text)
    code = run(["validate", str(path)])
    captured = capsys.readouterr()
    _assert_clean(captured.out, captured.err)
    assert code == ExitCode.FINDINGS
    result = validate_file(str(path))
    assert result.status == "unsafe"
    assert [f.cause for f in result.findings][:1] == ["joint_limit"]
    assert "the pose cannot be reached by every leg" in result.findings[0].message
    assert result.findings[0].line == 6
    assert result.samples == 1001  # the robot's 1 kHz: a file cannot sample more coarsely


def test_valid_programme_outside_joint_limits_is_a_finding(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "far.yaml"  # x = 350 mm: reachable, I > 0.029 m, legs 5 and 6 beyond 100 deg
    path.write_text(GOOD_TRAJECTORY.replace("[10, 0, 420, 0, 0, 0], speed: 100", "[350, 0, 400, 0, 0, 0], speed: 200"))
    code = run(["validate", str(path)])
    captured = capsys.readouterr()
    _assert_clean(captured.out, captured.err)
    assert code == ExitCode.FINDINGS
    causes = {f.cause for f in validate_file(str(path)).findings}
    assert "joint_limit" in causes


# --- generated cases: empty, binary, huge, alias bombs, unreadable paths --------------------------


def _alias_bomb(levels: int = 12) -> str:
    """Billion laughs: 9**12 (2.8e11) strings once every alias is expanded, 1 kB as text."""
    lines = ['l0: &l0 ["lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol", "lol"]']
    for k in range(1, levels):
        lines.append(f"l{k}: &l{k} [" + ", ".join([f"*l{k - 1}"] * 9) + "]")
    return "\n".join(lines) + "\n"


def _make(kind: str, folder: Path, name: str) -> tuple[Path, int | None, str]:
    """A generated bad input of ``kind``: its path, the expected line and message fragment."""
    path = folder / name
    if kind == "empty":
        path.write_bytes(b"")
        return path, 1, "empty"
    if kind == "blank":
        path.write_text("\n   \n\t\n")
        return path, 1, "empty"
    if kind == "binary":
        path.write_bytes(bytes(range(256)) * 8)
        return path, 1, "binary data"
    if kind == "latin1":
        path.write_bytes(b"# caf\xe9\nversion: 1\n")
        return path, 1, "not UTF-8"
    if kind == "huge":
        with path.open("wb") as handle:  # 70 MB, sparse: the size check must not read it
            handle.write(b"version: 1\n")
            handle.truncate(70 * 2**20)
        return path, None, "expected at most 8 MiB" if name.endswith(".yaml") else "expected at most 64 MiB"
    if kind == "alias_bomb":
        path.write_text(_alias_bomb())
        return path, 1, "alias"
    if kind == "directory":
        path.mkdir()
        return path, None, "is a directory"
    if kind == "dangling_symlink":
        path.symlink_to(folder / "nowhere.yaml")
        return path, None, "no such"
    if kind == "fifo":  # opening an unfed FIFO blocks: refused before it is opened (issue 11)
        os.mkfifo(path)
        _unblock_later(path)
        return path, None, "is a FIFO (named pipe), expected a regular"
    raise ValueError(kind)


def _unblock_later(fifo: Path) -> None:
    """Should a reader block on ``fifo`` (the 0.1.0 behaviour), feed it EOF after 2 x QUICK_S, so
    that the test fails instead of hanging. (/dev/zero is tested in a bounded subprocess instead:
    tests/test_io_safety.py::test_endless_and_blocking_inputs_are_refused_at_once.)"""
    import threading

    def unblock() -> None:
        deadline = time.monotonic() + 60
        time.sleep(2 * QUICK_S)
        while time.monotonic() < deadline and fifo.exists():
            try:
                os.close(os.open(fifo, os.O_WRONLY | os.O_NONBLOCK))  # succeeds only while a reader waits
            except OSError:
                time.sleep(0.5)

    threading.Thread(target=unblock, daemon=True).start()


GENERATED = ["empty", "blank", "binary", "latin1", "huge", "alias_bomb", "directory", "dangling_symlink", "fifo"]
YAML_ONLY = {"alias_bomb"}


def _run_timed(argv: list[str]) -> tuple[int, float]:
    start = time.perf_counter()
    code = run(argv)
    return code, time.perf_counter() - start


@pytest.mark.parametrize("kind", GENERATED)
def test_generated_bad_trajectory(kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path, line, fragment = _make(kind, tmp_path, "bad.yaml")
    before = _digest(path)
    code, seconds = _run_timed(["validate", str(path), "--propose", str(tmp_path / "proposals")])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert seconds < QUICK_S
    _assert_clean(captured.out, captured.err)
    message = _assert_one_located(captured.out + captured.err, path, line, fragment)
    assert "expected" in message or kind in ("directory", "dangling_symlink")
    assert os.path.lexists(path) and (kind != "fifo" or stat.S_ISFIFO(os.lstat(path).st_mode))
    assert not (tmp_path / "proposals").exists()
    assert _digest(path) == before


@pytest.mark.parametrize("kind", GENERATED)
def test_generated_bad_robot(kind: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path, line, fragment = _make(kind, tmp_path, "robot.yaml")
    code, seconds = _run_timed(["robot", "show", "--robot", str(path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert seconds < QUICK_S
    assert captured.out == ""
    _assert_clean(captured.out, captured.err)
    assert len(captured.err.splitlines()) == 1, captured.err
    _assert_one_located(captured.err, path, line, fragment)


@pytest.mark.parametrize("kind", [k for k in GENERATED if k not in YAML_ONLY])
def test_generated_bad_joint_log(kind: str, tmp_path: Path) -> None:
    path, line, fragment = _make(kind, tmp_path, "log.csv")
    if kind in ("empty", "blank"):
        fragment = "empty joint log"
    start = time.perf_counter()
    with pytest.raises(InputError) as info:
        read_joint_log(path)
    assert time.perf_counter() - start < QUICK_S
    error = info.value
    assert _same_file(error.file or "", path)
    assert error.line == line
    assert fragment in error.message
    assert "\n" not in str(error)


def test_deep_nesting_is_bounded(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "deep.yaml"
    path.write_text("version: 1\nstart: " + "[" * 200 + "]" * 200 + "\n")
    code, seconds = _run_timed(["robot", "show", "--robot", str(path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert seconds < QUICK_S
    _assert_clean(captured.out, captured.err)
    assert "nesting deeper than 64 levels" in captured.err


def test_control_character_gives_one_located_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "robot.yaml"
    path.write_text("version: 1\n\x1fname: bad\n")
    code = run(["robot", "show", "--robot", str(path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert len(captured.err.splitlines()) == 1, captured.err
    _assert_one_located(captured.err, path, 2, "control characters are not allowed")


def test_deep_nesting_names_the_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "deep.yaml"
    path.write_text("version: 1\nstart: " + "[" * 200 + "]" * 200 + "\n")
    run(["robot", "show", "--robot", str(path)])
    captured = capsys.readouterr()
    assert captured.err.startswith(f"{path}:2: nesting deeper than 64 levels")


# --- robot files: robot show --robot FILE, validate --robot FILE, robot urdf --------------------


@pytest.mark.parametrize("case", _params(ROBOT_CASES))
def test_bad_robot_show_exits_2_with_one_stderr_line(case: Case, capsys: pytest.CaptureFixture[str]) -> None:
    before = _digest(case.path)
    code = run(["robot", "show", "--robot", str(case.path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert captured.out == ""
    _assert_clean(captured.out, captured.err)
    assert len(captured.err.splitlines()) == 1, captured.err
    _assert_one_located(captured.err, case.file, case.line, case.fragment)
    assert _digest(case.path) == before


@pytest.mark.parametrize("case", _params(ROBOT_CASES))
def test_validate_with_a_bad_robot(case: Case, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    programme = tmp_path / "good.yaml"
    programme.write_text(GOOD_TRAJECTORY)
    out = tmp_path / "r.xml"
    code = run(
        [
            "validate",
            str(programme),
            "--robot",
            str(case.path),
            "--format",
            "junit",
            "-o",
            str(out),
            "--propose",
            str(tmp_path / "p"),
        ]
    )
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    assert len(captured.err.splitlines()) == 1, captured.err
    _assert_one_located(captured.err, case.file, case.line, case.fragment)
    assert not (tmp_path / "p").exists() and not out.exists()


@pytest.mark.parametrize("case", ROBOT_CASES[:4], ids=lambda c: c.id)
def test_bad_robot_writes_no_urdf(case: Case, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "robot.urdf"
    out.write_text("previous\n")
    code = run(["robot", "urdf", "--robot", str(case.path), "-o", str(out)])
    capsys.readouterr()
    assert code == ExitCode.ERROR
    assert out.read_text() == "previous\n"
    assert [p.name for p in tmp_path.iterdir()] == ["robot.urdf"]


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["validate", "{good}", "--robot", "hexa2"], "unknown robot 'hexa2'"),
        (["robot", "show", "--robot", "hexa2"], "unknown robot 'hexa2'"),
        (["robot", "show", "--robot", "missing/robot.yaml"], "no such robot file"),
        (["validate", "{good}", "--lock", "height"], "unknown axis 'height'"),
        (["validate", "{missing}"], "no such trajectory file"),
        (["validate", "{folder}/*.nothing"], "no file matches"),
    ],
)
def test_bad_command_line_references(
    argv: list[str], fragment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    good = tmp_path / "good.yaml"
    good.write_text(GOOD_TRAJECTORY)
    names = {"good": str(good), "missing": str(tmp_path / "missing.yaml"), "folder": str(tmp_path)}
    code = run([a.format(**names) for a in argv])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    located = [line for line in (captured.out + captured.err).splitlines() if fragment in line]
    assert len(located) == 1, captured.out + captured.err


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [  # an audit's cases: computed on before (exit 1, or exit 0 and a map of NaN)
        (["inspect", "--pose", "0", "0", "400", "0", "0", "nan", "--units", "mm,deg"], "--pose: expected finite"),
        (["inspect", "--pose", "0", "0", "400", "0", "0", "1e300", "--units", "mm,deg"], "1e+300 deg is absurd"),
        (["inspect", "--pose", "0", "0", "1e9", "0", "0", "0", "--units", "mm,deg"], "1e+09 mm is absurd"),
        (["escape", "--pose", "0", "0", "400", "0", "0", "1e9", "--units", "mm,deg"], "1e+09 deg is absurd"),
        (["inspect", "--poses", "{huge}", "--units", "mm,deg"], "pose: 1e+09 mm is absurd"),
        (["map", "--range", "x=nan:5", "-o", "{folder}/m.svg"], "--range x=nan:5: expected finite numbers"),
        (["map", "--range", "x=-inf:5", "-o", "{folder}/m.svg"], "--range x=-inf:5: expected finite numbers"),
        (["map", "--fix", "0,0,nan,0,0,0", "-o", "{folder}/m.svg"], "--fix: expected finite numbers"),
        (["map", "--range", "x=1e300:1e301", "-o", "{folder}/m.svg"], "absurd for a pose"),
        (["escape", "--pose", "0", "0", "0.41", "0.35", "0.35", "0", "--rate", "250"], "below the controller rate"),
    ],
)
def test_absurd_numbers_on_the_command_line_are_refused(
    argv: list[str], fragment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    huge = tmp_path / "huge.csv"
    huge.write_text("x,y,z,roll,pitch,yaw\n0,0,1e9,0,0,0\n")
    code = run([a.format(huge=huge, folder=tmp_path) for a in argv])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    located = [line for line in (captured.out + captured.err).splitlines() if fragment in line]
    assert len(located) == 1, captured.out + captured.err
    assert not (tmp_path / "m.svg").exists()  # nothing drawn


# --- joint logs: read_joint_log (and hexa-check replay when it exists) -----------------------------


@pytest.mark.parametrize("case", _params(LOG_CASES))
def test_bad_joint_log(case: Case) -> None:
    before = _digest(case.path)
    with pytest.raises(InputError) as info:
        read_joint_log(case.path)
    error = info.value
    assert error.file is not None and _same_file(error.file, case.file)
    assert error.line == case.line, str(error)
    assert case.fragment in error.message, str(error)
    assert str(error) == f"{case.path}:{case.line}: {error.message}"
    assert _digest(case.path) == before


def test_joint_log_unit_option_contradicting_the_file(tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    path.write_text(GOOD_LOG)
    assert read_joint_log(path, "deg").joints.shape == (2, 6)
    with pytest.raises(InputError, match=r"declares deg but --units says rad") as info:
        read_joint_log(path, "rad")
    assert info.value.line == 2


def test_good_joint_log_in_si(tmp_path: Path) -> None:
    path = tmp_path / "log.csv"
    path.write_text(GOOD_LOG)
    log = read_joint_log(path)
    assert log.times.tolist() == [0.0, 0.001]
    assert log.joints[0].tolist() == pytest.approx([0.17453292519943295 * k for k in range(1, 7)], abs=1e-15)
    assert log.lines.tolist() == [3, 4]


def _has_command(name: str) -> bool:
    return name in COMMANDS and importlib.util.find_spec(COMMANDS[name][0]) is not None


@pytest.mark.skipif(not _has_command("replay"), reason="hexa-check replay is not there yet")
@pytest.mark.parametrize("case", _params(LOG_CASES))
def test_bad_joint_log_through_replay(case: Case, capsys: pytest.CaptureFixture[str]) -> None:
    """replay reports a bad log like validate a bad trajectory: one ``ERROR  file:line: ...`` line."""
    before = _digest(case.path)
    code = run(["replay", str(case.path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    _assert_one_located(captured.out + captured.err, case.file, case.line, case.fragment)
    assert _digest(case.path) == before


# --- a real process: exit status, stderr, no traceback ---------------------------------------------


def test_subprocess_binary_garbage_and_bad_robot(tmp_path: Path) -> None:
    garbage = tmp_path / "garbage.yaml"
    garbage.write_bytes(os.urandom(4096) + b"\x00")
    robot = next(c for c in ROBOT_CASES if c.id == "nan_arm")
    env = {**os.environ, "NO_COLOR": "1"}
    env.pop("HEXA_CHECK_DEBUG", None)
    for argv, located, line in (
        (["robot", "show", "--robot", str(robot.path)], robot.path, robot.line),
        (["robot", "show", "--robot", str(garbage)], garbage, 1),
    ):
        done = subprocess.run(
            [sys.executable, "-m", "hexa_check.cli.main", *argv], capture_output=True, text=True, env=env, timeout=60
        )
        assert done.returncode == ExitCode.ERROR
        assert done.stdout == ""
        assert done.stderr.count("\n") == 1
        assert done.stderr.startswith(f"{located}:{line}: ")
        _assert_clean(done.stdout, done.stderr)


# --- known bugs: absurd values that crash or pass (see the reply to issue 7) -----------------------


def _programme(tmp_path: Path, segment: str, name: str = "absurd.yaml") -> Path:
    path = tmp_path / name
    path.write_text(GOOD_TRAJECTORY.replace("  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}", segment))
    return path


def test_absurdly_slow_speed_is_an_input_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _programme(tmp_path, "  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 1.0e-300}")
    code = run(["validate", str(path)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    _assert_clean(captured.out, captured.err)
    _assert_one_located(captured.out + captured.err, path, 6, "speed")


def test_ruckig_failure_in_a_stop_is_not_an_internal_error(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    poses = "[[0, 0, 420, 0, 0, 0], [30, 0, 420, 0, 0, 0], [0, 0, 420, 0, 0, 0]]"
    segment = f"  - samples: {{times: [0, 0.0004, 0.0008], poses: {poses}}}\n  - dwell: 0.1"
    path = _programme(tmp_path, segment)
    code = run(["validate", str(path)])
    captured = capsys.readouterr()
    assert code in (ExitCode.FINDINGS, ExitCode.ERROR)
    _assert_clean(captured.out, captured.err)


def test_one_day_dwell_is_bounded(tmp_path: Path) -> None:
    path = _programme(tmp_path, "  - dwell: 86400")
    limit = "import resource; resource.setrlimit(resource.RLIMIT_AS, (1536 * 2**20, 1536 * 2**20))"
    code = f"{limit}; from hexa_check.cli.main import main; main(['validate', {str(path)!r}])"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == ExitCode.ERROR
    _assert_clean(done.stdout, done.stderr)
    assert f"{path}:6: " in done.stdout + done.stderr


def test_a_programme_may_ask_for_path_stops(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """``stop_model: path`` is a stop model like the others now (it was refused before issue 13)."""
    path = tmp_path / "path_model.yaml"
    path.write_text(GOOD_TRAJECTORY + "stop_model: path\n")
    code = run(["validate", str(path), "--format", "json"])
    captured = capsys.readouterr()
    assert code in (ExitCode.SAFE, ExitCode.FINDINGS), captured.err
    assert "path" in json.loads(captured.out)["trajectories"][0]["stop_models"]


def test_a_yaml_trajectory_over_8_mib_points_to_csv_samples(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """YAML costs about 6 us per number: 9 MiB is refused at once, with the way out (a CSV sample file)."""
    path = tmp_path / "long.yaml"
    with path.open("wb") as handle:  # sparse: the size check must not read it
        handle.write(b"version: 1\n")
        handle.truncate(9 * 2**20)
    code, seconds = _run_timed(["validate", str(path)])
    assert code == ExitCode.ERROR and seconds < QUICK_S
    err = capsys.readouterr().err.strip()
    assert err == (
        f"{path}: trajectory file is 9.0 MiB of YAML, expected at most 8 MiB "
        "(long sample lists belong in a CSV file: samples: {file: poses.csv})"
    )


def test_a_folder_given_as_the_samples_csv_is_named_a_folder(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "adir").mkdir()
    traj = tmp_path / "t.yaml"
    traj.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\nstart: [0, 0, 420, 0, 0, 0]\nsegments:\n"
        "  - samples: {file: adir}\n"
    )
    assert run(["validate", str(traj)]) == ExitCode.ERROR
    captured = capsys.readouterr()
    _assert_clean(captured.out, captured.err)
    assert captured.err.startswith(f"{traj}:6: segments[0].samples.file: 'adir' is a folder, expected a CSV file")
