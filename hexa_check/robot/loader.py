"""Robot files: YAML with declared units, validated, turned into a frozen SI :class:`Robot`.

Schema (version 1), lengths and angles in the file's ``units``; see ``robot/builtin/hexa.yaml``
for a complete example and README.md, "Robot files", for every key.
"""

from __future__ import annotations

import hashlib
import math
from dataclasses import replace
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.locks import parse_locks as _parse_locks
from hexa_check.robot.model import AxisLimits, BodyInertia, Dynamics, Geometry, Robot
from hexa_check.robot.servo import parse_servo
from hexa_check.safe_text import token
from hexa_check.units import Units, make_units
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS  # the one list
from hexa_check.yaml_source import (
    LocatedDict,
    as_number,
    as_vector,
    check_keys,
    get_number,
    line_of,
    load_yaml,
    load_yaml_text,
    require_mapping,
)

BUILTIN_ROBOTS = ("hexa",)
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


def _ros_names(doc: LocatedDict, file: str) -> dict[str, Any]:
    """``ros: {joint_names: [six names], platform_joint: name}`` (both optional) as Robot fields."""
    if "ros" not in doc:
        return {}
    block = require_mapping(doc["ros"], "ros", file, line_of(doc, "ros"))
    check_keys(block, "ros", required=[], optional=["joint_names", "platform_joint"])
    out: dict[str, Any] = {}
    if "joint_names" in block:
        names = block["joint_names"]
        if not isinstance(names, list) or len(names) != 6 or not all(isinstance(n, str) and n for n in names):
            raise InputError(
                f"ros.joint_names: expected six joint names (legs 1 to 6), got {names!r}",
                file,
                line_of(block, "joint_names"),
            )
        if len(set(names)) != 6:
            raise InputError(
                "ros.joint_names: a name appears twice; expected six distinct names",
                file,
                line_of(block, "joint_names"),
            )
        out["ros_joint_names"] = tuple(names)
    if "platform_joint" in block:
        name = block["platform_joint"]
        if not isinstance(name, str) or not name:
            raise InputError(
                f"ros.platform_joint: expected a joint name, got {name!r}", file, line_of(block, "platform_joint")
            )
        out["ros_platform_joint"] = name
    return out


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
    check_keys(
        doc,
        "robot",
        required=["version", "name", "units", "geometry", "elbow_branch", "home", "limits", "actuators"],
        optional=["description", "source", "controller", "supervision", "dynamics", "tool", "ros"],
    )
    if doc["version"] != 1 or isinstance(doc["version"], bool):
        raise InputError(f"version: expected 1, got {token(doc['version'])}", file, line_of(doc, "version"))
    units_map = require_mapping(doc["units"], "units", file, line_of(doc, "units"))
    check_keys(units_map, "units", required=["length", "angle"])
    units = make_units(units_map["length"], units_map["angle"], file, units_map.line)
    geometry = _geometry(doc, units, file)
    home = np.array(units.pose_to_si(as_vector(doc["home"], 6, "home", file, line_of(doc, "home"))))
    tool = np.zeros(6)
    if "tool" in doc:
        tool = np.array(units.pose_to_si(as_vector(doc["tool"], 6, "tool", file, line_of(doc, "tool"))))
    limits = require_mapping(doc["limits"], "limits", file, line_of(doc, "limits"))
    check_keys(limits, "limits", required=["active_joint", "universal_cone", "spherical_cone"])
    joint_limits = _joint_limits(limits, units, file)
    universal = _half_angle(limits, "universal_cone", units, file)
    spherical = _half_angle(limits, "spherical_cone", units, file)
    actuators = require_mapping(doc["actuators"], "actuators", file, line_of(doc, "actuators"))
    check_keys(actuators, "actuators", required=["motion", "braking"], optional=["torque", "servo"])
    motion = _axis_limits(actuators, "motion", units, file)
    braking = _axis_limits(actuators, "braking", units, file)
    controller = require_mapping(doc.get("controller", {}), "controller", file, line_of(doc, "controller"))
    check_keys(controller, "controller", required=[], optional=["rate_hz", "stops"])
    rate_hz = get_number(controller, "rate_hz", "controller", minimum=1.0, maximum=100_000.0, default=1000.0)
    stop_models = _stop_models(controller, file)
    stop, release, lin_speed, ang_speed, locks = _supervision(doc, units, file)
    check_thresholds_plausible(geometry, units, stop, release, file, doc)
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


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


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


def _zero_tiny(array: np.ndarray) -> np.ndarray:
    """Round the 1e-17 leftovers of cos/sin at multiples of 90 deg to exact zeros."""
    return np.where(np.abs(array) < 1e-15, 0.0, array)


