"""``joint`` and ``ptp`` segments -> :class:`Step` (the motion itself: ``hexa_check/timing/joint.py``).

::

    - joint: {to: [q1, q2, q3, q4, q5, q6], speed: 0.5}     # joint angles in the file's angle unit
    - joint: {to: [...], angular_speed: 30}                  # every joint at most 30 angle-unit/s
    - ptp:   {to: [x, y, z, roll, pitch, yaw], duration: 2}  # a pose, reached by a joint move

Timing: ``speed`` (a fraction in (0, 1] of the motion limits, by time scaling) and/or
``angular_speed`` (a joint speed cap), or ``duration`` [s]. A joint target is checked against
the robot's joint limits here, and its end pose found by direct kinematics along the joint line,
with the robot the file names (the sampler repeats both with the robot it validates with).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.trajectory import spec
from hexa_check.trajectory.angles import check_pose_angles
from hexa_check.trajectory.model import FloatArray, Step, frozen_array
from hexa_check.trajectory.timing_keys import parse_duration, timing_keys
from hexa_check.units import Units
from hexa_check.yaml_source import LocatedDict, as_number, as_vector, check_keys, line_of


def parse_joint_step(
    kind: str,
    block: LocatedDict,
    where: str,
    index: int,
    line: int,
    units: Units,
    current: FloatArray,
    robot_path: str | None,
    tool: FloatArray | None = None,
) -> Step:
    """A ``joint`` or ``ptp`` item (``block`` is its mapping) starting at ``current`` [m, rad] (TCP pose).

    ``tool``: the programme's TCP offset [m, rad]; None: the robot's.
    """
    file = block.file
    check_keys(block, where, required=["to"], optional=spec.JOINT_KEYS if kind == "joint" else spec.PTP_KEYS)
    to_line = line_of(block, "to")
    values = as_vector(block["to"], 6, f"{where}.to", file, to_line)
    speed, angular, duration = _timing(block, where, units)
    name = None
    if "name" in block:
        if not isinstance(block["name"], str):
            raise InputError(f"{where}.name: expected a text, got {block['name']!r}", file, line_of(block, "name"))
        name = block["name"]
    joints = None
    if kind == "ptp":
        target = frozen_array(units.pose_to_si(values))
        check_pose_angles(target, units, f"{where}.to", file, to_line)
    else:
        joints = frozen_array(np.asarray(values, dtype=float) * _joint_scale(robot_path, units, block, where))
        target = frozen_array(_joint_end_pose(joints, current, robot_path, tool, units, f"{where}.to", file, to_line))
    return Step(
        kind=kind,
        index=index,
        line=line,
        name=name,
        target=target,
        joints=joints,
        speed_fraction=speed,
        angular_speed_rps=angular,
        duration_s=duration,
    )


def _joint_scale(robot_path: str | None, units: Units, block: LocatedDict, where: str) -> float:
    """Joint targets in the file's angle unit, or its length unit on a robot with prismatic
    actuators (6-UPS: leg lengths); ``angular_speed`` has no meaning there."""
    if robot_path is None:
        return units.angle_to_rad
    from hexa_check.robot.loader import load_robot

    if not load_robot(robot_path).prismatic:
        return units.angle_to_rad
    if "angular_speed" in block:
        raise InputError(
            f"{where}.angular_speed: the robot's actuators are prismatic (leg lengths); "
            "expected speed (a fraction of the motion limits) or duration",
            block.file,
            line_of(block, "angular_speed"),
        )
    return units.length_to_m


def _timing(block: LocatedDict, where: str, units: Units) -> tuple[float | None, float | None, float | None]:
    file = block.file
    has = timing_keys(
        block,
        where,
        "one of speed (a fraction of the motion limits, 0 < speed <= 1), "
        f"angular_speed [{units.angle}/s], duration [s]",
    )
    speed = angular = duration = None
    if has["speed"]:
        speed = as_number(
            block["speed"],
            f"{where}.speed (a fraction of the motion limits)",
            file,
            line_of(block, "speed"),
            minimum=0.0,
            strict_min=True,
            maximum=1.0,
        )
    if has["angular_speed"]:
        angular = as_number(
            block["angular_speed"],
            f"{where}.angular_speed [{units.angle}/s]",
            file,
            line_of(block, "angular_speed"),
            minimum=0.0,
            strict_min=True,
        )
        angular *= units.angle_to_rad
    if has["duration"]:
        duration = parse_duration(block["duration"], f"{where}.duration", file, line_of(block, "duration"))
    return speed, angular, duration


def _joint_end_pose(
    joints: FloatArray,
    current: FloatArray,
    robot_path: str | None,
    tool: FloatArray | None,
    units: Units,
    what: str,
    file: str,
    line: Any,
) -> FloatArray:
    """The TCP pose [m, rad] a joint move from ``current`` (TCP) to ``joints`` [rad] ends at (file's robot)."""
    from hexa_check.kinematics.tool import platform_to_tcp, tcp_to_platform
    from hexa_check.robot.loader import load_robot
    from hexa_check.timing.joint import check_joint_limits, end_pose_of, start_joints

    if robot_path is None:
        raise InputError(f"{what}: a joint move needs the robot to find its end pose", file, line)
    robot = load_robot(robot_path)
    offset = robot.tool if tool is None else tool
    check_joint_limits(robot, np.asarray(joints), what, file, line, units.length if robot.prismatic else units.angle)
    platform = tcp_to_platform(np.asarray(current)[None, :], offset)[0]
    q_start = start_joints(robot, platform, what, file, line)
    pose = end_pose_of(robot, q_start, np.asarray(joints), platform)
    if pose is None:
        raise InputError(
            f"{what}: the direct kinematics loses the platform on the way to these joint angles (a singularity, "
            "or the other assembly or elbow mode); expected joint angles the robot reaches from where it is",
            file,
            line,
        )
    return platform_to_tcp(pose[None, :], offset)[0]
