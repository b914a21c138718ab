"""``make mutation``: mutmut 2 on a scratch copy of the repository, then the kill rate.

mutmut 2 rewrites the file it mutates in place, so it runs in a copy (``--workdir``, default a
new temporary folder): the work tree, its ``__pycache__`` and the numba kernel cache are never
touched (NUMBA_CACHE_DIR points into the copy, PYTHONDONTWRITEBYTECODE is set). Usage::

    python tools/mutation/run.py                      # the six modules of docs/mutation.md, 2 jobs
    python tools/mutation/run.py --paths hexa_check/gate.py --max-minutes 5

Prints killed / survived / timeout / skipped, the kill rate (killed, timed out or slow, over tested),
and writes every surviving mutant's diff to ``<workdir>/survivors.txt``.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

from mutmut_config import SELECTIONS, default_command  # noqa: E402

COPIED = ("hexa_check", "tests", "trajectories", "pyproject.toml")


def prepare(workdir: Path) -> None:
    """Copy the sources and tests (no caches) and the mutmut hooks into ``workdir``."""
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
    for name in COPIED:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, workdir / name, ignore=ignore, dirs_exist_ok=True)
        elif source.exists():
            shutil.copy2(source, workdir / name)
    shutil.copy2(HERE / "mutmut_config.py", workdir / "mutmut_config.py")
    for backup in (workdir / "hexa_check").rglob("*.py.bak"):  # left by a run stopped mid-mutant
        backup.unlink()  # the sources were just copied afresh


def environment(workdir: Path) -> dict[str, str]:
    """The copy first on sys.path; caches inside the copy."""
    env = dict(os.environ)
    env["PYTHONPATH"] = str(workdir)
    env["NUMBA_CACHE_DIR"] = str(workdir / ".numba_cache")
    env["PYTHONDONTWRITEBYTECODE"] = "1"
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    env.pop("HEXA_CHECK_DEBUG", None)
    return env


STATUSES = {
    "ok_killed": "killed",
    "bad_survived": "survived",
    "bad_timeout": "timeout",
    "ok_suspicious": "suspicious",
    "skipped": "skipped",
    "untested": "untested",
}


ATTEMPTS = 8
POLL_S = 3.0


def restore(workdir: Path) -> None:
    """Put back a module that a stopped mutmut left mutated (it keeps the original as .py.bak)."""
    for backup in (workdir / "hexa_check").rglob("*.py.bak"):
        backup.replace(backup.with_suffix(""))


def counts(workdir: Path, paths: list[str]) -> dict[str, dict[str, int]]:
    """Mutant counts per module of ``paths`` and status, read from mutmut's cache (sqlite)."""
    import sqlite3

    query = (
        "SELECT SourceFile.filename, Mutant.status, COUNT(*) FROM Mutant JOIN Line ON Mutant.line = Line.id "
        "JOIN SourceFile ON Line.sourcefile = SourceFile.id GROUP BY SourceFile.filename, Mutant.status"
    )
    out: dict[str, dict[str, int]] = {}
    with sqlite3.connect(workdir / ".mutmut-cache") as db:
        for filename, status, number in db.execute(query):
            if filename not in paths:  # a module of an earlier run in the same folder
                continue
            out.setdefault(filename, dict.fromkeys(STATUSES.values(), 0))[STATUSES[status]] += number
    return out


def survivors(workdir: Path, paths: list[str]) -> list[tuple[str, int, str]]:
    """(module, line number, source line) of every surviving mutant."""
    import sqlite3

    query = (
        "SELECT SourceFile.filename, Line.line_number, Line.line FROM Mutant JOIN Line ON Mutant.line = Line.id "
        "JOIN SourceFile ON Line.sourcefile = SourceFile.id WHERE Mutant.status = 'bad_survived' "
        "ORDER BY SourceFile.filename, Line.line_number"
    )
    with sqlite3.connect(workdir / ".mutmut-cache") as db:
        return [(f, n + 1, text.strip()) for f, n, text in db.execute(query) if f in paths]


def rate(found: dict[str, int]) -> tuple[float, int]:
    """Kill rate and the number tested; killed includes timed out and "suspicious" (killed, but slowly)."""
    caught = found["killed"] + found["timeout"] + found["suspicious"]
    tested = caught + found["survived"]
    return (caught / tested if tested else 0.0), tested


def mutant_count(path: str) -> int:
    """How many mutants mutmut makes of ``path`` (to balance the jobs)."""
    from mutmut import Context, list_mutations

    source = (ROOT / path).read_text("utf-8")
    return len(list_mutations(Context(source=source, filename=path)))