def _half_angle(limits: LocatedDict, key: str, units: Units, file: str) -> float:
    value = get_number(limits, key, "limits") * units.angle_to_rad
    if not 0.0 < value <= math.pi:
        raise InputError(f"limits.{key}: expected a cone half-angle in (0, 180] deg", file, line_of(limits, key))
    return value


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
MAX_AXIS_LIMITS_SI = {"velocity": 1e3, "acceleration": 1e6, "jerk": 1e9}


def _axis_limits(actuators: LocatedDict, key: str, units: Units, file: str) -> AxisLimits:
    block = require_mapping(actuators[key], f"actuators.{key}", file, line_of(actuators, key))
    check_keys(block, f"actuators.{key}", required=["velocity", "acceleration", "jerk"])
    values: list[Any] = []
    for name in ("velocity", "acceleration", "jerk"):
        raw = block[name]
        line = line_of(block, name)
        if isinstance(raw, list):
            vec = np.array(as_vector(raw, 6, f"actuators.{key}.{name}", file, line))
        else:
            vec = np.full(6, as_number(raw, f"actuators.{key}.{name}", file, line))
        if np.any(vec <= 0):
            raise InputError(f"actuators.{key}.{name}: expected positive values (angle units per s^k)", file, line)
        bound = MAX_AXIS_LIMITS_SI[name] / units.angle_to_rad
        if np.any(vec > bound):
            raise InputError(
                f"actuators.{key}.{name}: {float(vec.max()):g} {units.angle}/s^{len(values) + 1} is absurd, "
                f"expected at most {bound:.6g}",
                file,
                line,
            )
        values.append(_frozen(vec * units.angle_to_rad))
    return AxisLimits(*values)


def _supervision(doc: LocatedDict, units: Units, file: str) -> tuple[float, float, float, float, tuple[str, ...]]:
    sup = require_mapping(doc.get("supervision", {}), "supervision", file, line_of(doc, "supervision"))
    check_keys(
        sup, "supervision", required=[], optional=["stop_threshold", "release_threshold", "reaction_time_s", "escape"]
    )
    k = units.length_to_m
    stop = get_number(sup, "stop_threshold", "supervision", minimum=0, strict_min=True, default=0.029 / k) * k
    release = get_number(sup, "release_threshold", "supervision", minimum=0, strict_min=True, default=0.031 / k) * k
    if release <= stop:
        raise InputError(
            "supervision.release_threshold: expected more than stop_threshold (hysteresis)",
            file,
            line_of(sup, "release_threshold"),
        )
    esc = require_mapping(sup.get("escape", {}), "supervision.escape", file, line_of(sup, "escape"))
    check_keys(esc, "supervision.escape", required=[], optional=["linear_speed", "angular_speed", "lock"])
    lin = get_number(esc, "linear_speed", "escape", minimum=0, strict_min=True, default=0.01 / k) * k
    ang = get_number(esc, "angular_speed", "escape", minimum=0, strict_min=True, default=0.1 / units.angle_to_rad)
    raw_locks = esc.get("lock", [])
    item_lines = [line_of(raw_locks, i) for i in range(len(raw_locks))] if isinstance(raw_locks, list) else None
    locks = _parse_locks(raw_locks, file, line_of(esc, "lock"), key="supervision.escape.lock", item_lines=item_lines)
    return stop, release, lin, ang * units.angle_to_rad, locks


MAX_REACTION_S = 1.0  #: a supervisor reacting more slowly than this is a unit slip (ms written as s)
#: Thresholds below this fraction of the shortest rod are a unit slip (see README, "Robot files").
MIN_THRESHOLD_PER_ROD = 1e-3


def _stop_models(controller: LocatedDict, file: str) -> tuple[str, ...]:
    """``controller.stops``: the stop models the robot's controller may perform, all checked."""
    if "stops" not in controller:
        return ("independent",)
    value, line = controller["stops"], line_of(controller, "stops")
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list) or not value:
        raise InputError(f"controller.stops: expected a non-empty list out of {', '.join(STOP_MODELS)}", file, line)
    for i, model in enumerate(value):
        where = line_of(value, i) or line
        if not isinstance(model, str) or model not in STOP_MODELS:
            raise InputError(
                f"controller.stops[{i}]: unknown stop model {model!r}, expected one of {', '.join(STOP_MODELS)}",
                file,
                where,
            )
    return tuple(dict.fromkeys(value))


