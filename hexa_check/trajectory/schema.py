"""JSON Schema (draft 2020-12) of trajectory format version 1, built from ``spec.py``.

It describes the keys, types, enums and bounds the loader accepts. What a schema cannot say is
checked by the loader only, and named in the descriptions: numbers must be finite (YAML
``.nan``/``.inf``), sample times strictly increasing with one pose per time, the first sample
at the pose the previous segment ends at, a speed-timed move must move, robot and CSV files
must exist, and the unit mix-up heuristic on ``start`` (see ``loader._check_unit_hints``).
"""

from __future__ import annotations

from typing import Any

from hexa_check.robot.loader import BUILTIN_ROBOTS
from hexa_check.trajectory import spec

SCHEMA_ID = f"urn:hexa-check:trajectory:{spec.FORMAT_VERSION}"
LOADER_ONLY_CHECKS = (
    "Checked by the loader only: finite numbers; sample times strictly increasing, one pose per "
    "time; the first sample at the pose the previous segment ends at; a move timed by speed must "
    "translate, by angular_speed must rotate; the robot file and CSV files must exist; a start z "
    "that looks like metres under units.length mm/cm (or millimetres under m) is rejected."
)


def _number(description: str, **bounds: float) -> dict[str, Any]:
    return {"type": "number", "description": description, **bounds}


def _text(description: str) -> dict[str, Any]:
    return {"type": "string", "description": description}


def _requires(*keys: str) -> dict[str, Any]:
    return {"required": list(keys)}


#: a duration, or a speed and/or an angular_speed (never both kinds). Written as anyOf plus a rule on
#: ``duration`` rather than a oneOf: editors then name the key that is missing or not allowed
#: ("speed: not allowed with duration") instead of "matches more than one / none of the schemas".
_TIMING: dict[str, Any] = {
    "anyOf": [_requires("duration"), _requires("speed"), _requires("angular_speed")],
    "dependentSchemas": {"duration": {"properties": {"speed": False, "angular_speed": False}}},
}

_KIND_TEXT = {
    "linear": "Straight move to a pose.",
    "dwell": "Hold the current pose.",
    "samples": "Explicit timed poses.",
    "joint": "Joint move to joint positions (angles; leg lengths or slider positions on 6-UPS/6-PUS robots).",
    "ptp": "Joint move to a pose.",
    "circular": "Arc through a via point to a pose.",
    "ros": "A ROS 2 trajectory file.",
}


def _joint_def(to: dict[str, Any], description: str) -> dict[str, Any]:
    """A ``joint`` or ``ptp`` item (keys ``spec.JOINT_KEYS``)."""
    return {
        "type": "object",
        "description": f"{description} Timing: a duration, or a speed and/or an angular_speed.",
        "properties": {
            "to": to,
            "speed": _number(
                "Fraction of the motion limits (velocity times speed, acceleration speed^2, jerk speed^3).",
                exclusiveMinimum=0,
                maximum=1,
            ),
            "angular_speed": _number("Joint speed cap [file angle unit / s].", exclusiveMinimum=0),
            "duration": {"$ref": "#/$defs/duration"},
            "name": _text("Label of the move, used in reports."),
        },
        "required": ["to"],
        "additionalProperties": False,
        **_TIMING,
    }


