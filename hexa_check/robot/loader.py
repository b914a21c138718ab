"""Robot files: YAML with declared units, validated, turned into a frozen SI :class:`Robot`.

Schema (version 1), lengths and angles in the file's ``units``; see ``robot/builtin/hexa.yaml``
for a complete example and README.md, "Robot files", for every key.
"""

from __future__ import annotations

import difflib
import hashlib
import math
from dataclasses import replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.robot.fields import MAX_AXIS_LIMITS_SI as MAX_AXIS_LIMITS_SI
from hexa_check.robot.fields import MAX_REACTION_S as MAX_REACTION_S
from hexa_check.robot.fields import MIN_THRESHOLD_PER_ROD as MIN_THRESHOLD_PER_ROD
from hexa_check.robot.fields import _axis_limits as _axis_limits
from hexa_check.robot.fields import _frozen as _frozen
from hexa_check.robot.fields import _half_angle as _half_angle
from hexa_check.robot.fields import _reaction_time as _reaction_time
from hexa_check.robot.fields import _ros_names as _ros_names  # re-exported: shared with the 6-UPS and 6-PUS loaders
from hexa_check.robot.fields import _stop_models as _stop_models
from hexa_check.robot.fields import _supervision as _supervision
from hexa_check.robot.fields import _zero_tiny as _zero_tiny
from hexa_check.robot.fields import check_thresholds_plausible as check_thresholds_plausible
from hexa_check.robot.fields import controller_block, document_units, dynamics_block, home_and_tool
from hexa_check.robot.model import ARCHITECTURES, Dynamics, Geometry, Robot
from hexa_check.robot.servo import parse_servo
from hexa_check.safe_text import token
from hexa_check.units import Units
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS  # the one list
from hexa_check.yaml_source import (
    LocatedDict,
    as_vector,
    check_keys,
    get_number,
    line_of,
    load_yaml,
    load_yaml_text,
    require_mapping,
)

BUILTIN_ROBOTS = ("hexa", "hexapod", "linear_hexa")
_CACHE: dict[str, Robot] = {}


def load_robot(name_or_path: str | Path) -> Robot:
    """A built-in robot by name (``"hexa"``) or a robot file by path."""
    key = str(name_or_path)
    cache_key = key if key in BUILTIN_ROBOTS else _file_key(key)
    if cache_key in _CACHE:
        if key not in BUILTIN_ROBOTS:
            from hexa_check.input_files import note_input

            note_input(key)  # read before in this process: still an input of this run
        return _CACHE[cache_key]
    if key in BUILTIN_ROBOTS:
        text = resources.files("hexa_check.robot.builtin").joinpath(f"{key}.yaml").read_text("utf-8")
        robot = parse_robot(load_yaml_text(text, f"builtin:{key}", "robot file"), f"builtin:{key}")
        robot = replace(robot, sha256=hashlib.sha256(text.encode("utf-8")).hexdigest())
    else:
        path = Path(key)
        if not path.exists() and not key.endswith((".yaml", ".yml")) and "/" not in key:
            raise InputError(
                f"unknown robot {key!r}: expected a built-in name ({', '.join(BUILTIN_ROBOTS)}) "
                "or the path of a robot file"
            )
        robot = parse_robot(load_yaml(path, "robot file"), str(path))
        robot = replace(robot, sha256=_file_digest(path))
    _CACHE[cache_key] = robot
    return robot


def _file_digest(path: Path) -> str:
    """SHA-256 of the robot file just parsed (read once more, within the YAML size bound)."""
    from hexa_check.yaml_source import MAX_YAML_BYTES

    digest = hashlib.sha256()
    try:
        with path.open("rb") as handle:
            digest.update(handle.read(MAX_YAML_BYTES + 1))
    except OSError as exc:
        raise InputError(f"cannot read robot file: {exc.strerror}", path) from None
    return digest.hexdigest()


def _file_key(path: str) -> str:
    """A cache key naming the file itself (not its spelling from some working folder) and its version."""
    import os

    try:
        info = os.stat(path)
    except OSError:
        return f"missing:{os.path.abspath(path)}"
    return f"{info.st_dev}:{info.st_ino}:{info.st_mtime_ns}:{info.st_size}"


