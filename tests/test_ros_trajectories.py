"""ROS 2 trajectories (YAML as ``ros2 topic echo --once`` prints them): a JointTrajectory recorded
from a simulated run validates like the same motion written as a samples CSV; MultiDOF and
MoveIt RobotTrajectory forms; joint-name mapping; located errors."""

from __future__ import annotations

import textwrap
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from hexa_check.errors import InputError
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.simulation import simulate_trajectory
from hexa_check.trajectory.loader import load_trajectory, parse_trajectory
from hexa_check.trajectory.ros import DEFAULT_JOINT_NAMES, load_ros_programme
from hexa_check.validation import ValidationOptions, validate_file
from hexa_check.yaml_source import load_yaml_text

ROBOT = load_robot("hexa")
HEAD = "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"


def _stamp(t: float, indent: str) -> str:
    ns = round(t * 1e9)
    return f"{indent}time_from_start:\n{indent}  sec: {ns // 1_000_000_000}\n{indent}  nanosec: {ns % 1_000_000_000}\n"


def joint_trajectory_yaml(times: np.ndarray, joints: np.ndarray, names: list[str], indent: str = "") -> str:
    """A trajectory_msgs/JointTrajectory in ``ros2 topic echo`` layout (block lists, a header)."""
    out = f"{indent}header:\n{indent}  stamp:\n{indent}    sec: 0\n{indent}    nanosec: 0\n{indent}  frame_id: ''\n"
    out += f"{indent}joint_names:\n" + "".join(f"{indent}- {n}\n" for n in names) + f"{indent}points:\n"
    for t, q in zip(times, joints, strict=True):
        out += f"{indent}- positions:\n" + "".join(f"{indent}  - {float(v)!r}\n" for v in q)
        out += f"{indent}  velocities: []\n{indent}  accelerations: []\n{indent}  effort: []\n"
        out += _stamp(float(t), indent + "  ")
    return out


