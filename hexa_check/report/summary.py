"""The one-line summary of a run, shared by the terminal and HTML reports and the CLI."""

from __future__ import annotations

from collections.abc import Sequence

from hexa_check.results import Status, TrajectoryResult


def summary_line(results: Sequence[TrajectoryResult]) -> str:
    """'3 trajectories: 1 safe, 1 unsafe (2 findings), 1 error'."""
    safe = sum(r.status == Status.SAFE for r in results)
    unsafe = sum(r.status == Status.UNSAFE for r in results)
    errors = sum(r.status == Status.ERROR for r in results)
    findings = sum(len(r.findings) for r in results)
    noun = "trajectory" if len(results) == 1 else "trajectories"
    return (
        f"{len(results)} {noun}: {safe} safe, {unsafe} unsafe ({findings} finding{'s' if findings != 1 else ''}), "
        f"{errors} error{'s' if errors != 1 else ''}"
    )
