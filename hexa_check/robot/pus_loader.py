"""Robot files of ``architecture: 6-PUS`` (linear-drive Hexas) into a frozen SI :class:`Robot`.

Schema (version 1), lengths and angles in the file's ``units``; ``robot/builtin/linear_hexa.yaml``
is a complete example and README.md, "Linear-drive Hexas (6-PUS)", lists every key. Shared keys
(controller, supervision, tool, ros) are read by the Hexa's code (:mod:`hexa_check.robot.loader`).
"""

from __future__ import annotations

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
    check_thresholds_plausible,
    controller_block,
    document_units,
    dynamics_block,
    home_and_tool,
)
from hexa_check.robot.model import PusGeometry, Robot
from hexa_check.robot.servo import parse_servo
from hexa_check.safe_text import token
from hexa_check.units import Units
from hexa_check.yaml_source import LocatedDict, as_vector, check_keys, get_number, line_of, require_mapping


def parse_pus_robot(doc: LocatedDict, file: str) -> Robot:
    """Validate a loaded 6-PUS robot document and build the SI :class:`Robot`."""
    check_keys(
        doc,
        "robot",
        required=[
            "version",
            "architecture",
            "name",
            "units",
            "geometry",
            "slider_branch",
            "home",
            "limits",
            "actuators",
        ],
        optional=["description", "source", "controller", "supervision", "dynamics", "tool", "ros"],
    )
    units = document_units(doc, file)
    geometry = _geometry(doc, units, file)
    home, tool = home_and_tool(doc, units, file)
    limits = require_mapping(doc["limits"], "limits", file, line_of(doc, "limits"))
    check_keys(limits, "limits", required=["slider", "universal_cone", "spherical_cone"])
    slider = _slider(limits, units, file)
    universal = _half_angle(limits, "universal_cone", units, file)
    spherical = _half_angle(limits, "spherical_cone", units, file)
    actuators = require_mapping(doc["actuators"], "actuators", file, line_of(doc, "actuators"))
    check_keys(actuators, "actuators", required=["motion", "braking"], optional=["force", "servo"])
    motion = _axis_limits(actuators, "motion", units, file, prismatic=True)
    braking = _axis_limits(actuators, "braking", units, file, prismatic=True)
    controller, rate_hz = controller_block(doc, file)
    stop, release, lin_speed, ang_speed, locks = _supervision(doc, units, file)
    check_thresholds_plausible(float(np.min(geometry.rod_lengths)), "rods", units, stop, release, file, doc)
    robot = Robot(
        name=str(doc["name"]),
        source=str(doc.get("source", "")),
        file=file,
        geometry=geometry,
        home_pose=_frozen(home),
        joint_limits=_frozen(slider),
        universal_cone_axes=_frozen(np.tile([0.0, 0.0, 1.0], (6, 1))),
        universal_cone_half_angle=universal,
        spherical_cone_axes=_frozen(np.tile([0.0, 0.0, 1.0], (6, 1))),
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
        dynamics=dynamics_block(doc, actuators, units, file, ("slider", "rod"), ("force", "force", "N")),
        servo=parse_servo(actuators, units.length_to_m, file, prismatic=True),
        line_of={k: v for k, v in doc.key_lines.items()},
        stop_models=_stop_models(controller, file),
        reaction_time_s=_reaction_time(doc, rate_hz, file),
        tool=_frozen(tool),
        architecture="6-PUS",
        **_ros_names(doc, file),
    )
    return _with_cone_axes_from_home(robot, doc, file)


