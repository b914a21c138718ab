"""Nothing lost: outputs are written whole or not at all, inputs are never changed, and two runs
writing into one reports folder at once leave it consistent.

hexa_check/atomic.py writes a temporary file in the target's folder, fsyncs it and renames it
over the target. Killing a writer midway is hard to do in a test; instead an exception is
raised inside the write (in ``write``, ``fsync`` and ``os.replace``) and the folder is checked:
the old file intact, no temporary file left.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from hexa_check import atomic
from hexa_check.atomic import write_text_atomic
from hexa_check.cli.main import run
from hexa_check.errors import InputError
from hexa_check.exit_codes import ExitCode
from hexa_check.trajectory import load_trajectory

ROOT = Path(__file__).resolve().parents[1]
SHIPPED = ROOT / "trajectories"
OLD = "the previous report\n"


def _digests(folder: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(folder.rglob("*")) if p.is_file()}


def _leftovers(folder: Path) -> list[str]:
    return [p.name for p in folder.rglob("*") if p.name.endswith(".tmp") or p.name.startswith(".")]


# --- atomic writes -------------------------------------------------------------------------------


def test_atomic_write_creates_the_folder_and_the_file(tmp_path: Path) -> None:
    target = tmp_path / "reports" / "deep" / "x.json"
    assert write_text_atomic(target, '{"a": 1}\n') == target
    assert target.read_text() == '{"a": 1}\n'
    assert oct(target.stat().st_mode & 0o777) == "0o644"
    assert _leftovers(tmp_path) == []


class PlantedError(Exception):
    """An error raised inside the write on purpose."""


@pytest.mark.parametrize("where", ["write", "fsync", "replace"])
@pytest.mark.parametrize("error", [PlantedError, KeyboardInterrupt, OSError])
def test_exception_inside_the_write_leaves_the_old_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch, where: str, error: type[BaseException]
) -> None:
    target = tmp_path / "report.json"
    target.write_text(OLD)

    def fail(*args: object, **kwargs: object) -> None:
        raise error(28, "No space left on device") if error is OSError else error("planted")

    if where == "write":
        real_fdopen = os.fdopen

        def fdopen(fd: int, mode: str = "r", *args: object, **kwargs: object):  # type: ignore[no-untyped-def]
            handle = real_fdopen(fd, mode, *args, **kwargs)  # type: ignore[call-overload]
            handle.write = fail  # a write that fails halfway (the disk fills up)
            return handle

        monkeypatch.setattr(atomic.os, "fdopen", fdopen)
    elif where == "fsync":
        monkeypatch.setattr(atomic.os, "fsync", fail)
    else:
        monkeypatch.setattr(atomic.os, "replace", fail)
    expected = InputError if error is OSError else error
    with pytest.raises(expected) as info:
        write_text_atomic(target, "a new report that must not appear half-written\n" * 1000)
    if error is OSError:
        assert str(info.value) == f"{target}: cannot write output: No space left on device"
    assert target.read_text() == OLD
    assert [p.name for p in tmp_path.iterdir()] == ["report.json"]


def test_unwritable_target_is_an_input_error(tmp_path: Path) -> None:
    (tmp_path / "report.json").mkdir()  # a folder where the report should go
    with pytest.raises(InputError, match="cannot write output"):
        write_text_atomic(tmp_path / "report.json", "x")
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    with pytest.raises(InputError, match="cannot write output"):
        write_text_atomic(blocker / "report.json", "x")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["file", "report.json"]


def test_concurrent_writers_never_interleave(tmp_path: Path) -> None:
    target = tmp_path / "report.json"
    texts = [json.dumps({"writer": k, "payload": [k] * 20_000}) for k in range(8)]
    seen: list[str] = []

    def writer(text: str) -> None:
        for _ in range(5):
            write_text_atomic(target, text)
            seen.append(target.read_text())

    threads = [threading.Thread(target=writer, args=(t,)) for t in texts]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert target.read_text() in texts
    assert all(text in texts for text in seen)  # every read saw one whole report
    assert _leftovers(tmp_path) == []


# --- failing runs leave reports alone ------------------------------------------------------------


@pytest.fixture()
def programmes(tmp_path: Path) -> Path:
    """Copies of the shipped example trajectories (one safe, three unsafe)."""
    folder = tmp_path / "programmes"
    shutil.copytree(SHIPPED, folder)
    return folder


def test_failing_render_leaves_the_existing_report(
    programmes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    from hexa_check.report import json_report

    out = tmp_path / "reports" / "x.json"
    out.parent.mkdir()
    out.write_text(OLD)

    def broken(results: object) -> str:
        raise RuntimeError("renderer bug")

    monkeypatch.setattr(json_report, "render_json", broken)
    code = run(["validate", str(programmes / "pick_place_safe.yaml"), "--format", "json", "-o", str(out)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert "internal error: RuntimeError: renderer bug" in captured.err
    assert out.read_text() == OLD
    assert _leftovers(tmp_path / "reports") == []


def test_failing_rename_leaves_the_existing_report(
    programmes: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "reports" / "x.xml"
    out.parent.mkdir()
    out.write_text(OLD)

    def full_disk(src: object, dst: object) -> None:
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(atomic.os, "replace", full_disk)
    code = run(["validate", str(programmes / "pick_place_safe.yaml"), "--format", "junit", "-o", str(out)])
    captured = capsys.readouterr()
    assert code == ExitCode.ERROR
    assert captured.err.strip().splitlines()[-1] == f"{out}: cannot write output: No space left on device"
    assert out.read_text() == OLD
    assert _leftovers(tmp_path / "reports") == []


def test_usage_error_writes_nothing(programmes: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "reports" / "x.json"
    code = run(
        [
            "validate",
            str(programmes / "fig3_escape.yaml"),
            "-o",
            str(out),
            "--lock",
            "height",
            "--propose",
            str(tmp_path / "p"),
        ]
    )
    capsys.readouterr()
    assert code == ExitCode.ERROR
    assert not out.exists() and not out.parent.exists()
    assert not (tmp_path / "p").exists()


# --- inputs never change -------------------------------------------------------------------------


def test_validate_and_propose_never_touch_the_inputs(
    programmes: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    before = _digests(programmes)
    stamps = {p.name: p.stat().st_mtime_ns for p in programmes.iterdir()}
    code = run(
        [
            "validate",
            str(programmes / "*.yaml"),
            "--format",
            "json",
            "-o",
            str(tmp_path / "r.json"),
            "--propose",
            str(tmp_path / "p"),
        ]
    )
    capsys.readouterr()
    assert code == ExitCode.FINDINGS
    assert _digests(programmes) == before
    assert {p.name: p.stat().st_mtime_ns for p in programmes.iterdir()} == stamps
    proposed = sorted(p.name for p in (tmp_path / "p").iterdir())
    assert proposed and all(name.endswith(".proposed.yaml") for name in proposed)


def test_proposals_into_the_input_folder_never_overwrite_an_input(
    programmes: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    decoy = programmes / "fig3_escape.proposed.yaml"  # an input that has a proposal's name
    shutil.copy2(programmes / "fig3_escape.yaml", decoy)
    before = _digests(programmes)
    code = run(["validate", str(programmes / "fig3_escape.yaml"), str(decoy), "--propose", str(programmes)])
    capsys.readouterr()
    assert code == ExitCode.FINDINGS
    after = _digests(programmes)
    assert {name: after[name] for name in before} == before
    new = sorted(set(after) - set(before))
    assert new and all(".proposed" in name for name in new)


# --- two runs into one reports folder at once ----------------------------------------------------


def test_two_concurrent_runs_leave_the_reports_folder_consistent(programmes: Path, tmp_path: Path) -> None:
    reports = tmp_path / "reports"
    inputs = [str(programmes / "fig3_escape.yaml"), str(programmes / "singular_crossing.yaml")]
    before = _digests(programmes)
    argv = [sys.executable, "-m", "hexa_check.cli.main", "validate", *inputs, "--format", "json",
            "-o", str(reports / "x.json"), "--propose", str(reports / "p")]  # fmt: skip
    env = {**os.environ, "NO_COLOR": "1"}
    processes = [
        subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env) for _ in range(2)
    ]
    outputs = [p.communicate(timeout=300) for p in processes]
    assert [p.returncode for p in processes] == [ExitCode.FINDINGS, ExitCode.FINDINGS], outputs
    report = json.loads((reports / "x.json").read_text("utf-8"))
    assert [Path(t["file"]).name for t in report["trajectories"]] == ["fig3_escape.yaml", "singular_crossing.yaml"]
    proposals = sorted((reports / "p").iterdir())
    assert [p.name for p in proposals] == ["fig3_escape.proposed.yaml", "singular_crossing.proposed.yaml"]
    for proposal in proposals:
        assert load_trajectory(proposal).steps  # whole, valid trajectory files
    assert _leftovers(reports) == []
    assert _digests(programmes) == before