def _recorded(programme: str, tmp_path: Path, every: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Times [s], joints [rad] and poses [m, rad] of a simulated run, every ``every``-th cycle."""
    traj = parse_trajectory(load_yaml_text(HEAD + programme, "sim.yaml", "trajectory file"), str(tmp_path / "sim.yaml"))
    log = simulate_trajectory(ROBOT, traj).log
    assert log is not None
    keep = np.arange(0, log["t"].size, every)
    times = np.round(log["t"][keep] * 1e9) / 1e9
    return times, log["joints"][keep], log["pose"][keep]


def _samples_csv(tmp_path: Path, times: np.ndarray, poses: np.ndarray) -> Path:
    rows = [",".join(repr(float(v)) for v in [t, *p]) for t, p in zip(times, poses, strict=True)]
    (tmp_path / "run.csv").write_text("t,x,y,z,roll,pitch,yaw\n" + "\n".join(rows) + "\n")
    start = ", ".join(repr(float(v)) for v in poses[0])
    prog = tmp_path / "run_csv.yaml"
    prog.write_text(
        f"version: 1\nrobot: hexa\nunits: {{length: m, angle: rad}}\nstart: [{start}]\nsegments:\n"
        "  - samples: {file: run.csv}\n"
    )
    return prog


PROGRAMMES = {
    "safe": "start: [0, 0, 420, 0, 0, 0]\nsegments:\n"
    "  - linear: {to: [40, -20, 450, 0, 0, 15], speed: 40, angular_speed: 15}\n",
    "unsafe": "start: [0, 0, 420, 0, 0, 0]\nsegments:\n  - linear: {to: [0, 0, 420, 34, 0, 0], duration: 1.5}\n",
}


@pytest.mark.parametrize("name", sorted(PROGRAMMES))
def test_recorded_joint_trajectory_validates_like_the_samples_csv(tmp_path: Path, name: str) -> None:
    times, joints, poses = _recorded(PROGRAMMES[name], tmp_path)
    ros = tmp_path / "run.ros.yaml"
    ros.write_text(joint_trajectory_yaml(times, joints, list(DEFAULT_JOINT_NAMES)) + "---\n")
    csv_prog = _samples_csv(tmp_path, times, poses)
    options = ValidationOptions(escapes=False)
    from_ros, from_csv = validate_file(str(ros), options), validate_file(str(csv_prog), options)
    assert from_ros.error is None and from_csv.error is None
    assert from_ros.status == from_csv.status == "unsafe"
    # the recorded unsafe run dips below the stop threshold; the recorded safe run's only findings are
    # the jerk the spline through the 1 kHz rows shows at the profile's phase switches ("limits")
    causes = {f.cause for f in from_ros.findings}
    assert causes == {"limits"} if name == "safe" else causes & {"index", "braking"}
    assert from_ros.index_min is not None and from_csv.index_min is not None
    assert abs(from_ros.index_min - from_csv.index_min) < 1e-9
    assert [(f.cause, f.start_s, f.end_s) for f in from_ros.findings] == [
        (f.cause, f.start_s, f.end_s) for f in from_csv.findings
    ]
    a = sample_trajectory(ROBOT, load_ros_programme(ros))
    b = sample_trajectory(ROBOT, load_trajectory(csv_prog))
    assert np.abs(a.poses - b.poses).max() < 1e-9 and np.nanmax(np.abs(a.index - b.index)) < 1e-9


def test_ros_step_in_a_programme_and_moveit_wrapper(tmp_path: Path) -> None:
    times, joints, poses = _recorded(PROGRAMMES["safe"], tmp_path)
    names = ["gripper", *reversed(DEFAULT_JOINT_NAMES)]  # another order and an extra joint
    columns = np.column_stack([np.zeros(len(times)), joints[:, ::-1]])
    inner = joint_trajectory_yaml(times, columns, names, indent="  ")
    (tmp_path / "moveit.yaml").write_text(
        "joint_trajectory:\n" + inner + "multi_dof_joint_trajectory:\n"
        "  header: {stamp: {sec: 0, nanosec: 0}, frame_id: ''}\n"
        "  joint_names: []\n  points: []\n"
    )
    text = (
        HEAD + "start: [0, 0, 420, 0, 0, 0]\nsegments:\n  - ros: {file: moveit.yaml, name: recorded}\n  - dwell: 0.2\n"
    )
    (tmp_path / "prog.yaml").write_text(text)
    traj = load_trajectory(tmp_path / "prog.yaml")
    step = traj.steps[0]
    assert step.kind == "samples" and step.name == "recorded" and step.poses is not None and step.times_s is not None
    assert np.abs(step.poses - poses).max() < 1e-9 and np.abs(step.times_s - times).max() < 1e-12
    in_programme = validate_file(str(tmp_path / "prog.yaml"), ValidationOptions(escapes=False))
    alone = validate_file(str(_samples_csv(tmp_path, times, poses)), ValidationOptions(escapes=False))
    assert in_programme.error is None and in_programme.index_min == pytest.approx(alone.index_min, abs=1e-9)
    assert [f.cause for f in in_programme.findings] == [f.cause for f in alone.findings]


def test_multi_dof_trajectory_gives_its_poses(tmp_path: Path) -> None:
    poses = np.array([[0, 0, 0.42, 0, 0, 0], [0.01, 0, 0.43, 0.05, 0.02, 0.1], [0.02, 0.01, 0.44, 0.1, 0.0, 0.2]])
    xyzw = Rotation.from_euler("ZYX", poses[:, [5, 4, 3]]).as_quat()
    xyzw[1] *= -1  # the same rotation
    points = ""
    for k, (p, q) in enumerate(zip(poses.tolist(), xyzw.tolist(), strict=True)):
        points += (
            f"- transforms:\n  - translation: {{x: {p[0]!r}, y: {p[1]!r}, z: {p[2]!r}}}\n"
            f"    rotation: {{x: {q[0]!r}, y: {q[1]!r}, z: {q[2]!r}, w: {q[3]!r}}}\n"
            f"  velocities: []\n  accelerations: []\n" + _stamp(0.5 * k, "  ")
        )
    ros = tmp_path / "platform.ros.yaml"
    ros.write_text("header: {stamp: {sec: 0, nanosec: 0}, frame_id: base}\njoint_names: [platform]\npoints:\n" + points)
    traj = load_ros_programme(ros)
    assert traj.steps[0].poses is not None
    assert np.abs(np.asarray(traj.steps[0].poses) - poses).max() < 1e-12
    inline = tmp_path / "inline.yaml"
    rows = ", ".join(f"[{', '.join(repr(float(v)) for v in p)}]" for p in poses)
    inline.write_text(
        "version: 1\nrobot: hexa\nunits: {length: m, angle: rad}\nstart: [0, 0, 0.42, 0, 0, 0]\nsegments:\n"
        f"  - samples: {{times: [0, 0.5, 1], poses: [{rows}]}}\n"
    )
    a, b = (
        validate_file(str(ros), ValidationOptions(escapes=False)),
        validate_file(str(inline), ValidationOptions(escapes=False)),
    )
    assert a.error is None and a.status == b.status and a.index_min == pytest.approx(b.index_min, abs=1e-12)


def _bad(tmp_path: Path, text: str) -> InputError:
    ros = tmp_path / "bad.ros.yaml"
    ros.write_text(textwrap.dedent(text))
    with pytest.raises(InputError) as info:
        load_ros_programme(ros)
    return info.value


POINT = "- positions: [0.68, 0.68, 0.68, 0.68, 0.68, 0.68]\n  time_from_start: {sec: 0, nanosec: 0}\n"
NAMES = "joint_names: [leg1_active, leg2_active, leg3_active, leg4_active, leg5_active, leg6_active]\n"


@pytest.mark.parametrize(
    ("text", "line", "fragment"),
    [
        ("joint_names: [a, b]\npoints:\n" + POINT + POINT, 1, "joint_names: no 'leg1_active'"),
        (
            NAMES + "points:\n" + POINT + "- positions: [0.68, 0.68]\n  time_from_start: {sec: 1, nanosec: 0}\n",
            5,
            "points[1].positions: expected 6 numbers",
        ),
        (
            NAMES + "points:\n" + POINT + "- positions: [0.7, 0.7, 0.7, 0.7, 0.7, 0.7]\n  time_from_start: {sec: 1}\n",
            6,
            "points[1].time_from_start: missing key 'nanosec'",
        ),
        (NAMES + "points:\n" + POINT + POINT, 5, "points[1].time_from_start: 0 s is not after the previous 0 s"),
        (
            NAMES
            + "points:\n"
            + POINT
            + "- positions: [0.7, 0.7, 0.7, 0.7, 0.7, 0.7]\n  time_from_strat: {sec: 1, nanosec: 0}\n",
            6,
            "did you mean 'time_from_start'",
        ),
        (
            "joint_trajectory: {joint_names: [], points: []}\n"
            "multi_dof_joint_trajectory: {joint_names: [], points: []}\n",
            1,
            "RobotTrajectory: neither has points",
        ),
    ],
)
def test_bad_ros_files_are_located(tmp_path: Path, text: str, line: int, fragment: str) -> None:
    error = _bad(tmp_path, text)
    assert error.line == line and fragment in str(error), str(error)


def test_robot_file_maps_joint_names(tmp_path: Path) -> None:
    from importlib import resources

    from hexa_check.robot.loader import parse_robot
    from hexa_check.trajectory.ros import load_ros_document, ros_motion

    text = resources.files("hexa_check.robot.builtin").joinpath("hexa.yaml").read_text("utf-8")
    robot = parse_robot(
        load_yaml_text(text + "ros: {joint_names: [a1, a2, a3, a4, a5, a6]}\n", "r.yaml", "robot file"), "r.yaml"
    )
    assert robot.ros_joint_names == ("a1", "a2", "a3", "a4", "a5", "a6")
    ros = tmp_path / "m.ros.yaml"
    ros.write_text(
        "joint_names: [a6, a5, a4, a3, a2, a1]\npoints:\n"
        + POINT
        + "- positions: [0.6, 0.62, 0.64, 0.66, 0.68, 0.7]\n  time_from_start: {sec: 1, nanosec: 0}\n"
    )
    motion = ros_motion(load_ros_document(ros), robot)
    from hexa_check.kinematics.inverse import leg_limits

    assert np.abs(leg_limits(robot, motion.poses[1:]).joints[0] - [0.7, 0.68, 0.66, 0.64, 0.62, 0.6]).max() < 1e-9
    with pytest.raises(InputError, match=r"ros\.joint_names: expected six joint names"):
        parse_robot(load_yaml_text(text + "ros: {joint_names: [a1]}\n", "r.yaml", "robot file"), "r.yaml")
