"""``--quiet`` terminal output: one ``file:line: ...`` line per finding or bad file, then the summary."""

from __future__ import annotations

from collections.abc import Sequence

from hexa_check.report.core import summary_line
from hexa_check.results import TrajectoryResult


def render_quiet(results: Sequence[TrajectoryResult]) -> str:
    """Nothing for a safe trajectory within the robot's policy; a line per policy warning (a check
    weaker than the robot's, say, even on a safe trajectory), per finding and per input error;
    the summary line."""
    lines = []
    for result in results:
        if result.status == "error":
            lines.append(result.error or f"{result.file}: error")
        if result.policy is not None:
            lines.extend(f"{result.file}: warning: {w}" for w in result.policy.warnings)
        for f in result.findings:
            models = f.models_text
            lines.append(
                f"{f.file or result.file}:{f.line}{f.label}: {f.cause}: {f.start_s:.3f}-{f.end_s:.3f} s: "
                f"{f.message}{models}"
            )
    lines.append(summary_line(results))
    return "".join(line + "\n" for line in lines)