def _geometry(doc: LocatedDict, units: Units, file: str) -> PusGeometry:
    geo = require_mapping(doc["geometry"], "geometry", file, line_of(doc, "geometry"))
    branch = doc["slider_branch"]
    if branch not in (1, -1) or isinstance(branch, bool):
        raise InputError(
            f"slider_branch: expected 1 or -1 (the sign in q = d.u +- sqrt(...)), got {token(branch)}",
            file,
            line_of(doc, "slider_branch"),
        )
    check_keys(geo, "geometry", required=["legs"])
    legs = geo["legs"]
    if not isinstance(legs, list) or len(legs) != 6:
        raise InputError("geometry.legs: expected a list of 6 legs", file, line_of(geo, "legs"))
    k = units.length_to_m
    points, directions, rods, plat = [], [], [], []
    for i, leg in enumerate(legs):
        leg = require_mapping(leg, f"legs[{i}]", file, line_of(legs, i))
        check_keys(leg, f"legs[{i}]", required=["rail_point", "rail_direction", "rod_length", "platform_joint"])
        points.append(
            np.array(as_vector(leg["rail_point"], 3, f"legs[{i}].rail_point", file, line_of(leg, "rail_point"))) * k
        )
        direction = np.array(
            as_vector(leg["rail_direction"], 3, f"legs[{i}].rail_direction", file, line_of(leg, "rail_direction"))
        )
        norm = float(np.linalg.norm(direction))
        if norm < 1e-9:
            raise InputError(
                f"legs[{i}].rail_direction: expected a non-zero direction", file, line_of(leg, "rail_direction")
            )
        directions.append(direction / norm)
        rods.append(get_number(leg, "rod_length", f"legs[{i}]", minimum=0, strict_min=True) * k)
        plat.append(
            np.array(
                as_vector(leg["platform_joint"], 3, f"legs[{i}].platform_joint", file, line_of(leg, "platform_joint"))
            )
            * k
        )
    return PusGeometry(
        rail_points=_frozen(np.array(points)),
        rail_directions=_frozen(np.array(directions)),
        rod_lengths=_frozen(np.array(rods)),
        platform_joints=_frozen(np.array(plat)),
        slider_branch=float(branch),
    )


def _slider(limits: LocatedDict, units: Units, file: str) -> np.ndarray:
    """``limits.slider``: slider positions [min, max] along each rail, or six pairs (length unit)."""
    value, line = limits["slider"], line_of(limits, "slider")
    if not isinstance(value, list) or len(value) not in (2, 6):
        raise InputError("limits.slider: expected [min, max] slider position or six [min, max] pairs", file, line)
    pairs = np.array([value] * 6 if len(value) == 2 and not isinstance(value[0], list) else value, dtype=object)
    try:
        out = np.array(pairs.tolist(), dtype=float) * units.length_to_m
    except (TypeError, ValueError):
        raise InputError("limits.slider: expected numbers [min, max] (length unit)", file, line) from None
    if out.shape != (6, 2) or not np.all(np.isfinite(out)) or np.any(out[:, 0] >= out[:, 1]):
        raise InputError(f"limits.slider: expected min < max slider positions ({units.length})", file, line)
    return out


def _with_cone_axes_from_home(robot: Robot, doc: LocatedDict, file: str) -> Robot:
    """Passive-joint cone axes: the rod directions at the home pose (base and platform frames)."""
    from dataclasses import replace

    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import leg_limits, solve_legs
    from hexa_check.kinematics.rotation import rpy_to_matrix

    legs = solve_legs(robot, robot.home_pose)
    if legs.status[0] != kernels.STATUS_OK:
        raise InputError(
            "home: the home pose is not reachable by every leg (or is a leg singularity); "
            "expected a pose inside the workspace",
            file,
            line_of(doc, "home"),
        )
    s = legs.rods[0]
    robot = replace(
        robot, universal_cone_axes=_frozen(s), spherical_cone_axes=_frozen(s @ rpy_to_matrix(robot.home_pose[3:]))
    )
    if not leg_limits(robot, robot.home_pose).within_limits[0]:
        raise InputError(
            f"home: sliders at the home pose ({legs.joints[0].round(4).tolist()} m) are outside limits.slider",
            file,
            line_of(doc, "home"),
        )
    return robot