def _reaction_time(doc: LocatedDict, rate_hz: float, file: str) -> float | None:
    """``supervision.reaction_time_s`` [s] (None: one controller period, the earliest possible)."""
    sup = doc.get("supervision", {})
    if not isinstance(sup, LocatedDict) or "reaction_time_s" not in sup:
        return None
    return get_number(sup, "reaction_time_s", "supervision", minimum=0.0, maximum=MAX_REACTION_S)


def check_thresholds_plausible(
    geometry: Geometry, units: Units, stop_m: float, release_m: float, file: str, doc: LocatedDict
) -> None:
    """Refuse index thresholds too small for the robot's size: a unit slip, not a policy.

    I is a length that scales with the robot (docs/domain.md): the built-in Hexa has I = 0.059 m at
    home with 0.4 m rods, so a threshold below 1/1000 of the shortest rod (0.4 mm there) would
    let the platform within a hair of the singular set, and is what a metre figure copied into
    a millimetre file gives (0.029 mm = 29 um).
    """
    floor_m = MIN_THRESHOLD_PER_ROD * float(np.min(geometry.rod_lengths))
    sup = doc.get("supervision", {})
    k = units.length_to_m
    rod_m = float(np.min(geometry.rod_lengths))
    for key, value in (("stop_threshold", stop_m), ("release_threshold", release_m)):
        line = line_of(sup, key) if isinstance(sup, LocatedDict) and key in sup else line_of(doc, "supervision")
        if value >= rod_m:  # I stays well below the rod length (0.15 of it at the built-in robot's home)
            raise InputError(
                f"supervision.{key}: {value / k:g} {units.length} is implausibly large for a robot with "
                f"{rod_m / k:g} {units.length} rods, expected less than the shortest rod; thresholds are in the "
                f"file's length unit ({units.length})",
                file,
                line,
            )
        if value >= floor_m:
            continue
        hint = (
            f"; thresholds are in the file's length unit ({units.length}): did you mean {value / k / k:g}?"
            if units.length != "m" and value / k < 1.0
            else ""
        )
        raise InputError(
            f"supervision.{key}: {value / k:g} {units.length} ({value * 1e6:.3g} um) is implausibly small for a robot "
            f"with {float(np.min(geometry.rod_lengths)) / k:g} {units.length} rods, expected at least "
            f"{floor_m / k:g} {units.length} (1/1000 of the shortest rod){hint}",
            file,
            line,
        )


def _body(block: Any, what: str, units: Units, file: str, line: int | None) -> BodyInertia:
    body = require_mapping(block, what, file, line)
    check_keys(body, what, required=["mass"], optional=["com", "inertia"])
    mass = get_number(body, "mass", what, minimum=0)
    k = units.length_to_m
    com = (
        np.array(as_vector(body["com"], 3, f"{what}.com", file, line_of(body, "com"))) * k
        if "com" in body
        else np.zeros(3)
    )
    inertia = np.zeros((3, 3))
    if "inertia" in body:
        diag = as_vector(body["inertia"], 3, f"{what}.inertia", file, line_of(body, "inertia"))
        if min(diag) < 0:
            raise InputError(
                f"{what}.inertia: expected non-negative [Ixx, Iyy, Izz] in kg m^2", file, line_of(body, "inertia")
            )
        inertia = np.diag(diag)
    return BodyInertia(mass, _frozen(com), _frozen(inertia))


def _dynamics(doc: LocatedDict, actuators: LocatedDict, units: Units, file: str) -> Dynamics | None:
    torque = None
    if "torque" in actuators:
        raw = actuators["torque"]
        line = line_of(actuators, "torque")
        vec = (
            np.array(as_vector(raw, 6, "actuators.torque", file, line))
            if isinstance(raw, list)
            else np.full(6, as_number(raw, "actuators.torque", file, line))
        )
        if np.any(vec <= 0):
            raise InputError("actuators.torque: expected positive limits [N m]", file, line)
        torque = _frozen(vec)
    if "dynamics" not in doc:
        if torque is not None:
            raise InputError(
                "actuators.torque: torque limits need masses to be checked; add a dynamics block "
                "(platform, arm, rod) or remove the limit",
                file,
                line_of(actuators, "torque"),
            )
        return None
    dyn = require_mapping(doc["dynamics"], "dynamics", file, line_of(doc, "dynamics"))
    check_keys(dyn, "dynamics", required=["platform", "arm", "rod"], optional=["payload"])
    parts = {key: _body(dyn[key], f"dynamics.{key}", units, file, line_of(dyn, key)) for key in dyn}
    return Dynamics(parts["platform"], parts["arm"], parts["rod"], parts.get("payload"), torque)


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
