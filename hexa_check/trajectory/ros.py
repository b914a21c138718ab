"""ROS 2 trajectories as YAML (what ``ros2 topic echo --once`` prints; no ROS installation needed).

Read: ``trajectory_msgs/msg/JointTrajectory`` (``joint_names``, ``points[].positions`` [rad],
``points[].time_from_start: {sec, nanosec}``), ``trajectory_msgs/msg/MultiDOFJointTrajectory``
(``points[].transforms[]: {translation: {x, y, z} [m], rotation: {x, y, z, w}}``) and either one
inside a ``moveit_msgs/msg/RobotTrajectory`` (``joint_trajectory`` / ``multi_dof_joint_trajectory``).
A trailing ``---`` (echo's message separator) is allowed. ROS is SI: metres, radians, seconds.

Joint names map to the robot's actuators by the robot file's ``ros.joint_names`` (default
``leg1_active`` .. ``leg6_active``, the names ``robot urdf`` writes); other joints in the
message (a gripper) are ignored; a missing one is an error. A MultiDOF message's platform is
the joint named by ``ros.platform_joint`` (default ``platform``), or its only joint.

The motion becomes a ``samples`` step: joint positions become platform poses by direct
kinematics, warm-started along the points (a point the DK loses is an error at its line), then
TCP poses with a tool. Points' times must increase strictly, as samples' times.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from hexa_check.errors import InputError
from hexa_check.robot.model import Robot
from hexa_check.trajectory.model import FloatArray
from hexa_check.yaml_source import LocatedDict, as_number, check_keys, line_of, load_yaml_text, read_text

DEFAULT_JOINT_NAMES = tuple(f"leg{i}_active" for i in range(1, 7))
DEFAULT_PLATFORM_JOINT = "platform"
ROS_SUFFIXES = (".ros.yaml", ".ros.yml")


class RosMotion(NamedTuple):
    """A ROS trajectory as timed poses: times [s] (M,), platform poses (M, 6) [m, rad], point lines."""

    times_s: FloatArray
    poses: FloatArray
    lines: list[int]
    message: str  #: "JointTrajectory" or "MultiDOFJointTrajectory"


def is_ros_file(path: str | Path) -> bool:
    """True for a file named ``*.ros.yaml`` / ``*.ros.yml`` (validated directly as a ROS trajectory)."""
    return str(path).endswith(ROS_SUFFIXES)


def load_ros_document(path: str | Path) -> LocatedDict:
    """The ROS message YAML at ``path``, located; a trailing ``---`` separator is dropped."""
    text = read_text(path, "ROS trajectory file")
    lines = text.split("\n")
    while lines and lines[-1].strip() in ("", "---", "..."):
        lines.pop()
    doc = load_yaml_text("\n".join(lines) + "\n", str(path), "ROS trajectory file")
    assert isinstance(doc, LocatedDict)  # load_yaml_text refuses anything but a mapping
    return doc


def robot_joint_names(robot: Robot) -> tuple[str, ...]:
    """The ROS names of the robot's six actuators (robot file ``ros.joint_names``)."""
    return robot.ros_joint_names or DEFAULT_JOINT_NAMES


def ros_motion(doc: LocatedDict, robot: Robot, guess: FloatArray | None = None) -> RosMotion:
    """Timed platform poses of a JointTrajectory / MultiDOFJointTrajectory / RobotTrajectory document.

    ``guess``: the platform pose to start the direct kinematics from (default: the robot's home).
    """
    file = doc.file
    if "joint_trajectory" in doc or "multi_dof_joint_trajectory" in doc:
        check_keys(doc, "RobotTrajectory", required=[], optional=["joint_trajectory", "multi_dof_joint_trajectory"])
        filled = [k for k in ("joint_trajectory", "multi_dof_joint_trajectory") if _has_points(doc.get(k))]
        if len(filled) != 1:
            got = "both have points" if filled else "neither has points"
            raise InputError(
                f"RobotTrajectory: {got}; expected points in exactly one of joint_trajectory, "
                "multi_dof_joint_trajectory",
                file,
                doc.line,
            )
        inner = doc[filled[0]]
        if not isinstance(inner, LocatedDict):
            raise InputError(f"{filled[0]}: expected a mapping", file, line_of(doc, filled[0]))
        doc = inner
    check_keys(doc, "trajectory message", required=["joint_names", "points"], optional=["header"])
    names = doc["joint_names"]
    if not isinstance(names, list) or not all(isinstance(n, str) for n in names):
        raise InputError("joint_names: expected a list of joint names", file, line_of(doc, "joint_names"))
    points = doc["points"]
    if not isinstance(points, list) or len(points) < 2:
        raise InputError("points: expected a list of at least 2 trajectory points", file, line_of(doc, "points"))
    first = points[0]
    if isinstance(first, LocatedDict) and "transforms" in first:
        return _multi_dof(names, points, robot, doc)
    return _joints(names, points, robot, doc, guess)


def _has_points(block: Any) -> bool:
    return isinstance(block, dict) and isinstance(block.get("points"), list) and len(block["points"]) > 0


