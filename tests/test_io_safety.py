"""No input or output can break the gate (issue 11, "Outputs" and "Inputs").

Each test reproduces a defect of 0.1.0: a device node replaced by a report, an input overwritten,
proposals colliding, temporaries left behind, endless or blocking inputs, memory blown by a short
file, unbounded messages, file names that break a format, crashes that cost every report, a
read-only install, echoed file content. Processes that could hang or exhaust memory on the old
code run in a subprocess with a timeout and an address-space limit.
"""

from __future__ import annotations

import json
import os
import shutil
import stat
import subprocess
import sys
import threading
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import hexa_check
from hexa_check.cli.main import run
from hexa_check.errors import InputError
from hexa_check.exit_codes import ExitCode
from hexa_check.joint_log import read_joint_log

ROOT = Path(__file__).resolve().parents[1]
PACKAGE_ROOT = Path(hexa_check.__file__).resolve().parents[1]  #: the code under test (subprocesses too)
GOOD = """\
version: 1
robot: hexa
units: {length: mm, angle: deg}
start: [0, 0, 420, 0, 0, 0]
segments:
  - linear: {to: [10, 0, 420, 0, 0, 0], speed: 100}
"""
UNSAFE = ROOT / "trajectories" / "fig3_escape.yaml"  #: a shipped programme with findings and a proposal
ROBOT = ROOT / "hexa_check" / "robot" / "builtin" / "hexa.yaml"
MEMORY_LIMIT = "import resource; resource.setrlimit(resource.RLIMIT_AS, (1536 * 2**20, 1536 * 2**20))"


def _cli(argv: list[str], timeout: float = 60, cwd: Path | None = None, env: dict[str, str] | None = None):
    """hexa-check in a subprocess bounded to 1.5 GiB: (exit code, stdout, stderr); a hang is a timeout."""
    code = f"{MEMORY_LIMIT}; from hexa_check.cli.main import main; main({argv!r})"
    environ = {**os.environ, "PYTHONPATH": str(PACKAGE_ROOT), "NO_COLOR": "1", **(env or {})}
    environ.pop("HEXA_CHECK_DEBUG", None)
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, cwd=cwd, env=environ
    )
    return done.returncode, done.stdout, done.stderr


def _good(folder: Path, name: str = "good.yaml", text: str = GOOD) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


# --- outputs: devices and FIFOs are written into, never replaced ---------------------------------


def _reader(fifo: Path, sink: list[bytes]) -> threading.Thread:
    def read() -> None:
        with open(fifo, "rb") as handle:
            sink.append(handle.read())

    thread = threading.Thread(target=read, daemon=True)
    thread.start()
    return thread


def test_report_into_a_fifo_is_written_into_it_and_the_fifo_stays(tmp_path: Path) -> None:
    """0.1.0 renamed a temporary file over the FIFO: the reader got nothing, the FIFO was gone."""
    fifo = tmp_path / "report.fifo"
    os.mkfifo(fifo)
    received: list[bytes] = []
    thread = _reader(fifo, received)
    time.sleep(0.2)  # the reader has opened its end
    code = run(["validate", str(_good(tmp_path)), "--format", "json", "-o", str(fifo)])
    thread.join(10)
    assert code == ExitCode.SAFE
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert json.loads(received[0])["trajectories"][0]["status"] == "safe"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["good.yaml", "report.fifo"]


def test_report_into_a_fifo_nobody_reads_is_refused_at_once(tmp_path: Path) -> None:
    fifo = tmp_path / "nobody.fifo"
    os.mkfifo(fifo)
    code, _, err = _cli(["validate", str(_good(tmp_path)), "--format", "json", "-o", str(fifo)], timeout=60)
    assert code == ExitCode.ERROR
    assert f"{fifo}: is a FIFO (named pipe) that nobody reads, expected an output file" in err
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)


