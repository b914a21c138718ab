"""JSON report (versioned, SI units, never coloured)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

from hexa_check.report.json_text import json_text
from hexa_check.results import Finding, Status, TrajectoryResult
from hexa_check.version import __version__

FORMAT_VERSION = 1

#: the keys of every trajectory entry besides file, status, error and line (null when not evaluated)
TRAJECTORY_KEYS = (
    "name", "robot", "robot_sha256", "samples", "rate_hz", "duration_s", "index_min", "index_min_s",
    "stop_threshold_m", "release_threshold_m", "stop_model", "stop_models", "certified", "certified_margin_m",
    "segments", "kind", "policy",
)  # fmt: skip


def _num(value: float | None) -> float | None:
    if value is None or not math.isfinite(value):
        return None
    return float(value)


def _pose(pose: Any) -> list[float | None] | None:
    return None if pose is None else [_num(float(v)) for v in pose]


def finding_json(finding: Finding) -> dict[str, Any]:
    """One unsafe segment as JSON."""
    return {
        "start_s": finding.start_s,
        "end_s": finding.end_s,
        "start_pose": _pose(finding.start_pose),
        "cause": finding.cause,
        "index_min": _num(finding.index_min),
        "index_min_s": _num(finding.index_min_s),
        "stop_index_min": _num(finding.stop_index_min),
        "stop_index_min_from_s": _num(finding.stop_index_min_from_s),
        "latest_safe_trip_s": _num(finding.latest_safe_trip_s),
        "latest_safe_stop_time_s": _num(finding.latest_safe_stop_time_s),
        "latest_safe_stop_distance_m": _num(finding.latest_safe_stop_distance_m),
        "threshold_m": finding.threshold_m,
        "line": finding.line,
        "step_name": finding.step_name,
        "lines": list(finding.lines),
        "message": finding.message,
        "stop_models": list(finding.stop_models),
        **({"line_file": finding.file} if finding.file is not None else {}),
    }


def trajectory_json(result: TrajectoryResult) -> dict[str, Any]:
    """One trajectory's verdict as JSON."""
    out: dict[str, Any] = {"file": result.file, "status": result.status}
    out["error"] = result.error  # (null unless status is "error": every entry has the same keys)
    out["line"] = result.error_line
    if result.status == Status.ERROR:
        if result.error_file is not None:
            out["line_file"] = result.error_file  # the error's line is in this file, not the trajectory
        out.update(dict.fromkeys(TRAJECTORY_KEYS))
        out.update({"name": result.name, "samples": 0, "stop_models": [], "segments": [], "kind": result.kind})
        return out
    out.update(
        {
            "name": result.name,
            "robot": result.robot,
            "robot_sha256": result.robot_sha256,
            "samples": result.samples,
            "rate_hz": result.rate_hz,
            "duration_s": result.duration_s,
            "index_min": _num(result.index_min),
            "index_min_s": _num(result.index_min_s),
            "stop_threshold_m": result.stop_threshold_m,
            "release_threshold_m": result.release_threshold_m,
            "stop_model": result.stop_model,
            "stop_models": list(result.stop_models),
            "certified": result.certified,
            "certified_margin_m": _num(result.certified_margin_m),
            "segments": [_segment(result, n) for n in range(len(result.findings))],
        }
    )
    out["kind"] = result.kind
    out["policy"] = result.policy.as_json() if result.policy is not None else None
    if result.certificate_assumption is not None:
        out["certificate_assumption"] = result.certificate_assumption
    if result.kind in ("simulate", "replay"):
        out.update(physics_json(result))
    if result.torques is not None:
        out["torques"] = result.torques
    if result.events:
        out["events"] = [event.as_json() for event in result.events]
    if result.proposal_file is not None:
        out["proposal_file"] = result.proposal_file
        out["proposal_status"] = result.proposal_status
    return out


def physics_json(result: TrajectoryResult) -> dict[str, Any]:
    """Backend fields of a simulate or replay result: ``backend``, ``tracking_error_max_m``,
    ``loop_closure_error_max_m``, ``torque_max_nm`` (6 or None), and with MuJoCo the ``physics``
    details (joint tracking, saturation, the realised stop next to the kinematic one)."""
    physics: dict[str, Any] = dict(result.physics or {})
    out: dict[str, Any] = {"backend": result.backend}
    for key in ("tracking_error_max_m", "loop_closure_error_max_m", "torque_max_nm"):
        out[key] = physics.pop(key, None)
    if result.backend != "kinematic":
        out["physics"] = physics
    return out


def _segment(result: TrajectoryResult, n: int) -> dict[str, Any]:
    out = finding_json(result.findings[n])
    escape = result.escapes[n] if n < len(result.escapes) else None
    proposal = result.proposals[n] if n < len(result.proposals) else None
    out["escape"] = escape.as_json() if escape is not None else None
    out["proposal"] = proposal.as_json() if proposal is not None else None
    return out


def summary_json(results: Sequence[TrajectoryResult]) -> dict[str, Any]:
    """Counts and the gate's exit code, as the summary line says them."""
    from hexa_check.gate import exit_code

    return {
        "trajectories": len(results),
        "safe": sum(r.status == "safe" for r in results),
        "unsafe": sum(r.status == "unsafe" for r in results),
        "error": sum(r.status == "error" for r in results),
        "findings": sum(len(r.findings) for r in results),
        "exit_code": int(exit_code(r.status for r in results)),
    }


def report_json(results: Sequence[TrajectoryResult]) -> dict[str, Any]:
    """The whole report as a JSON-ready dict (its JSON Schema: hexa_check.report.report_schema)."""
    return {
        "format_version": FORMAT_VERSION,
        "tool": {"name": "hexa-check", "version": __version__},
        "units": {"length": "m", "angle": "rad", "time": "s"},
        "summary": summary_json(results),
        "trajectories": [trajectory_json(r) for r in results],
    }


def render_json(results: Sequence[TrajectoryResult]) -> str:
    """The JSON report text."""
    return json_text(report_json(results))
