"""GitHub Actions workflow commands: one ::error annotation per finding or bad file."""

from __future__ import annotations

from collections.abc import Sequence

from hexa_check.results import Status, TrajectoryResult


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def render_github(results: Sequence[TrajectoryResult]) -> str:
    """Annotation lines, e.g. ``::error file=traj.yaml,line=7,title=index::I falls to ...``."""
    out = []
    for result in results:
        file = _escape_property(result.file)
        if result.status == Status.ERROR:
            at = file if result.error_file is None else _escape_property(result.error_file)
            line = f",line={result.error_line}" if result.error_line else ""
            out.append(f"::error file={at}{line},title=hexa-check input error::{_escape_data(result.error or '')}")
        if result.policy is not None:
            policy = result.policy
            out.append(f"::notice file={file},title=hexa-check policy::{_escape_data(policy.summary())}")
            for warning in policy.warnings:
                out.append(f"::warning file={file},title=hexa-check policy weakened::{_escape_data(warning)}")
        for f in result.findings:
            title = _escape_property(f"hexa-check {f.cause}")
            named = f"{f.step_name}: " if f.step_name else ""
            text = _escape_data(f"{named}{f.start_s:.3f}-{f.end_s:.3f} s: {f.message}{f.models_text}")
            where = file if f.file is None else _escape_property(f.file)
            out.append(f"::error file={where},line={f.line},title={title}::{text}")
    return "".join(line + "\n" for line in out)
