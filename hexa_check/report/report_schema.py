"""The JSON Schema (draft 2020-12) of the JSON report (``hexa-check schema --report``)."""

from __future__ import annotations

from typing import Any

from hexa_check.findings import CAUSES
from hexa_check.report.json_report import FORMAT_VERSION, TRAJECTORY_KEYS

REPORT_SCHEMA_ID = f"urn:hexa-check:report:{FORMAT_VERSION}"

_NUMBER_OR_NULL = {"type": ["number", "null"]}
_STRING_OR_NULL = {"type": ["string", "null"]}
_POSE = {"type": ["array", "null"], "items": _NUMBER_OR_NULL, "minItems": 6, "maxItems": 6}


def _object(properties: dict[str, Any], required: list[str] | None = None, extra: bool = False) -> dict[str, Any]:
    return {
        "type": "object",
        "properties": properties,
        "required": list(properties) if required is None else required,
        "additionalProperties": extra,
    }


def _segment() -> dict[str, Any]:
    properties: dict[str, Any] = {
        "start_s": {"type": "number", "description": "first unsafe sample [s]"},
        "end_s": {"type": "number", "description": "last unsafe sample [s]"},
        "start_pose": {**_POSE, "description": "pose at start_s [m, rad]"},
        "cause": {"enum": list(CAUSES)},
        "index_min": {**_NUMBER_OR_NULL, "description": "lowest I on the path in the segment [m]"},
        "index_min_s": _NUMBER_OR_NULL,
        "stop_index_min": {**_NUMBER_OR_NULL, "description": "lowest I a stop started in the segment reaches [m]"},
        "stop_index_min_from_s": _NUMBER_OR_NULL,
        "latest_safe_trip_s": {**_NUMBER_OR_NULL, "description": "last sample before whose stop stays clear [s]"},
        "latest_safe_stop_time_s": _NUMBER_OR_NULL,
        "latest_safe_stop_distance_m": _NUMBER_OR_NULL,
        "threshold_m": {"type": "number", "description": "stop threshold plus the file's margin [m]"},
        "line": {"type": "integer", "minimum": 0},
        "step_name": {**_STRING_OR_NULL, "description": "the name: of the step at line"},
        "lines": {"type": "array", "items": {"type": "integer"}},
        "message": {"type": "string"},
        "stop_models": {"type": "array", "items": {"type": "string"}},
        "line_file": {"type": "string", "description": "the file of line when not the trajectory (a CSV)"},
        "escape": {"type": ["object", "null"]},
        "proposal": {
            "oneOf": [
                {"type": "null"},
                _object({"kind": {"type": "string"}, "file": _STRING_OR_NULL, "summary": {"type": "string"}}),
            ]
        },
    }
    return _object(properties, required=[k for k in properties if k != "line_file"])


def _policy() -> dict[str, Any]:
    properties: dict[str, Any] = {
        "robot": {"type": "string"},
        "robot_name": {"type": "string"},
        "robot_sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
        "rate_hz": {"type": "number"},
        "robot_rate_hz": {"type": "number"},
        "stop_threshold_m": {"type": "number"},
        "release_threshold_m": {"type": "number"},
        "margin_m": {"type": "number"},
        "stop_models": {"type": "array", "items": {"enum": ["independent", "phase", "path"]}},
        "reaction_time_s": {"type": "number"},
        "reaction_samples": {"type": "integer"},
        "exhaustive": {"type": "boolean"},
        "config_file": _STRING_OR_NULL,
        "sources": {"type": "object", "additionalProperties": {"type": "string"}},
        "warnings": {"type": "array", "items": {"type": "string"}},
    }
    schema = _object(properties, extra=True)  # (with a tool: pose_frame and tool)
    return {"oneOf": [{"type": "null"}, schema]}


def _trajectory() -> dict[str, Any]:
    properties: dict[str, Any] = {
        "file": {"type": "string"},
        "status": {"enum": ["safe", "unsafe", "error"]},
        "error": {**_STRING_OR_NULL, "description": "file:line: message, for status error"},
        "line": {"type": ["integer", "null"], "description": "the error's line"},
        "line_file": {"type": "string", "description": "the file of the error's line when not the trajectory"},
        "name": {"type": "string"},
        "robot": {**_STRING_OR_NULL, "description": "the robot file's path, or builtin:NAME"},
        "robot_sha256": _STRING_OR_NULL,
        "samples": {"type": "integer", "minimum": 0},
        "rate_hz": _NUMBER_OR_NULL,
        "duration_s": _NUMBER_OR_NULL,
        "index_min": {**_NUMBER_OR_NULL, "description": "lowest I on the path [m]"},
        "index_min_s": _NUMBER_OR_NULL,
        "stop_threshold_m": _NUMBER_OR_NULL,
        "release_threshold_m": _NUMBER_OR_NULL,
        "stop_model": _STRING_OR_NULL,
        "stop_models": {"type": "array", "items": {"type": "string"}},
        "certified": {"type": ["boolean", "null"]},
        "certified_margin_m": _NUMBER_OR_NULL,
        "certificate_assumption": {"type": "string", "description": "what the certificate assumes (replay)"},
        "segments": {"type": "array", "items": {"$ref": "#/$defs/segment"}},
        "kind": {"enum": ["validate", "simulate", "replay"]},
        "policy": {"$ref": "#/$defs/policy"},
        # simulate and replay; torques with masses; proposals with --propose
        "backend": {"type": "string"},
        "tracking_error_max_m": _NUMBER_OR_NULL,
        "loop_closure_error_max_m": _NUMBER_OR_NULL,
        "torque_max_nm": {"type": ["array", "null"], "items": _NUMBER_OR_NULL},
        "physics": {"type": "object"},
        "torques": {"type": "object"},
        "events": {"type": "array", "items": {"type": "object"}},
        "proposal_file": {"type": "string"},
        "proposal_status": _STRING_OR_NULL,
    }
    required = ["file", "status", "error", "line", *TRAJECTORY_KEYS]
    return _object(properties, required=required)


def report_schema() -> dict[str, Any]:
    """The schema of ``--format json`` (format_version 1)."""
    count = {"type": "integer", "minimum": 0}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": REPORT_SCHEMA_ID,
        "title": "hexa-check JSON report",
        "description": "validate, simulate and replay --format json; every value SI (m, rad, s).",
        **_object(
            {
                "format_version": {"const": FORMAT_VERSION},
                "tool": _object({"name": {"const": "hexa-check"}, "version": {"type": "string"}}),
                "units": _object({"length": {"const": "m"}, "angle": {"const": "rad"}, "time": {"const": "s"}}),
                "summary": _object(
                    {
                        "trajectories": count,
                        "safe": count,
                        "unsafe": count,
                        "error": count,
                        "findings": count,
                        "exit_code": {"enum": [0, 1, 2]},
                    }
                ),
                "trajectories": {"type": "array", "items": {"$ref": "#/$defs/trajectory"}},
            }
        ),
        "$defs": {"trajectory": _trajectory(), "segment": _segment(), "policy": _policy()},
    }