def _time(point: LocatedDict, where: str) -> float:
    if "time_from_start" not in point:
        raise InputError(f"{where}: missing key 'time_from_start'", point.file, point.line)
    stamp = point["time_from_start"]
    line = line_of(point, "time_from_start")
    if not isinstance(stamp, LocatedDict):
        raise InputError(f"{where}.time_from_start: expected {{sec, nanosec}}, got {stamp!r}", point.file, line)
    check_keys(stamp, f"{where}.time_from_start", required=["sec", "nanosec"])
    values = []
    for key, top in (("sec", 86_400), ("nanosec", 999_999_999)):
        value = stamp[key]
        if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= top:
            raise InputError(
                f"{where}.time_from_start.{key}: expected a whole number from 0 to {top}, got {value!r}",
                point.file,
                line_of(stamp, key),
            )
        values.append(value)
    return values[0] + values[1] * 1e-9


def _point(points: list[Any], k: int, file: str) -> LocatedDict:
    point = points[k]
    if not isinstance(point, LocatedDict):
        raise InputError(f"points[{k}]: expected a mapping, got {point!r}", file, line_of(points, k))
    return point


def _joints(names: list[str], points: list[Any], robot: Robot, doc: LocatedDict, guess: FloatArray | None) -> RosMotion:
    from hexa_check.kinematics.direct import DK_STATUS_TEXT, direct_kinematics

    file = doc.file
    wanted = robot_joint_names(robot)
    missing = [n for n in wanted if n not in names]
    if missing:
        raise InputError(
            f"joint_names: no {', '.join(repr(n) for n in missing)}; expected the robot's actuators "
            f"{', '.join(wanted)} (robot file key ros.joint_names maps them)",
            file,
            line_of(doc, "joint_names"),
        )
    columns = [names.index(n) for n in wanted]
    times, joints, lines = [], [], []
    for k in range(len(points)):
        point = _point(points, k, file)
        where = f"points[{k}]"
        check_keys(
            point,
            where,
            required=["positions", "time_from_start"],
            optional=["velocities", "accelerations", "effort"],
        )
        positions = point["positions"]
        if not isinstance(positions, list) or len(positions) != len(names):
            raise InputError(
                f"{where}.positions: expected {len(names)} numbers (one per joint name), got {positions!r}",
                file,
                line_of(point, "positions"),
            )
        row = [
            as_number(positions[c], f"{where}.positions[{c}] [rad]", file, line_of(point, "positions")) for c in columns
        ]
        times.append(_time(point, where))
        joints.append(row)
        lines.append(point.line)
    solution = direct_kinematics(robot, np.array(joints), guess=guess)
    bad = np.flatnonzero(~solution.ok)
    if bad.size:
        k = int(bad[0])
        raise InputError(
            f"points[{k}].positions: {DK_STATUS_TEXT.get(int(solution.status[k]), 'direct kinematics failed')} "
            "for these joint angles; expected joint angles of one assembly mode, reached along the points",
            file,
            lines[k],
        )
    return RosMotion(np.array(times), np.array(solution.poses), lines, "JointTrajectory")


def _multi_dof(names: list[str], points: list[Any], robot: Robot, doc: LocatedDict) -> RosMotion:
    from hexa_check.kinematics.rotation import matrix_to_rpy
    from hexa_check.trajectory.quaternions import continuous_signs, quaternion_matrices

    file = doc.file
    platform = robot.ros_platform_joint or DEFAULT_PLATFORM_JOINT
    if platform in names:
        column = names.index(platform)
    elif len(names) == 1:
        column = 0
    else:
        raise InputError(
            f"joint_names: no {platform!r} among {', '.join(names)}; expected the platform's joint "
            "(robot file key ros.platform_joint names it)",
            file,
            line_of(doc, "joint_names"),
        )
    times, positions, quaternions, lines = [], [], [], []
    for k in range(len(points)):
        point = _point(points, k, file)
        where = f"points[{k}]"
        check_keys(point, where, required=["transforms", "time_from_start"], optional=["velocities", "accelerations"])
        transforms = point["transforms"]
        if not isinstance(transforms, list) or len(transforms) != len(names):
            raise InputError(
                f"{where}.transforms: expected {len(names)} transforms (one per joint name)",
                file,
                line_of(point, "transforms"),
            )
        transform = transforms[column]
        t_line = line_of(transforms, column) or point.line
        if not isinstance(transform, LocatedDict):
            raise InputError(f"{where}.transforms[{column}]: expected {{translation, rotation}}", file, t_line)
        check_keys(transform, f"{where}.transforms[{column}]", required=["translation", "rotation"])
        values = []
        for key, axes in (("translation", "xyz"), ("rotation", "xyzw")):
            block = transform[key]
            if not isinstance(block, LocatedDict):
                raise InputError(f"{where}.{key}: expected a mapping of {', '.join(axes)}", file, t_line)
            check_keys(block, f"{where}.{key}", required=list(axes))
            values.append([as_number(block[a], f"{where}.{key}.{a}", file, line_of(block, a)) for a in axes])
        norm = float(np.linalg.norm(values[1]))
        if abs(norm - 1.0) > 0.01:
            raise InputError(f"{where}.rotation: quaternion norm {norm:.6g}; expected a unit quaternion", file, t_line)
        times.append(_time(point, where))
        positions.append(values[0])
        x, y, z, w = values[1]
        quaternions.append([w / norm, x / norm, y / norm, z / norm])
        lines.append(point.line)
    rpy = np.unwrap(matrix_to_rpy(quaternion_matrices(continuous_signs(np.array(quaternions)))), axis=0)
    return RosMotion(np.array(times), np.hstack([np.array(positions), rpy]), lines, "MultiDOFJointTrajectory")