def parse_robot(doc: Any, file: str) -> Robot:
    """Validate a loaded robot document and build the SI :class:`Robot`."""
    doc = require_mapping(doc, "robot file", file, 1)
    architecture = _architecture(doc, file)
    if architecture == "6-UPS":
        from hexa_check.robot.ups_loader import parse_ups_robot

        return parse_ups_robot(doc, file)
    if architecture == "6-PUS":
        from hexa_check.robot.pus_loader import parse_pus_robot

        return parse_pus_robot(doc, file)
    check_keys(
        doc,
        "robot",
        required=["version", "name", "units", "geometry", "elbow_branch", "home", "limits", "actuators"],
        optional=["architecture", "description", "source", "controller", "supervision", "dynamics", "tool", "ros"],
    )
    units = document_units(doc, file)
    geometry = _geometry(doc, units, file)
    home, tool = home_and_tool(doc, units, file)
    limits = require_mapping(doc["limits"], "limits", file, line_of(doc, "limits"))
    check_keys(limits, "limits", required=["active_joint", "universal_cone", "spherical_cone"])
    joint_limits = _joint_limits(limits, units, file)
    universal = _half_angle(limits, "universal_cone", units, file)
    spherical = _half_angle(limits, "spherical_cone", units, file)
    actuators = require_mapping(doc["actuators"], "actuators", file, line_of(doc, "actuators"))
    check_keys(actuators, "actuators", required=["motion", "braking"], optional=["torque", "servo"])
    motion = _axis_limits(actuators, "motion", units, file)
    braking = _axis_limits(actuators, "braking", units, file)
    controller, rate_hz = controller_block(doc, file)
    stop_models = _stop_models(controller, file)
    stop, release, lin_speed, ang_speed, locks = _supervision(doc, units, file)
    check_thresholds_plausible(float(np.min(geometry.rod_lengths)), "rods", units, stop, release, file, doc)
    reaction = _reaction_time(doc, rate_hz, file)
    robot = Robot(
        name=str(doc["name"]),
        source=str(doc.get("source", "")),
        file=file,
        geometry=geometry,
        home_pose=_frozen(home),
        joint_limits=_frozen(joint_limits),
        universal_cone_axes=_frozen(np.zeros((6, 3))),
        universal_cone_half_angle=universal,
        spherical_cone_axes=_frozen(np.zeros((6, 3))),
        spherical_cone_half_angle=spherical,
        motion_limits=motion,
        braking_limits=braking,
        rate_hz=rate_hz,
        stop_threshold_m=stop,
        release_threshold_m=release,
        escape_linear_speed=lin_speed,
        escape_angular_speed=ang_speed,
        escape_locks=locks,
        description=str(doc.get("description", "")),
        dynamics=_dynamics(doc, actuators, units, file),
        servo=parse_servo(actuators, units.length_to_m, file),
        line_of={k: v for k, v in doc.key_lines.items()},
        stop_models=stop_models,
        reaction_time_s=reaction,
        tool=_frozen(tool),
        **_ros_names(doc, file),
    )
    return _with_cone_axes_from_home(robot, doc, file)


def _architecture(doc: LocatedDict, file: str) -> str:
    """``architecture`` (optional): one of ARCHITECTURES, default 6-RUS (the Hexa)."""
    value = doc.get("architecture", "6-RUS")
    if value not in ARCHITECTURES:
        hint = difflib.get_close_matches(str(value).upper(), ARCHITECTURES, n=1)
        suggestion = f"; did you mean {hint[0]!r}?" if hint else ""
        raise InputError(
            f"architecture: unknown {token(value)}, expected one of {', '.join(ARCHITECTURES)}{suggestion}",
            file,
            line_of(doc, "architecture"),
        )
    return str(value)