def _defs() -> dict[str, Any]:
    duration = _number(
        "Duration [s], finite, > 0 and at most one day.", exclusiveMinimum=0, maximum=spec.MAX_DURATION_S
    )
    free_axes = {
        axis: _number(
            f"Allowed deviation of {axis} [{'file length unit' if axis in spec.LENGTH_AXES else 'file angle unit'}].",
            minimum=0,
        )
        for axis in spec.AXES
    }
    return {
        "pose": {
            "type": "array",
            "description": "[x, y, z, roll, pitch, yaw] in the file's units (finite numbers).",
            "items": {"type": "number"},
            "minItems": 6,
            "maxItems": 6,
        },
        "duration": duration,
        "segment": {
            # one object with the kinds as its only allowed keys, not a oneOf of one-key objects: an
            # editor then says which key is not allowed (and completes the kinds) and checks the
            # body against that kind alone, instead of "matches none of the schemas"
            "type": "object",
            "description": (
                f"One segment: a mapping with exactly one key naming its kind ({', '.join(spec.SEGMENT_KINDS)})."
            ),
            "properties": {
                kind: {"$ref": f"#/$defs/{kind}", "description": _KIND_TEXT[kind]} for kind in spec.SEGMENT_KINDS
            },
            "additionalProperties": False,
            "minProperties": 1,
            "maxProperties": 1,
        },
        "ros": {
            "type": "object",
            "description": (
                "A ROS 2 trajectory_msgs/JointTrajectory or MultiDOFJointTrajectory (or a moveit_msgs/"
                "RobotTrajectory holding one) as YAML, as 'ros2 topic echo --once' prints it; read as timed "
                "poses (joint positions by direct kinematics). Its first point must be where the previous "
                "segment ends."
            ),
            "properties": {
                "file": {
                    "type": "string",
                    "description": "The ROS YAML file (relative: to this file).",
                    "pattern": r"\S",
                },
                "name": _text("Label of the segment."),
            },
            "required": ["file"],
            "additionalProperties": False,
        },
        "circular": {
            "type": "object",
            "description": (
                "Arc from the current position through via's position to 'to' (the three positions distinct "
                "and not on one line); the orientation by slerp from the current one to 'to''s (via's "
                "orientation is not used). Timing as a linear move: a duration, or a speed along the arc "
                "and/or an angular_speed."
            ),
            "properties": {
                "via": {"$ref": "#/$defs/pose"},
                "to": {"$ref": "#/$defs/pose"},
                "speed": _number("Path speed along the arc [file length unit / s].", exclusiveMinimum=0),
                "duration": {"$ref": "#/$defs/duration"},
                "angular_speed": _number("Angular speed [file angle unit / s].", exclusiveMinimum=0),
                "name": _text("Label of the move, used in reports."),
            },
            "required": ["via", "to"],
            "additionalProperties": False,
            **_TIMING,
        },
        "joint": _joint_def(
            {
                "type": "array",
                "description": (
                    "Target joint positions [q1 .. q6], inside the joint limits: angles in the file's angle unit "
                    "on a 6-RUS Hexa; on a robot with prismatic actuators (6-UPS hexapods: leg lengths, 6-PUS "
                    "linear Hexas: slider positions) lengths in the file's length unit, and angular_speed is "
                    "not allowed there."
                ),
                "items": {"type": "number"},
                "minItems": 6,
                "maxItems": 6,
            },
            "Synchronised jerk-limited joint move (every joint on a straight line in joint space) to 'to'.",
        ),
        "ptp": _joint_def(
            {"$ref": "#/$defs/pose"},
            "Joint move to the pose 'to' (its joint angles by inverse kinematics); the platform path is "
            "whatever the joints give.",
        ),
        "linear": {
            "type": "object",
            "description": (
                "Straight move from the current pose to 'to'. Timing: a duration, or a speed and/or an "
                "angular_speed (with both, the move takes the longer time). A move timed by speed only "
                "must translate, by angular_speed only must rotate."
            ),
            "properties": {
                "to": {"$ref": "#/$defs/pose"},
                "speed": _number("Path speed of the position [file length unit / s].", exclusiveMinimum=0),
                "duration": {"$ref": "#/$defs/duration"},
                "angular_speed": _number("Angular speed [file angle unit / s].", exclusiveMinimum=0),
                "free": {
                    "type": "object",
                    "description": "Per-axis tolerance an adjustment may move the target by.",
                    "properties": free_axes,
                    "additionalProperties": False,
                },
                "name": _text("Label of the move, used in reports."),
                "blend": _number(
                    "Round the corner into the next linear move: it starts when this one is this far from "
                    "its target and the two motions add up [file length unit]; at most half of either move.",
                    minimum=0,
                ),
            },
            "required": ["to"],
            "additionalProperties": False,
            **_TIMING,
        },
        "dwell": {
            "description": "Hold the current pose for a duration [s], or {duration, name}.",
            "oneOf": [
                {"$ref": "#/$defs/duration"},
                {
                    "type": "object",
                    "properties": {"duration": {"$ref": "#/$defs/duration"}, "name": _text("Label of the dwell.")},
                    "required": ["duration"],
                    "additionalProperties": False,
                },
            ],
        },
        "samples": {
            "type": "object",
            "description": (
                "Timed poses, inline (times and poses, one pose per time, times strictly increasing, "
                f"at least {spec.MIN_SAMPLES}) or from a CSV file with header '{spec.CSV_HEADER}' (path "
                "relative to the trajectory file). The first pose must be where the previous segment ends."
            ),
            "properties": {
                "times": {
                    "type": "array",
                    "description": "Sample times [s] from the segment start.",
                    "items": _number("Time [s].", minimum=0, maximum=spec.MAX_DURATION_S),
                    "minItems": spec.MIN_SAMPLES,
                },
                "poses": {
                    "type": "array",
                    "description": "One pose per time, in the file's units.",
                    "items": {"$ref": "#/$defs/pose"},
                    "minItems": spec.MIN_SAMPLES,
                },
                "file": {"type": "string", "description": "CSV file of samples.", "pattern": r"\S"},
                "name": _text("Label of the samples segment."),
            },
            "additionalProperties": False,
            "oneOf": [
                {"required": ["times", "poses"], "not": _requires("file")},
                {"required": ["file"], "not": {"anyOf": [_requires("times"), _requires("poses")]}},
            ],
        },
    }