def _tcp(poses: FloatArray, robot: Robot, tool: FloatArray | None) -> FloatArray:
    """Platform poses -> the programme's (TCP) poses with the effective tool."""
    from hexa_check.kinematics.tool import is_identity, platform_to_tcp

    offset = robot.tool if tool is None else tool
    return poses if is_identity(offset) else platform_to_tcp(poses, offset)


def parse_ros_step(
    block: LocatedDict,
    where: str,
    index: int,
    line: int,
    units: Any,
    current: FloatArray,
    robot_path: str | None,
    tool: FloatArray | None = None,
) -> Any:
    """A ``ros: {file: traj.yaml}`` item as a ``samples`` step starting at ``current`` [m, rad] (TCP)."""
    from hexa_check.kinematics.tool import is_identity, tcp_to_platform
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory import spec
    from hexa_check.trajectory.model import Step, frozen_array, pose_from_si

    file = block.file
    check_keys(block, where, required=["file"], optional=["name"])
    ref, ref_line = block["file"], line_of(block, "file")
    if not isinstance(ref, str) or not ref.strip():
        raise InputError(f"{where}.file: expected the path of a ROS trajectory YAML file, got {ref!r}", file, ref_line)
    path = Path(ref).expanduser()
    if not path.is_absolute():
        path = Path(file).parent / path
    if not path.is_file():
        raise InputError(f"{where}.file: no such ROS trajectory file {ref!r} (looked for {path})", file, ref_line)
    if robot_path is None:
        raise InputError(f"{where}: a ROS trajectory needs the robot to map its joints", file, line)
    robot = load_robot(robot_path)
    offset = robot.tool if tool is None else tool
    guess = current if is_identity(offset) else tcp_to_platform(np.asarray(current)[None, :], offset)[0]
    motion = ros_motion(load_ros_document(path), robot, guess)
    poses = _tcp(motion.poses, robot, tool)
    gap = np.abs(poses[0] - current)
    if gap[:3].max() > spec.SAME_POSE_TOL_M or gap[3:].max() > spec.SAME_POSE_TOL_RAD:
        shown = ", ".join(f"{v:.9g}" for v in pose_from_si(poses[0], units))
        raise InputError(
            f"{where}: the ROS trajectory starts at [{shown}] ({units.length}, {units.angle}), not where the previous "
            "segment ends; expected its first point at the current pose (a move there first)",
            file,
            ref_line,
        )
    times = motion.times_s
    steps = np.diff(times)
    if (steps <= 0).any():
        k = int(np.flatnonzero(steps <= 0)[0]) + 1
        raise InputError(
            f"points[{k}].time_from_start: {times[k]:.9g} s is not after the previous {times[k - 1]:.9g} s; "
            "expected strictly increasing times",
            str(path),
            motion.lines[k],
        )
    name = block["name"] if isinstance(block.get("name"), str) else None
    return Step(
        kind="samples",
        index=index,
        line=line,
        name=name,
        times_s=frozen_array(times - times[0]),
        poses=frozen_array(poses),
        duration_s=float(times[-1] - times[0]),
        source=str(path),
        sample_lines=tuple(motion.lines),
    )


def load_ros_programme(path: str | Path, robot_ref: str | None = None) -> Any:
    """A ``*.ros.yaml`` file validated on its own: one samples step from its first point (robot: ``robot_ref``
    or the built-in ``hexa``; poses SI)."""
    from hexa_check.robot.loader import load_robot
    from hexa_check.trajectory.model import Trajectory, frozen_array
    from hexa_check.units import make_units

    ref = robot_ref or "hexa"
    robot = load_robot(ref)
    doc = load_ros_document(path)
    motion = ros_motion(doc, robot)
    start = frozen_array(_tcp(motion.poses, robot, None)[0])
    block = LocatedDict({"file": str(Path(path).resolve())})
    block.file, block.line, block.key_lines = str(path), motion.lines[0], {"file": motion.lines[0]}
    step = parse_ros_step(block, "ros", 0, motion.lines[0], make_units("m", "rad"), start, ref)
    return Trajectory(
        file=str(path),
        name=Path(path).name.split(".")[0],
        robot_ref=ref,
        robot_path=ref,
        robot_line=1,
        units=make_units("m", "rad"),
        rate_hz=None,
        start=start,
        start_line=motion.lines[0],
        steps=(step,),
    )