def _geometry(doc: LocatedDict, units: Units, file: str) -> Geometry:
    geo = require_mapping(doc["geometry"], "geometry", file, line_of(doc, "geometry"))
    branch = doc["elbow_branch"]
    if branch not in (1, -1) or isinstance(branch, bool):
        raise InputError(
            f"elbow_branch: expected 1 or -1 (the sign in q = atan2(Q,P) +- acos(...)), got {token(branch)}",
            file,
            line_of(doc, "elbow_branch"),
        )
    k = units.length_to_m
    if "legs" in geo:
        check_keys(geo, "geometry", required=["legs"])
        legs = geo["legs"]
        if not isinstance(legs, list) or len(legs) != 6:
            raise InputError("geometry.legs: expected a list of 6 legs", file, line_of(geo, "legs"))
        A, U, E1, c, arm, rod = [], [], [], [], [], []
        for i, leg in enumerate(legs):
            leg = require_mapping(leg, f"legs[{i}]", file, line_of(legs, i))
            check_keys(
                leg,
                f"legs[{i}]",
                required=["base_joint", "drive_axis", "arm_zero", "arm_length", "rod_length", "platform_joint"],
            )
            A.append(
                np.array(as_vector(leg["base_joint"], 3, f"legs[{i}].base_joint", file, line_of(leg, "base_joint"))) * k
            )
            U.append(_unit(leg, "drive_axis", i, file))
            E1.append(_unit(leg, "arm_zero", i, file))
            c.append(
                np.array(
                    as_vector(
                        leg["platform_joint"], 3, f"legs[{i}].platform_joint", file, line_of(leg, "platform_joint")
                    )
                )
                * k
            )
            arm.append(get_number(leg, "arm_length", f"legs[{i}]", minimum=0, strict_min=True) * k)
            rod.append(get_number(leg, "rod_length", f"legs[{i}]", minimum=0, strict_min=True) * k)
            if abs(float(U[-1] @ E1[-1])) > 1e-6:
                raise InputError(
                    f"legs[{i}].arm_zero: expected a direction perpendicular to drive_axis "
                    f"(cosine {float(U[-1] @ E1[-1]):.3g})",
                    file,
                    line_of(leg, "arm_zero"),
                )
            E1[-1] = E1[-1] - (E1[-1] @ U[-1]) * U[-1]
            E1[-1] /= np.linalg.norm(E1[-1])
        base, axes, zero, plat = map(np.array, (A, U, E1, c))
        arms, rods = np.array(arm), np.array(rod)
    elif "paired_layout" in geo:
        check_keys(geo, "geometry", required=["paired_layout", "arm_length", "rod_length"])
        base, axes, zero, plat = _paired_layout(geo, units, file)
        arms = np.full(6, get_number(geo, "arm_length", "geometry", minimum=0, strict_min=True) * k)
        rods = np.full(6, get_number(geo, "rod_length", "geometry", minimum=0, strict_min=True) * k)
    else:
        raise InputError("geometry: expected either 'legs' (six legs) or 'paired_layout'", file, geo.line)
    normal = np.cross(axes, zero)
    return Geometry(
        base_joints=_frozen(base),
        drive_axes=_frozen(axes),
        arm_zero=_frozen(zero),
        arm_normal=_frozen(normal),
        arm_lengths=_frozen(arms),
        rod_lengths=_frozen(rods),
        platform_joints=_frozen(plat),
        elbow_branch=float(branch),
    )


def _unit(leg: LocatedDict, key: str, i: int, file: str) -> np.ndarray:
    vector = np.array(as_vector(leg[key], 3, f"legs[{i}].{key}", file, line_of(leg, key)))
    norm = float(np.linalg.norm(vector))
    if norm < 1e-9:
        raise InputError(f"legs[{i}].{key}: expected a non-zero direction", file, line_of(leg, key))
    return vector / norm


