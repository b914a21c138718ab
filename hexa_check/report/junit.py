"""JUnit XML: one test case per trajectory, a <failure> per unsafe one, an <error> per bad file."""

from __future__ import annotations

from collections.abc import Sequence
from xml.sax.saxutils import escape, quoteattr

from hexa_check.results import Status, TrajectoryResult


def _properties(result: TrajectoryResult) -> list[str]:
    """The policy as <properties> of the test case: what the gate checked, and any warning."""
    if result.policy is None:
        return []
    policy = result.policy
    values: list[tuple[str, object]] = [
        ("policy", policy.summary()),
        ("robot", policy.robot_file),
        ("robot_sha256", policy.robot_sha256),
        ("rate_hz", f"{policy.rate_hz:g}"),
        ("stop_threshold_m", f"{policy.stop_threshold_m:g}"),
        ("release_threshold_m", f"{policy.release_threshold_m:g}"),
        ("margin_m", f"{policy.margin_m:g}"),
        ("stop_models", "+".join(policy.stop_models)),
        ("reaction_time_s", f"{policy.reaction_time_s:g}"),
        ("config_file", policy.config_file or ""),
        *(("warning", w) for w in policy.warnings),
    ]
    rows = [f"        <property name={quoteattr(k)} value={quoteattr(str(v))}/>" for k, v in values]
    return ["      <properties>", *rows, "      </properties>"]


def wall_time_s(result: TrajectoryResult) -> float:
    """The wall time spent on ``result`` [s]: the sum of its stages (0 for a file that did not load)."""
    return float(sum(result.seconds.values()))


def render_junit(results: Sequence[TrajectoryResult]) -> str:
    """The JUnit XML text; ``time`` attributes are each trajectory's wall time [s] (the suite's: their sum)."""
    failures = sum(r.status == Status.UNSAFE for r in results)
    errors = sum(r.status == Status.ERROR for r in results)
    total = sum(wall_time_s(r) for r in results)
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<testsuites name="hexa-check" tests="{len(results)}" failures="{failures}" errors="{errors}" '
        f'time="{total:.3f}">',
        f'  <testsuite name="hexa-check validate" tests="{len(results)}" failures="{failures}" '
        f'errors="{errors}" time="{total:.3f}">',
    ]
    for result in results:
        name = quoteattr(result.file)
        lines.append(f'    <testcase classname="hexa-check" name={name} file={name} time="{wall_time_s(result):.3f}">')
        lines += _properties(result)
        if result.status == Status.UNSAFE:
            first = result.findings[0]
            summary = f"{len(result.findings)} unsafe segment(s); first at line {first.line}: {first.cause}"
            body = "\n".join(
                f"{f.file or result.file}:{f.line}{f.label}: {f.cause}: {f.start_s:.3f}-{f.end_s:.3f} s: {f.message}"
                f"{f.models_text}"
                for f in result.findings
            )
            lines.append(f'      <failure message={quoteattr(summary)} type="unsafe">{escape(body)}</failure>')
        elif result.status == Status.ERROR:
            lines.append(f'      <error message={quoteattr(result.error or "error")} type="input"/>')
        lines.append("    </testcase>")
    lines += ["  </testsuite>", "</testsuites>", ""]
    return "\n".join(lines)
