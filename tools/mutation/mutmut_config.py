"""mutmut 2 hooks for ``make mutation`` (copied into the scratch copy that mutmut mutates).

Each mutated module runs only the tests that target it (``SELECTIONS``); the numba-compiled
braking kernels run with NUMBA_DISABLE_JIT=1, so a mutant of their Python source is what runs.
Decorator lines (``@njit(cache=True, ...)``) are skipped: their mutants change how a kernel is
compiled, not what it computes. A test command exits 1 on any failure (pytest's 2 for a
collection error would otherwise count as a surviving mutant in mutmut 2), and is cut off after
``PER_MUTANT_S`` (mutmut's own timeout is ten times the baseline of all selections together).
"""

from __future__ import annotations

PER_MUTANT_S = 90  #: a mutant whose tests run longer hangs (e.g. a loop that never ends): killed
PYTEST = f"timeout --foreground -k 5 {PER_MUTANT_S} python -m pytest -x -q -p no:cacheprovider -p no:randomly"

SELECTIONS: dict[str, tuple[bool, str]] = {
    # module: (run without the JIT, pytest arguments)
    "hexa_check/gate.py": (False, "tests/test_gate.py -k test_gate_"),
    "hexa_check/findings.py": (False, "tests/test_findings.py -k test_findings_"),
    "hexa_check/runs.py": (False, "tests/test_runs.py tests/test_findings.py -k test_findings_"),
    "hexa_check/braking/screen.py": (
        False,
        "tests/test_screen.py -k test_screen_ "
        "tests/test_braking.py::test_screen_equals_exhaustive_on_shipped",
    ),
    "hexa_check/index/measure.py": (False, "tests/test_measure.py -k test_measure_ tests/test_index.py"),
    "hexa_check/braking/closed_form.py": (True, "tests/test_braking.py tests/test_closed_form.py -k closed_form"),
}


def _tests(filename: str) -> str:
    no_jit, selection = SELECTIONS[filename]
    env = "env NUMBA_DISABLE_JIT=1 " if no_jit else ""
    return f"{env}{PYTEST} {selection} >/dev/null 2>&1"


def command(filename: str) -> str:
    """The test command for mutants of ``filename`` (mutmut splits it with shlex, no shell)."""
    return f"sh -c '{_tests(filename)} || exit 1'"


def default_command() -> str:
    """Every selection in one command: mutmut times it once as the baseline (timeouts are 10x)."""
    return "sh -c '(" + " && ".join(_tests(name) for name in SELECTIONS) + ") || exit 1'"


def pre_mutation(context) -> None:  # type: ignore[no-untyped-def]
    """Skip decorator and pragma lines; pick the module's tests."""
    line = context.current_source_line.strip()
    if line.startswith("@") or "pragma: no mutate" in line:
        context.skip = True
        return
    context.config.test_command = command(context.filename)