def _paired_layout(geo: LocatedDict, units: Units, file: str) -> tuple[np.ndarray, ...]:
    """Three drive pairs on the sides of a triangle; platform pairs likewise, rotated.

    Pair k sits at angle first_pair_angle + 120 k; its drive axis is tangential (clockwise seen
    from +z), its arm at q = 0 points radially outwards and e2 = +z, so q > 0 swings the arm
    towards the platform. Each base joint connects to the nearest platform joint at the home
    layout (z ignored), which must pair them one to one.
    """
    layout = require_mapping(geo["paired_layout"], "paired_layout", file, line_of(geo, "paired_layout"))
    check_keys(
        layout,
        "paired_layout",
        required=["base_radius", "base_pair_spacing", "platform_radius", "platform_pair_spacing", "platform_rotation"],
        optional=["first_pair_angle"],
    )
    k, r = units.length_to_m, units.angle_to_rad
    rb = get_number(layout, "base_radius", "paired_layout", minimum=0, strict_min=True) * k
    db = get_number(layout, "base_pair_spacing", "paired_layout", minimum=0) * k
    rp = get_number(layout, "platform_radius", "paired_layout", minimum=0, strict_min=True) * k
    dp = get_number(layout, "platform_pair_spacing", "paired_layout", minimum=0) * k
    rot = get_number(layout, "platform_rotation", "paired_layout") * r
    first = get_number(layout, "first_pair_angle", "paired_layout", default=-90.0 / 180.0 * math.pi / r) * r
    base, axes, zero, plat = [], [], [], []
    z_hat = np.array([0.0, 0.0, 1.0])
    for pair in range(3):
        angle = first + 2.0 * math.pi * pair / 3.0
        radial = np.array([math.cos(angle), math.sin(angle), 0.0])
        tangent = np.cross(radial, z_hat)
        for side in (-1.0, 1.0):
            base.append(rb * radial + side * 0.5 * db * tangent)
            axes.append(tangent)
            zero.append(radial)
        p_angle = angle + rot
        p_radial = np.array([math.cos(p_angle), math.sin(p_angle), 0.0])
        p_tangent = np.cross(p_radial, z_hat)
        for side in (-1.0, 1.0):
            plat.append(rp * p_radial + side * 0.5 * dp * p_tangent)
    base_a, plat_a = np.array(base), np.array(plat)
    distance = np.linalg.norm(base_a[:, None, :2] - plat_a[None, :, :2], axis=-1)
    order = np.argmin(distance, axis=1)
    if len(set(order.tolist())) != 6:
        raise InputError(
            "paired_layout: base and platform joints do not pair one to one by nearness; "
            "give the six legs explicitly under geometry.legs",
            file,
            layout.line,
        )
    return tuple(_zero_tiny(x) for x in (base_a, np.array(axes), np.array(zero), plat_a[order]))


def _joint_limits(limits: LocatedDict, units: Units, file: str) -> np.ndarray:
    value = limits["active_joint"]
    line = line_of(limits, "active_joint")
    if isinstance(value, list) and len(value) == 2 and not isinstance(value[0], list):
        pairs = [as_vector(value, 2, "limits.active_joint", file, line)] * 6
    elif isinstance(value, list) and len(value) == 6:
        pairs = [as_vector(v, 2, f"limits.active_joint[{i}]", file, line_of(value, i)) for i, v in enumerate(value)]
    else:
        raise InputError("limits.active_joint: expected [min, max] or six [min, max] pairs", file, line)
    out = np.array(pairs) * units.angle_to_rad
    if np.any(out[:, 0] >= out[:, 1]) or np.any(np.abs(out) > math.pi + 1e-12):
        raise InputError("limits.active_joint: expected min < max, both within [-180, 180] deg", file, line)
    return out


#: joint velocity [rad/s], acceleration [rad/s^2], jerk [rad/s^3] beyond these are absurd (the Hexa:
#: 3.1, 31, 1047) and overflow the timing maths (1e300 did)
def _dynamics(doc: LocatedDict, actuators: LocatedDict, units: Units, file: str) -> Dynamics | None:
    """``dynamics`` (platform, arm, rod, payload) and ``actuators.torque`` [N m] (robot/fields.py)."""
    return dynamics_block(doc, actuators, units, file)


def _with_cone_axes_from_home(robot: Robot, doc: LocatedDict, file: str) -> Robot:
    """Passive-joint cone axes: the rod directions at the home pose (arm and platform frames)."""
    from dataclasses import replace

    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import arm_frames, solve_legs
    from hexa_check.kinematics.rotation import rpy_to_matrix

    legs = solve_legs(robot, robot.home_pose)
    if legs.status[0] != kernels.STATUS_OK:
        raise InputError(
            "home: the home pose is not reachable by every leg (or is a leg singularity); "
            "expected a pose inside the workspace",
            file,
            line_of(doc, "home"),
        )
    x_arm, y_arm, z_arm = arm_frames(robot, legs.elbows)
    s = legs.rods[0]
    universal = np.stack([np.sum(s * x_arm[0], -1), np.sum(s * y_arm[0], -1), np.sum(s * z_arm[0], -1)], -1)
    spherical = s @ rpy_to_matrix(robot.home_pose[3:])
    q = legs.joints[0]
    if np.any(q < robot.joint_limits[:, 0]) or np.any(q > robot.joint_limits[:, 1]):
        raise InputError(
            f"home: active joints at the home pose ({np.degrees(q).round(1).tolist()} deg) "
            "are outside limits.active_joint",
            file,
            line_of(doc, "home"),
        )
    return replace(robot, universal_cone_axes=_frozen(universal), spherical_cone_axes=_frozen(spherical))
