"""Robot-file fields every architecture shares: axis limits, supervision, stop models, ROS names."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.locks import parse_locks as _parse_locks
from hexa_check.robot.model import AxisLimits, BodyInertia, Dynamics
from hexa_check.safe_text import token
from hexa_check.units import Units, bounded_pose, make_units
from hexa_check.vocabulary import STOP_MODELS as STOP_MODELS  # the one list
from hexa_check.yaml_source import (
    LocatedDict,
    as_number,
    as_vector,
    check_keys,
    get_number,
    line_of,
    require_mapping,
)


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


def _frozen(array: np.ndarray) -> np.ndarray:
    array = np.array(array, dtype=float)
    array.setflags(write=False)
    return array


def _zero_tiny(array: np.ndarray) -> np.ndarray:
    """Round the 1e-17 leftovers of cos/sin at multiples of 90 deg to exact zeros."""
    return np.where(np.abs(array) < 1e-15, 0.0, array)


def _half_angle(limits: LocatedDict, key: str, units: Units, file: str) -> float:
    value = get_number(limits, key, "limits") * units.angle_to_rad
    if not 0.0 < value <= math.pi:
        raise InputError(f"limits.{key}: expected a cone half-angle in (0, 180] deg", file, line_of(limits, key))
    return value


MAX_AXIS_LIMITS_SI = {"velocity": 1e3, "acceleration": 1e6, "jerk": 1e9}


def _axis_limits(actuators: LocatedDict, key: str, units: Units, file: str, prismatic: bool = False) -> AxisLimits:
    """``actuators.motion`` / ``actuators.braking``: in the file's angle unit per s^k, or its length
    unit per s^k for prismatic actuators (``prismatic``)."""
    if prismatic:
        scale, unit, kind = units.length_to_m, units.length, "length"
    else:
        scale, unit, kind = units.angle_to_rad, units.angle, "angle"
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
            raise InputError(f"actuators.{key}.{name}: expected positive values ({kind} units per s^k)", file, line)
        bound = MAX_AXIS_LIMITS_SI[name] / scale
        if np.any(vec > bound):
            raise InputError(
                f"actuators.{key}.{name}: {float(vec.max()):g} {unit}/s^{len(values) + 1} is absurd, "
                f"expected at most {bound:.6g}",
                file,
                line,
            )
        values.append(_frozen(vec * scale))
    return AxisLimits(values[0], values[1], values[2], prismatic=prismatic)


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
    size_m: float, parts: str, units: Units, stop_m: float, release_m: float, file: str, doc: LocatedDict
) -> None:
    """Refuse index thresholds too small for the robot's size: a unit slip, not a policy.

    I is a length that scales with the robot (docs/domain.md): the built-in Hexa has I = 0.059 m at
    home with 0.4 m rods, so a threshold below 1/1000 of the shortest rod (0.4 mm there) would
    let the platform within a hair of the singular set, and is what a metre figure copied into
    a millimetre file gives (0.029 mm = 29 um). ``size_m``: the shortest rod (6-RUS) or the shortest
    leg the stroke allows (6-UPS) [m]; ``parts``: their name in messages ("rods", "legs").
    """
    floor_m = MIN_THRESHOLD_PER_ROD * size_m
    sup = doc.get("supervision", {})
    k = units.length_to_m
    rod_m = size_m
    part = parts[:-1]
    for key, value in (("stop_threshold", stop_m), ("release_threshold", release_m)):
        line = line_of(sup, key) if isinstance(sup, LocatedDict) and key in sup else line_of(doc, "supervision")
        if value >= rod_m:  # I stays well below the rod length (0.15 of it at the built-in robot's home)
            raise InputError(
                f"supervision.{key}: {value / k:g} {units.length} is implausibly large for a robot with "
                f"{rod_m / k:g} {units.length} {parts}, expected less than the shortest {part}; thresholds are in the "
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
            f"with {rod_m / k:g} {units.length} {parts}, expected at least "
            f"{floor_m / k:g} {units.length} (1/1000 of the shortest {part}){hint}",
            file,
            line,
        )


def document_units(doc: LocatedDict, file: str) -> Units:
    """``version: 1`` checked, and the file's ``units`` (every architecture's robot file starts so)."""
    if doc["version"] != 1 or isinstance(doc["version"], bool):
        raise InputError(f"version: expected 1, got {token(doc['version'])}", file, line_of(doc, "version"))
    units_map = require_mapping(doc["units"], "units", file, line_of(doc, "units"))
    check_keys(units_map, "units", required=["length", "angle"])
    return make_units(units_map["length"], units_map["angle"], file, units_map.line)


def home_and_tool(doc: LocatedDict, units: Units, file: str) -> tuple[np.ndarray, np.ndarray]:
    """The ``home`` pose and the ``tool`` offset (zero when absent), SI [m, rad], each (6,)."""
    home_line = line_of(doc, "home")
    home = units.pose_to_si(as_vector(doc["home"], 6, "home", file, home_line))
    tool = [0.0] * 6
    if "tool" in doc:
        tool_line = line_of(doc, "tool")
        tool = bounded_pose(
            units.pose_to_si(as_vector(doc["tool"], 6, "tool", file, tool_line)), units, "tool", file, tool_line
        )
    return np.array(bounded_pose(home, units, "home", file, home_line)), np.array(tool)


def controller_block(doc: LocatedDict, file: str) -> tuple[LocatedDict, float]:
    """The ``controller`` block (empty when absent) and its ``rate_hz`` [Hz] (default 1000)."""
    controller = require_mapping(doc.get("controller", {}), "controller", file, line_of(doc, "controller"))
    check_keys(controller, "controller", required=[], optional=["rate_hz", "stops"])
    rate_hz = get_number(controller, "rate_hz", "controller", minimum=1.0, maximum=100_000.0, default=1000.0)
    return controller, rate_hz


def body_inertia(block: Any, what: str, units: Units, file: str, line: int | None) -> BodyInertia:
    """One ``dynamics`` body: ``{mass [kg], com [file length unit, body frame], inertia [Ixx, Iyy, Izz]
    [kg m^2] about the centre of mass}``; com and inertia default to zero."""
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


def dynamics_block(
    doc: LocatedDict,
    actuators: LocatedDict,
    units: Units,
    file: str,
    legs: tuple[str, str] = ("arm", "rod"),
    limit: tuple[str, str, str] = ("torque", "torque", "N m"),
) -> Dynamics | None:
    """The ``dynamics`` block (platform, the two leg bodies ``legs``, optional payload) and the actuator
    effort limit ``actuators.<limit[0]>`` (``limit``: key, word, unit), or None without a dynamics block.

    The Hexa: legs ("arm", "rod"), limit ("torque", "torque", "N m"); 6-UPS: ("cylinder", "piston") and
    ("force", "force", "N"); 6-PUS: ("slider", "rod") and forces. The two leg bodies fill
    :attr:`Dynamics.arm` (base side) and :attr:`Dynamics.rod` (platform side).
    """
    key, word, unit = limit
    effort = None
    if key in actuators:
        raw = actuators[key]
        line = line_of(actuators, key)
        vec = (
            np.array(as_vector(raw, 6, f"actuators.{key}", file, line))
            if isinstance(raw, list)
            else np.full(6, as_number(raw, f"actuators.{key}", file, line))
        )
        if np.any(vec <= 0):
            raise InputError(f"actuators.{key}: expected positive limits [{unit}]", file, line)
        effort = _frozen(vec)
    if "dynamics" not in doc:
        if effort is not None:
            raise InputError(
                f"actuators.{key}: {word} limits need masses to be checked; add a dynamics block "
                f"(platform, {', '.join(legs)}) or remove the limit",
                file,
                line_of(actuators, key),
            )
        return None
    dyn = require_mapping(doc["dynamics"], "dynamics", file, line_of(doc, "dynamics"))
    check_keys(dyn, "dynamics", required=["platform", *legs], optional=["payload"])
    parts = {name: body_inertia(dyn[name], f"dynamics.{name}", units, file, line_of(dyn, name)) for name in dyn}
    return Dynamics(parts["platform"], parts[legs[0]], parts[legs[1]], parts.get("payload"), effort)
