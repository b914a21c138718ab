"""hexa_check.heap: the command line's memory settings (small pages for numpy's arrays, one
malloc arena), each in a fresh interpreter, as the console script starts."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LINUX = sys.platform.startswith("linux")


def _python(code: str, **env: str) -> list[str]:
    clean = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT, env={**clean, **env}
    )
    return done.stdout.split()


HUGE = "from numpy._core.multiarray import _get_madvise_hugepage; print(_get_madvise_hugepage())"


def test_numpy_gets_small_pages_unless_the_user_chose() -> None:
    before = _python("import numpy; " + HUGE)
    tuned = _python("from hexa_check.heap import tune_process_memory; print(*tune_process_memory()); " + HUGE)
    assert tuned == ["True", str(LINUX), "False"]
    # the user's choice is kept, and numpy imported first cannot be changed any more
    assert _python("from hexa_check.heap import prefer_small_pages; print(prefer_small_pages()); " + HUGE,
                   NUMPY_MADVISE_HUGEPAGE="1") == ["False", "True"]  # fmt: skip
    late = _python("import numpy; from hexa_check.heap import prefer_small_pages; print(prefer_small_pages()); " + HUGE)
    assert late == ["False", *before]


def test_the_command_line_sets_them_before_numpy_is_imported(tmp_path: Path) -> None:
    """The console script's run() applies them first: numpy, imported by the check, has small pages."""
    out = tmp_path / "out.json"
    code = (
        "from hexa_check.cli.main import run; "
        f"code = run(['validate', 'trajectories/pick_place_safe.yaml', '--format', 'json', '-o', r'{out}']); "
        "print(int(code)); " + HUGE
    )
    assert _python(code)[-2:] == ["0", "False"]
    assert out.stat().st_size > 0