def _device(tmp_path: Path, name: str, minor: int) -> Path:
    """A character device like /dev/null (minor 3) or /dev/full (minor 7), made in tmp (root only)."""
    path = tmp_path / name
    try:
        os.mknod(path, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
    except PermissionError:
        pytest.skip("making a device node needs root")
    return path


def test_report_onto_a_null_device_keeps_the_device(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """As root, 0.1.0 replaced the device node with a regular file holding the report."""
    null = _device(tmp_path, "null", 3)
    code = run(["validate", str(_good(tmp_path)), "--format", "junit", "-o", str(null)])
    capsys.readouterr()
    assert code == ExitCode.SAFE
    assert stat.S_ISCHR(os.stat(null).st_mode)
    assert os.stat(null).st_rdev == os.makedev(1, 3)


def test_report_onto_a_full_device_is_a_clean_no_space_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    full = _device(tmp_path, "full", 7)
    code = run(["validate", str(_good(tmp_path)), "--format", "json", "-o", str(full)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert err.strip() == f"{full}: cannot write output: no space left on a character device"
    assert stat.S_ISCHR(os.stat(full).st_mode)


def test_links_to_dev_null_and_to_stdout_stay_what_they_are(tmp_path: Path) -> None:
    """``-o /dev/stdout`` replaced that link with a regular file. Tested through links made in tmp
    shaped like /dev/stdout and /dev/null, so that a failing run cannot damage the real ones."""
    stdout_link, null_link = tmp_path / "stdout", tmp_path / "null"
    stdout_link.symlink_to("/proc/self/fd/1")
    null_link.symlink_to("/dev/null")
    code, out, err = _cli(["validate", str(_good(tmp_path)), "--format", "json", "-o", str(stdout_link)])
    assert code == ExitCode.SAFE, err
    assert json.loads(out)["trajectories"][0]["status"] == "safe"
    code, out, _ = _cli(["validate", str(_good(tmp_path)), "-o", str(null_link)])
    assert code == ExitCode.SAFE and out == ""
    assert os.readlink(stdout_link) == "/proc/self/fd/1" and os.readlink(null_link) == "/dev/null"
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)


# --- outputs: never one of the run's inputs -------------------------------------------------------


def _programme_with_csv_and_robot(tmp_path: Path) -> tuple[Path, Path, Path]:
    robot = tmp_path / "robot.yaml"
    shutil.copy(ROBOT, robot)
    csv = tmp_path / "poses.csv"
    csv.write_text("t,x,y,z,roll,pitch,yaw\n0,0,0,420,0,0,0\n0.1,1,0,420,0,0,0\n0.2,2,0,420,0,0,0\n")
    text = GOOD.replace("robot: hexa", "robot: robot.yaml") + "  - samples: {file: poses.csv}\n"
    text = text.replace("[10, 0, 420, 0, 0, 0], speed: 100}", "[0, 0, 420, 0, 0, 0], speed: 100}")
    text = text.replace("  - linear: {to: [0, 0, 420, 0, 0, 0], speed: 100}\n", "  - dwell: 0.1\n")
    return _good(tmp_path, "prog.yaml", text), robot, csv


@pytest.mark.parametrize("target", ["prog", "robot", "csv", "hardlink", "symlink", "config"])
@pytest.mark.parametrize("jobs", ["1", "2"])
def test_no_output_overwrites_an_input(
    target: str, jobs: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 wrote ``-o prog.yaml`` over the trajectory; compared by inode, not by spelling."""
    prog, robot, csv = _programme_with_csv_and_robot(tmp_path)
    config = tmp_path / "hexa-check.toml"
    config.write_text("exhaustive = false\n")
    monkeypatch.chdir(tmp_path)
    other = _good(tmp_path, "other.yaml")
    paths = {"prog": prog, "robot": robot, "csv": csv, "config": config}
    if target == "hardlink":
        os.link(csv, tmp_path / "linked.csv")
        paths[target] = tmp_path / "linked.csv"
    if target == "symlink":
        (tmp_path / "alias.yaml").symlink_to(robot)
        paths[target] = tmp_path / "alias.yaml"
    before = {p: p.read_bytes() for p in (prog, robot, csv, config)}
    out = paths[target]
    code = run(["validate", str(other), "prog.yaml", "--jobs", jobs, "--format", "json", "-o", str(out)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert f"{out}: is an input of this run" in err
    assert {p: p.read_bytes() for p in before} == before


def test_html_page_names_never_overwrite_an_input(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A trajectory folder used as the HTML folder: a page named like an input is refused."""
    prog = _good(tmp_path, "index.html")  # a trajectory file named like the index page
    before = prog.read_bytes()
    code = run(["validate", str(prog), "--html", str(tmp_path)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert f"{prog}: is an input of this run" in err
    assert prog.read_bytes() == before


def test_propose_never_overwrites_a_robot_file_named_like_a_proposal(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0: ``--propose .`` wrote over ``sc.proposed.yaml``, the robot file of ``sc.yaml``."""
    robot = tmp_path / "sc.proposed.yaml"
    shutil.copy(ROBOT, robot)
    robot_before = robot.read_bytes()
    _good(tmp_path, "sc.yaml", UNSAFE.read_text("utf-8").replace("robot: hexa", "robot: sc.proposed.yaml"))
    monkeypatch.chdir(tmp_path)
    code = run(["validate", "sc.yaml", "--propose", ".", "--format", "json", "-o", "r.json"])
    capsys.readouterr()
    assert code == ExitCode.FINDINGS
    assert robot.read_bytes() == robot_before
    report = json.loads((tmp_path / "r.json").read_text())["trajectories"][0]
    written = tmp_path / "sc.proposed-2.yaml"
    assert Path(report["proposal_file"]).resolve() == written.resolve()
    assert "robot: sc.proposed.yaml" in written.read_text("utf-8")  # the robot, not itself


def test_same_stem_in_two_folders_gives_two_proposals_and_two_pages(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 wrote d1/prog.yaml's and d2/prog.yaml's proposals to one out/prog.proposed.yaml."""
    text = UNSAFE.read_text("utf-8")
    (tmp_path / "d1").mkdir()
    (tmp_path / "d2").mkdir()
    first = _good(tmp_path / "d1", "prog.yaml", text)
    second = _good(tmp_path / "d2", "prog.yaml", text.replace("0.5", "0.6", 1))
    out = tmp_path / "out"
    code = run(
        ["validate", str(first), str(second), "--propose", str(out), "--html", str(tmp_path / "html"), "--format",
         "json", "-o", str(tmp_path / "r.json")]
    )  # fmt: skip
    capsys.readouterr()
    assert code == ExitCode.FINDINGS
    listed = [t["proposal_file"] for t in json.loads((tmp_path / "r.json").read_text())["trajectories"]]
    assert listed == [str(out / "d1_prog.proposed.yaml"), str(out / "d2_prog.proposed.yaml")]
    assert sorted(p.name for p in out.iterdir()) == ["d1_prog.proposed.yaml", "d2_prog.proposed.yaml"]
    for name, source in zip(sorted(p.name for p in out.iterdir()), (first, second), strict=True):
        assert f"for {source}." in (out / name).read_text("utf-8")
    assert {"d1_prog.html", "d2_prog.html"} <= {p.name for p in (tmp_path / "html").iterdir()}


# --- outputs: temporaries and folders -------------------------------------------------------------


def test_stale_temporaries_of_our_own_naming_are_removed(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A killed run left ``.r.json.*.tmp``; only our pattern, dead pids or old files, are removed."""
    dead = tmp_path / f".r.json.{2**22 + 7}.abcd1234.tmp"  # above Linux's pid_max: never alive
    legacy_old = tmp_path / ".r.json.k3j4h5g6.tmp"  # 0.1.0's name, two hours old
    legacy_new = tmp_path / ".r.json.q1w2e3r4.tmp"  # 0.1.0's name, fresh: maybe a run under way
    live = tmp_path / f".r.json.{os.getppid()}.zxcv5678.tmp"  # a live process's
    foreign = tmp_path / ".other.json.abcd1234.tmp"  # another output's
    mine = tmp_path / ".r.json.notes.txt"  # not a temporary
    for path in (dead, legacy_old, legacy_new, live, foreign, mine):
        path.write_text("partial")
    two_hours = time.time() - 7200
    os.utime(legacy_old, (two_hours, two_hours))
    os.utime(foreign, (two_hours, two_hours))
    code = run(["validate", str(_good(tmp_path)), "--format", "json", "-o", str(tmp_path / "r.json")])
    capsys.readouterr()
    assert code == ExitCode.SAFE
    left = {p.name for p in tmp_path.iterdir()}
    assert dead.name not in left and legacy_old.name not in left
    assert {legacy_new.name, live.name, foreign.name, mine.name, "r.json", "good.yaml"} == left


def test_html_through_a_missing_folder_creates_no_stray_folder(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 made ``sub/`` on the way to ``sub/../../x`` (a shell refuses the path)."""
    work = tmp_path / "work"
    work.mkdir()
    _good(work)
    monkeypatch.chdir(work)
    code = run(["validate", "good.yaml", "--html", "sub/../../x"])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert "folder 'sub' does not exist, expected an existing path before '..'" in err
    assert sorted(p.name for p in work.iterdir()) == ["good.yaml"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["work"]


# --- inputs: endless, blocking, huge ----------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["validate", "{fifo}"], "{fifo}: is a FIFO (named pipe), expected a regular trajectory file"),
        (["validate", "/dev/zero"], "/dev/zero: is a character device, expected a regular trajectory file"),
        (["validate", "/dev/urandom"], "/dev/urandom: is a character device, expected a regular trajectory file"),
        (["replay", "{fifo}", "--units", "deg"], "{fifo}: is a FIFO (named pipe), expected a regular joint log"),
        (["inspect", "--poses", "{fifo}"], "{fifo}: is a FIFO (named pipe), expected a regular pose file"),
        (["robot", "show", "--robot", "/dev/zero"], "/dev/zero: is a character device, expected a regular robot file"),
        (["validate", "{good}", "--robot", "{fifo}"], "{fifo}: is a FIFO (named pipe), expected a regular robot file"),
    ],
)
def test_endless_and_blocking_inputs_are_refused_at_once(argv: list[str], fragment: str, tmp_path: Path) -> None:
    """0.1.0 read /dev/zero until 16 GB and waited forever on an unfed FIFO (st_size is 0 for both)."""
    fifo = tmp_path / "in.fifo"
    os.mkfifo(fifo)
    fifo_robot = tmp_path / "robot.yaml"  # robot files must end in .yaml
    os.mkfifo(fifo_robot)
    names = {"fifo": str(fifo_robot if "--robot" in argv else fifo), "good": str(_good(tmp_path))}
    start = time.perf_counter()
    code, out, err = _cli([a.format(**names) for a in argv], timeout=60)
    assert time.perf_counter() - start < 30
    assert code == ExitCode.ERROR
    assert fragment.format(**names) in out + err
    assert "internal error" not in out + err


def test_a_joint_log_faster_than_100_khz_is_refused(tmp_path: Path) -> None:
    """0.1.0 replayed a 5 KB log with 1e-12 s steps at 1e12 Hz (23 GB)."""
    path = tmp_path / "fast.csv"
    path.write_text(
        "# units: deg\nt,q1,q2,q3,q4,q5,q6\n" + "".join(f"{k * 1e-12:.3e},10,20,30,40,50,60\n" for k in range(100))
    )
    with pytest.raises(InputError) as info:
        read_joint_log(path)
    assert info.value.line == 4
    assert info.value.message == (
        "time step 1e-12 s after the previous row; expected steps of at least 1e-05 s (a log of at most 100,000 Hz)"
    )


def test_a_joint_log_with_a_byte_order_mark_is_read_like_a_samples_csv(tmp_path: Path) -> None:
    path = tmp_path / "bom.csv"
    path.write_bytes(b"\xef\xbb\xbf# units: deg\nt,q1,q2,q3,q4,q5,q6\n0,10,20,30,40,50,60\n0.001,10,20,30,40,50,61\n")
    log = read_joint_log(path)
    assert log.lines.tolist() == [3, 4]
    assert log.joints[1, 5] == pytest.approx(61 * 3.141592653589793 / 180, abs=1e-15)


LONG = GOOD.replace("speed: 100}", "duration: 100}")  #: 100 s at 1 kHz: 100,001 samples


def test_memory_budget_refuses_a_file_before_sampling_it(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 expanded a 4-line file to 5 M samples (2.9 GB) whatever the machine."""
    monkeypatch.setenv("HEXA_CHECK_MAX_MEMORY_MB", "300")  # (300 MiB - 250 MiB) / 1200 B: 43,690 samples
    path = _good(tmp_path, "long.yaml", LONG)
    start = time.perf_counter()
    code = run(["validate", str(path), str(_good(tmp_path))])
    out = capsys.readouterr().out
    assert time.perf_counter() - start < 5
    assert code == ExitCode.ERROR
    assert (
        f"{path}:6: 1e+05 samples at 1000 Hz need about 0.4 GiB; one file may use 0.3 GiB of the 0.3 GiB budget "
        "(HEXA_CHECK_MAX_MEMORY_MB): expected at most 43,690 samples (split the programme, lower --rate)"
    ) in out
    assert "SAFE   " in out  # the other file is still checked


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="two workers need two cores")
def test_memory_budget_is_shared_by_parallel_jobs(tmp_path: Path) -> None:
    """One 100k-sample file fits 420 MiB alone; two at once do not (0.1.0: three of 5 M reached 8.5 GB)."""
    env = {"HEXA_CHECK_MAX_MEMORY_MB": "420"}
    paths = [str(_good(tmp_path, f"long{k}.yaml", LONG)) for k in (1, 2)]
    code, out, err = _cli(["validate", paths[0]], env=env, timeout=120)
    assert code == ExitCode.SAFE, out + err
    code, out, err = _cli(["validate", *paths, "--jobs", "2"], env=env, timeout=120)
    assert code == ExitCode.ERROR
    assert err.count("with 2 files checked at once (--jobs) one file may use 0.2 GiB") == 2, err


# --- inputs: message lengths, names in every sink, echoed content ----------------------------------


def _aliased_name(levels: int = 9) -> str:
    """``name: [&a0 [...], &a1 [*a0 x4], ...]``: about 400 bytes, 4**9 strings once expanded."""
    items = ["&a0 [xxxxxxxxxxxxxxxxxxxxxxxx, xxxxxxxxxxxxxxxxxxxxxxxx]"]
    items += [f"&a{k} [" + ", ".join([f"*a{k - 1}"] * 4) + "]" for k in range(1, levels)]
    return "name: [" + ", ".join(items) + "]\n"


@pytest.mark.parametrize("fmt", ["terminal", "junit", "github", "json"])
def test_an_aliased_name_gives_a_bounded_error_line(
    fmt: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0: a 409-byte aliased ``name`` gave a 7.9 MB error line, in JUnit and GitHub too."""
    bad = _good(tmp_path, "alias.yaml", GOOD + _aliased_name())
    assert bad.stat().st_size < 600
    out = tmp_path / "report"
    code = run(["validate", str(bad), str(_good(tmp_path)), "--format", fmt, "-o", str(out)])
    capsys.readouterr()
    assert code == ExitCode.ERROR
    report = out.read_text("utf-8")
    assert len(report) < 6000, len(report)
    assert "name: expected a text" in report


def test_a_file_name_with_control_and_undecodable_bytes_is_safe_in_every_sink(tmp_path: Path) -> None:
    """0.1.0: a non-UTF-8 name crashed --html/--propose/JUnit; ESC[2K in a name erased the UNSAFE line."""
    folder = os.fsencode(tmp_path)
    name = b"evil\x1b[2K\x01\xff.yaml"
    with open(os.path.join(folder, name), "wb") as handle:
        handle.write(UNSAFE.read_bytes())
    path = os.fsdecode(os.path.join(folder, name))
    reports = {fmt: tmp_path / f"r.{fmt}" for fmt in ("junit", "github", "json", "terminal")}
    for fmt, out in reports.items():
        extra = ["--html", str(tmp_path / "html"), "--propose", str(tmp_path / "p")] if fmt == "junit" else []
        code, _, stderr = _cli(["validate", path, "--format", fmt, "-o", str(out), *extra], timeout=120)
        assert code == ExitCode.FINDINGS, stderr
        assert "internal error" not in stderr
    code, terminal, _ = _cli(["validate", path], timeout=120)
    assert code == ExitCode.FINDINGS
    for text in [terminal, *(out.read_text("utf-8") for out in reports.values())]:
        assert "\x1b" not in text and "\x01" not in text
    assert "evil\\x1b[2K\\x01\\xff.yaml" in terminal
    ET.parse(reports["junit"])  # parseable XML
    assert json.loads(reports["json"].read_text("utf-8"))["trajectories"][0]["status"] == "unsafe"
    github_lines = reports["github"].read_text("utf-8").splitlines()
    assert github_lines[0].startswith("::notice file=")  # the policy line, then the findings
    assert any(line.startswith("::error file=") for line in github_lines)
    assert (tmp_path / "html" / "index.html").is_file()
    assert "evil" in "".join(p.name for p in (tmp_path / "html").iterdir())
    assert len(list((tmp_path / "p").iterdir())) == 1


def test_a_robot_file_linked_to_a_system_file_echoes_no_content(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 printed a whole /etc/passwd-like file read as a robot file or a samples CSV."""
    secret = tmp_path / "passwd"
    secret.write_text("".join(f"user{k}:x:{k}:{k}:secret-{k}:/home/u{k}:/bin/sh\n" for k in range(100)))
    robot = tmp_path / "robot.yaml"
    robot.symlink_to(secret)
    code = run(["robot", "show", "--robot", str(robot)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert err.startswith(f"{robot}:")
    assert "secret-2" not in err and len(err) < 300  # at most 60 characters of it
    wide = tmp_path / "wide.csv"
    wide.write_text("t,x,y,z,roll,pitch,yaw" + ":secret" * 200 + "\n0,0,0,420,0,0,0\n")
    prog = _good(tmp_path, "prog.yaml", GOOD + "  - samples: {file: wide.csv}\n")
    code = run(["validate", str(prog)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert f"{wide}:1: header 't,x,y,z,roll,pitch,yaw:secret" in err
    assert err.count("secret") <= 8 and len(err) < 600


# --- inputs: crashes cost one file, never the run ---------------------------------------------------


def test_absurd_numbers_are_located_errors_and_the_other_files_are_reported(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0: a 400-digit integer aborted a whole batch (OverflowError); 1.797e308 in a CSV and motion
    limits of 1e300 were internal errors."""
    digits = "1" + "0" * 400
    big_int = _good(tmp_path, "big_int.yaml", GOOD.replace("speed: 100", f"speed: {digits}"))
    csv = tmp_path / "huge.csv"
    csv.write_text("t,x,y,z,roll,pitch,yaw\n0,0,0,0.42,0,0,0\n0.1,1.797e308,0,0.42,0,0,0\n")
    big_csv = _good(
        tmp_path, "big_csv.yaml", GOOD.replace("length: mm", "length: m").replace("420", "0.42")
        + "  - samples: {file: huge.csv}\n"
    )  # fmt: skip
    robot = tmp_path / "fast_robot.yaml"
    robot.write_text(ROBOT.read_text("utf-8").replace("velocity: 180,", "velocity: 1.0e+300,", 1))
    big_limit = _good(tmp_path, "big_limit.yaml", GOOD.replace("robot: hexa", "robot: fast_robot.yaml"))
    files = [big_int, big_csv, big_limit]
    out = tmp_path / "r.json"
    code = run(["validate", *map(str, files), str(_good(tmp_path)), "--format", "json", "-o", str(out)])
    capsys.readouterr()
    assert code == ExitCode.ERROR
    entries = json.loads(out.read_text())["trajectories"]
    assert [e["status"] for e in entries] == ["error", "error", "error", "safe"]
    errors = [e["error"] for e in entries[:3]]
    assert errors[0] == (
        f"{big_int}:6: segments[0].linear.speed [mm/s]: expected a finite number, got an integer of 401 digits"
    )
    assert errors[1].startswith(f"{csv}:3: segments[1].samples: 1.797e+308 m is absurd")
    assert errors[2].startswith(f"{robot}:") and "actuators.motion.velocity: 1e+300 deg/s^1 is absurd" in errors[2]
    assert not any("internal error" in e for e in errors)


def test_an_unexpected_exception_costs_only_its_own_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    import hexa_check.trajectory as trajectory_package

    real = trajectory_package.load_trajectory

    def flaky(path: str):  # type: ignore[no-untyped-def]
        if str(path).endswith("boom.yaml"):
            raise OverflowError("int too large to convert to float")
        return real(path)

    monkeypatch.setattr(trajectory_package, "load_trajectory", flaky)
    monkeypatch.delenv("HEXA_CHECK_DEBUG", raising=False)
    boom = _good(tmp_path, "boom.yaml")
    out = tmp_path / "r.json"
    code = run(["validate", str(boom), str(_good(tmp_path)), "--format", "json", "-o", str(out)])
    capsys.readouterr()
    assert code == ExitCode.ERROR
    first, second = json.loads(out.read_text())["trajectories"]
    assert first["status"] == "error" and second["status"] == "safe"
    assert first["error"].startswith(f"{boom}: internal error: OverflowError: int too large to convert to float")


# --- inputs: paths -------------------------------------------------------------------------------


def test_an_existing_file_with_glob_characters_is_taken_literally(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """0.1.0 read ``[x].yaml`` as a pattern matching ``x.yaml`` only ("no file matches")."""
    path = _good(tmp_path, "[x].yaml")
    code = run(["validate", str(path)])
    out = capsys.readouterr().out
    assert code == ExitCode.SAFE
    assert f"SAFE   {path}" in out


def test_a_csv_cell_with_an_underscore_is_reported_at_its_own_line(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """Python reads ``1_0`` as 10, NumPy refuses it: 0.1.0 blamed the first data row (line 2)."""
    rows = "".join(f"{k / 100:g},{k / 10:g},0,420,0,0,0\n" for k in range(60)).splitlines(keepends=True)
    rows[50] = rows[50].replace(",0,420,", ",1_0,420,", 1)  # file line 52 (header on line 1)
    (tmp_path / "p.csv").write_text("t,x,y,z,roll,pitch,yaw\n" + "".join(rows))
    prog = _good(tmp_path, "prog.yaml", GOOD.replace("[10, 0, 420", "[0, 0, 420") + "  - samples: {file: p.csv}\n")
    prog.write_text(prog.read_text().replace("  - linear: {to: [0, 0, 420, 0, 0, 0], speed: 100}\n", ""))
    code = run(["validate", str(prog)])
    err = capsys.readouterr().err
    assert code == ExitCode.ERROR
    assert err.strip() == f"{tmp_path / 'p.csv'}:52: y: expected a number, got '1_0'"


# --- a read-only install without HOME ----------------------------------------------------------------


def test_a_read_only_install_without_home_still_runs(tmp_path: Path) -> None:
    """0.1.0: "cannot cache function '_rotation': no locator available" from every command.

    The package is copied where numba cannot write a ``__pycache__`` (each is a plain file) and
    HOME lies under a plain file; the kernels compile once into a folder under the temp dir.
    """
    copy = tmp_path / "install"
    shutil.copytree(PACKAGE_ROOT / "hexa_check", copy / "hexa_check", ignore=shutil.ignore_patterns("__pycache__"))
    for folder in [copy / "hexa_check", *(p for p in (copy / "hexa_check").rglob("*") if p.is_dir())]:
        (folder / "__pycache__").write_text("")
    (tmp_path / "plain").write_text("")
    (tmp_path / "tmp").mkdir()
    env = {**os.environ, "PYTHONPATH": str(copy), "TMPDIR": str(tmp_path / "tmp")}
    env["HOME"] = str(tmp_path / "plain" / "home")
    env.pop("NUMBA_CACHE_DIR", None)
    env.pop("XDG_CACHE_HOME", None)
    done = subprocess.run(
        [sys.executable, "-m", "hexa_check.cli.main", "validate", str(_good(tmp_path))],
        capture_output=True, text=True, timeout=600, env=env, cwd=tmp_path,
    )  # fmt: skip
    assert done.returncode == ExitCode.SAFE, done.stderr
    assert "no locator available" not in done.stderr
    assert any((tmp_path / "tmp").glob("hexa-check-numba-*/*"))


def test_a_proposal_folder_that_cannot_be_made_is_refused_before_any_check(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """It was found file by file after the checks: the unsafe file became an ``error`` entry with
    its findings dropped, the safe one stayed (an audit's case). Now the run stops at once."""
    blocker = tmp_path / "blocker"
    blocker.write_text("a file where the folder would go\n")
    fast = Path(hexa_check.__file__).parents[1] / "trajectories" / "braking_fast_approach.yaml"
    report = tmp_path / "r.json"
    report.write_text("PRECIOUS")
    code = run(["validate", str(fast), "--propose", str(blocker / "sub"), "--format", "json", "-o", str(report)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert captured.err.splitlines() == [f"{blocker}: is not a folder, expected a folder for the output"]
    assert report.read_text() == "PRECIOUS" and blocker.read_text().startswith("a file")