def json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of a trajectory file, as a plain dict."""
    builtins = list(BUILTIN_ROBOTS)
    properties: dict[str, Any] = {
        "version": {"const": spec.FORMAT_VERSION, "description": "Trajectory format version."},
        "robot": {
            "type": "string",
            "description": (
                f"A built-in robot ({', '.join(builtins)}) or a robot file ending in .yaml/.yml; "
                "a relative path is resolved from the trajectory file's folder."
            ),
            "anyOf": [{"enum": builtins}, {"pattern": r"\.(yaml|yml)$"}],
        },
        "units": {
            "type": "object",
            "description": "Units of every length and angle in this file (times are seconds).",
            "properties": {
                "length": {"enum": list(spec.LENGTH_UNITS), "description": "Length unit."},
                "angle": {"enum": list(spec.ANGLE_UNITS), "description": "Angle unit."},
            },
            "required": ["length", "angle"],
            "additionalProperties": False,
        },
        "name": _text("Name of the trajectory (default: the file name without extension)."),
        "description": _text("Free text."),
        "rate": _number(
            "Controller rate override [Hz] (default: the robot's).", minimum=spec.RATE_MIN_HZ, maximum=spec.RATE_MAX_HZ
        ),
        "start": {"$ref": "#/$defs/pose", "description": "Start pose, in the file's units."},
        "segments": {
            "type": "array",
            "description": "The moves, in order; each starts where the previous one ends.",
            "items": {"$ref": "#/$defs/segment"},
            "minItems": 1,
        },
        "stop_model": {"enum": list(spec.STOP_MODELS), "description": "How a braking stop is modelled."},
        "lock": {
            "type": "array",
            "description": "Pose axes locked during an escape (at most five).",
            "items": {"enum": list(spec.AXES)},
            "uniqueItems": True,
            "maxItems": len(spec.AXES) - 1,
        },
        "margin": _number("Index margin [file length unit].", minimum=0),
        "$schema": _text("This schema's path or URL, for editors (hexa-check does not read it)."),
        "tool": {
            "$ref": "#/$defs/pose",
            "description": (
                "TCP offset from the platform frame [x, y, z, roll, pitch, yaw] in the file's units, "
                "overriding the robot file's 'tool'; every pose in this file is then a TCP pose."
            ),
        },
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": SCHEMA_ID,
        "title": f"hexa-check trajectory file, format {spec.FORMAT_VERSION}",
        "description": f"Trajectory for hexa-check; lengths and angles in 'units', times in s. {LOADER_ONLY_CHECKS}",
        "type": "object",
        "properties": properties,
        "required": list(spec.TOP_REQUIRED),
        "additionalProperties": False,
        "$defs": _defs(),
    }