def parallel(paths: list[str], jobs: int, workdir: Path, max_minutes: float) -> int:
    """Split ``paths`` into ``jobs`` groups of about as many mutants, run each in ``workdir/jobK``, merge."""
    groups: list[list[str]] = [[] for _ in range(min(jobs, len(paths)))]
    sizes = [0] * len(groups)
    mutants = {path: mutant_count(path) for path in paths}
    for path in sorted(paths, key=lambda p: -mutants[p]):
        k = sizes.index(min(sizes))
        groups[k].append(path)
        sizes[k] += mutants[path]
    children = [
        subprocess.Popen(
            [
                sys.executable,
                __file__,
                "--jobs",
                "1",
                "--max-minutes",
                str(max_minutes),
                "--workdir",
                str(workdir / f"job{k}"),
                "--paths",
                *group,
            ]
        )
        for k, group in enumerate(groups)
    ]
    codes = [child.wait() for child in children]
    per_file: dict[str, dict[str, int]] = {}
    survivors_all: list[object] = []
    minutes = 0.0
    for k in range(len(groups)):
        summary = json.loads((workdir / f"job{k}" / "summary.json").read_text("utf-8"))
        per_file.update(summary["per_file"])
        survivors_all.extend(summary["survivors"])
        minutes = max(minutes, summary["minutes"])
    total = {key: sum(f[key] for f in per_file.values()) for key in STATUSES.values()}
    score, tested = rate(total)
    merged = {"per_file": per_file, "total": total, "kill_rate": round(score, 4), "minutes": minutes}
    merged["finished"] = not any(codes)
    merged["survivors"] = survivors_all
    (workdir / "summary.json").write_text(json.dumps(merged, indent=2) + "\n", encoding="utf-8")
    caught = total["killed"] + total["timeout"] + total["suspicious"]
    print(f"all modules: kill rate {score:.1%} ({caught} of {tested}) in {minutes:.1f} min")
    print(f"summary: {workdir / 'summary.json'}; surviving mutants: {workdir}/job*/survivors.txt")
    return max(codes)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--paths", nargs="+", default=list(SELECTIONS), help="modules to mutate")
    parser.add_argument("--workdir", type=Path, default=None, help="scratch copy (default: a new temp folder)")
    parser.add_argument("--max-minutes", type=float, default=40.0, help="stop mutmut after this long")
    parser.add_argument("--jobs", type=int, default=2, help="mutmut runs in parallel, one scratch copy each")
    args = parser.parse_args(argv)
    unknown = [p for p in args.paths if p not in SELECTIONS]
    if unknown:
        parser.error(f"no test selection for {unknown}; add them to tools/mutation/mutmut_config.py")
    workdir = args.workdir or Path(tempfile.mkdtemp(prefix="hexa-mutation-"))
    workdir.mkdir(parents=True, exist_ok=True)
    if args.jobs > 1 and len(args.paths) > 1:
        return parallel(args.paths, args.jobs, workdir, args.max_minutes)
    prepare(workdir)
    env = environment(workdir)
    command = [
        sys.executable, "-m", "mutmut", "run", "--paths-to-mutate", ",".join(args.paths),
        "--runner", default_command(), "--tests-dir", "tests", "--simple-output",
    ]  # fmt: skip
    print(f"mutmut in {workdir} on {', '.join(args.paths)}", flush=True)
    start = time.perf_counter()
    deadline = start + args.max_minutes * 60
    finished = False
    for attempt in range(1, ATTEMPTS + 1):  # mutmut 2 sometimes dies mid-run; it resumes from its cache
        restore(workdir)
        log_path = workdir / "mutmut.log"
        seen = log_path.stat().st_size if log_path.exists() else 0
        with log_path.open("a") as log:  # progress lines; --no-progress checks nothing
            process = subprocess.Popen(command, cwd=workdir, env=env, stdout=log, stderr=log, start_new_session=True)
            while process.poll() is None:
                time.sleep(POLL_S)
                crashed = b"Traceback (most recent call last)" in log_path.read_bytes()[seen:]
                if crashed or time.perf_counter() > deadline:  # mutmut 2 hangs after an internal error
                    os.killpg(process.pid, signal.SIGTERM)
                    process.wait()
        if time.perf_counter() > deadline:
            restore(workdir)
            break
        restore(workdir)
        if sum(found["untested"] for found in counts(workdir, args.paths).values()) == 0:
            finished = True
            break
        print(f"mutmut stopped with mutants left (attempt {attempt} of {ATTEMPTS}); resuming", flush=True)
    minutes = (time.perf_counter() - start) / 60
    per_file = counts(workdir, args.paths)
    total = {key: sum(f[key] for f in per_file.values()) for key in STATUSES.values()}
    diffs = subprocess.run(
        [sys.executable, "-m", "mutmut", "show", "all"], cwd=workdir, env=env, capture_output=True, text=True
    ).stdout
    (workdir / "survivors.txt").write_text(diffs, encoding="utf-8")
    for module, found in sorted(per_file.items()):
        score, tested = rate(found)
        print(
            f"{module:40} {score:6.1%}  killed {found['killed']:4}  survived {found['survived']:3}  "
            f"timeout {found['timeout']:3}  skipped {found['skipped']:3}  untested {found['untested']:3}"
        )
    score, tested = rate(total)
    summary = {"per_file": per_file, "total": total, "kill_rate": round(score, 4), "minutes": round(minutes, 1)}
    summary["finished"] = finished
    summary["survivors"] = survivors(workdir, args.paths)
    (workdir / "summary.json").write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    caught = total["killed"] + total["timeout"] + total["suspicious"]
    print(
        f"kill rate {score:.1%} ({caught} of {tested} tested mutants) in {minutes:.1f} min"
        + ("" if finished else " (stopped at --max-minutes: a subset)")
    )
    print(f"surviving mutants: {workdir / 'survivors.txt'}; summary: {workdir / 'summary.json'}")
    return 0 if finished else 1


if __name__ == "__main__":
    sys.exit(main())
