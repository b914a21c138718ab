"""Robot files of ``architecture: 6-UPS`` (Gough-Stewart hexapods) into a frozen SI :class:`Robot`.

Schema (version 1), lengths and angles in the file's ``units``; ``robot/builtin/hexapod.yaml`` is a
complete example and README.md, "Hexapods (6-UPS)", lists every key. Shared keys (controller,
supervision, tool, ros) are read by the same code as the Hexa's (:mod:`hexa_check.robot.loader`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.robot.fields import (
    _axis_limits,
    _frozen,
    _half_angle,
    _reaction_time,
    _ros_names,
    _stop_models,
    _supervision,
    _zero_tiny,
    check_thresholds_plausible,
    controller_block,
    document_units,
    dynamics_block,
    home_and_tool,
)
from hexa_check.robot.model import Robot, UpsGeometry
from hexa_check.robot.servo import parse_servo
from hexa_check.units import Units
from hexa_check.yaml_source import (
    LocatedDict,
    as_vector,
    check_keys,
    get_number,
    line_of,
    require_mapping,
)


def parse_ups_robot(doc: LocatedDict, file: str) -> Robot:
    """Validate a loaded 6-UPS robot document and build the SI :class:`Robot`."""
    check_keys(
        doc,
        "robot",
        required=["version", "architecture", "name", "units", "geometry", "home", "limits", "actuators"],
        optional=["description", "source", "controller", "supervision", "dynamics", "tool", "ros"],
    )
    units = document_units(doc, file)
    geometry = _geometry(doc, units, file)
    home, tool = home_and_tool(doc, units, file)
    limits = require_mapping(doc["limits"], "limits", file, line_of(doc, "limits"))
    check_keys(limits, "limits", required=["stroke", "universal_cone", "spherical_cone"])
    stroke = _stroke(limits, units, file)
    universal = _half_angle(limits, "universal_cone", units, file)
    spherical = _half_angle(limits, "spherical_cone", units, file)
    actuators = require_mapping(doc["actuators"], "actuators", file, line_of(doc, "actuators"))
    check_keys(actuators, "actuators", required=["motion", "braking"], optional=["force", "servo"])
    motion = _axis_limits(actuators, "motion", units, file, prismatic=True)
    braking = _axis_limits(actuators, "braking", units, file, prismatic=True)
    controller, rate_hz = controller_block(doc, file)
    stop, release, lin_speed, ang_speed, locks = _supervision(doc, units, file)
    check_thresholds_plausible(float(np.min(stroke[:, 0])), "legs", units, stop, release, file, doc)
    # Passive cones about the joints' mounting normals: +z of the base (universal joints) and of
    # the platform (spherical joints); the leg direction s_i points from the base to the platform.
    normal = np.tile([0.0, 0.0, 1.0], (6, 1))
    robot = Robot(
        name=str(doc["name"]),
        source=str(doc.get("source", "")),
        file=file,
        geometry=geometry,
        home_pose=_frozen(home),
        joint_limits=_frozen(stroke),
        universal_cone_axes=_frozen(normal),
        universal_cone_half_angle=universal,
        spherical_cone_axes=_frozen(normal),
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
        dynamics=dynamics_block(doc, actuators, units, file, ("cylinder", "piston"), ("force", "force", "N")),
        servo=parse_servo(actuators, units.length_to_m, file, prismatic=True),
        line_of={k: v for k, v in doc.key_lines.items()},
        stop_models=_stop_models(controller, file),
        reaction_time_s=_reaction_time(doc, rate_hz, file),
        tool=_frozen(tool),
        architecture="6-UPS",
        **_ros_names(doc, file),
    )
    _check_home(robot, doc, file)
    return robot


def _geometry(doc: LocatedDict, units: Units, file: str) -> UpsGeometry:
    geo = require_mapping(doc["geometry"], "geometry", file, line_of(doc, "geometry"))
    k = units.length_to_m
    if "legs" in geo:
        check_keys(geo, "geometry", required=["legs"])
        legs = geo["legs"]
        if not isinstance(legs, list) or len(legs) != 6:
            raise InputError("geometry.legs: expected a list of 6 legs", file, line_of(geo, "legs"))
        base: list[np.ndarray] = []
        plat: list[np.ndarray] = []
        for i, leg in enumerate(legs):
            leg = require_mapping(leg, f"legs[{i}]", file, line_of(legs, i))
            check_keys(leg, f"legs[{i}]", required=["base_joint", "platform_joint"])
            for key, out in (("base_joint", base), ("platform_joint", plat)):
                out.append(np.array(as_vector(leg[key], 3, f"legs[{i}].{key}", file, line_of(leg, key))) * k)
        base_a, plat_a = np.array(base), np.array(plat)
    elif "semi_regular" in geo:
        check_keys(geo, "geometry", required=["semi_regular"])
        base_a, plat_a = _semi_regular(geo, units, file)
    else:
        check_keys(geo, "geometry", required=[], optional=["legs", "semi_regular"])  # did you mean
        raise InputError("geometry: expected either 'legs' (six legs) or 'semi_regular'", file, geo.line)
    return UpsGeometry(base_joints=_frozen(base_a), platform_joints=_frozen(plat_a))


def _semi_regular(geo: LocatedDict, units: Units, file: str) -> tuple[np.ndarray, np.ndarray]:
    """Fichter's 6-6 layout (Fichter 1986): base joints at 0/120/240 deg +- base_half_angle, platform
    joints at 60/180/300 deg +- platform_half_angle, each base joint linked to the nearest platform
    joint of the neighbouring pair (base 120k + a to platform 60 + 120k - b, base 120k - a to
    platform -60 + 120k + b); both in their planes z = 0."""
    layout = require_mapping(geo["semi_regular"], "semi_regular", file, line_of(geo, "semi_regular"))
    check_keys(
        layout,
        "semi_regular",
        required=["base_radius", "base_half_angle", "platform_radius", "platform_half_angle"],
    )
    k, r = units.length_to_m, units.angle_to_rad
    rb = get_number(layout, "base_radius", "semi_regular", minimum=0, strict_min=True) * k
    rp = get_number(layout, "platform_radius", "semi_regular", minimum=0, strict_min=True) * k
    alpha = get_number(layout, "base_half_angle", "semi_regular", minimum=0, maximum=60 * math.pi / 180 / r) * r
    beta = get_number(layout, "platform_half_angle", "semi_regular", minimum=0, maximum=60 * math.pi / 180 / r) * r
    base: list[list[float]] = []
    plat: list[list[float]] = []
    for pair in range(3):
        centre = 2.0 * math.pi * pair / 3.0
        for side in (-1.0, 1.0):
            b = centre + side * alpha
            p = centre + side * (math.pi / 3.0 - beta)
            base.append([rb * math.cos(b), rb * math.sin(b), 0.0])
            plat.append([rp * math.cos(p), rp * math.sin(p), 0.0])
    return _zero_tiny(np.array(base)), _zero_tiny(np.array(plat))


def _stroke(limits: LocatedDict, units: Units, file: str) -> np.ndarray:
    """``limits.stroke``: leg length limits [min, max] for all legs or six pairs, in the length unit."""
    value, line = limits["stroke"], line_of(limits, "stroke")
    pairs: Any
    if isinstance(value, list) and len(value) == 2 and not isinstance(value[0], list):
        pairs = [as_vector(value, 2, "limits.stroke", file, line)] * 6
    elif isinstance(value, list) and len(value) == 6:
        pairs = [as_vector(v, 2, f"limits.stroke[{i}]", file, line_of(value, i)) for i, v in enumerate(value)]
    else:
        raise InputError("limits.stroke: expected [min, max] leg length or six [min, max] pairs", file, line)
    out = np.array(pairs) * units.length_to_m
    if np.any(out[:, 0] <= 0.0) or np.any(out[:, 0] >= out[:, 1]):
        raise InputError(f"limits.stroke: expected 0 < min < max leg length ({units.length})", file, line)
    return out


def _check_home(robot: Robot, doc: LocatedDict, file: str) -> None:
    """The home pose must be inside the stroke and the passive cones."""
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import leg_limits

    limits = leg_limits(robot, robot.home_pose)
    if limits.status[0] != kernels.STATUS_OK or not limits.within_limits[0]:
        lengths = limits.joints[0].round(4).tolist()
        raise InputError(
            f"home: the home pose is outside the stroke or a passive cone (leg lengths {lengths} m); "
            "expected a pose inside every limit",
            file,
            line_of(doc, "home"),
        )
