"""The proven path lengths per controller period (hexa_check.timing.envelope) against the motion
itself: the polyline through 40 poses of each period (never longer than the path) may not exceed
them. An audit found three false bounds: a rebuilt spline with other end conditions than the
executed (clamped) one, the chord slope of a two-row step (the clamped cubic is 1.5x faster in
its middle), the step-local clock of a step that shares its spline with the one before; and the
TCP's lengths used for the platform with a tool."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.braking.path_stop import programme_poses
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.timing.envelope import period_lengths
from hexa_check.trajectory import load_trajectory

HEAD = "version: 1\nrobot: hexapod\nunits: {{length: mm, angle: deg}}\n{tool}start: {start}\nsegments:\n"
CASES = {
    "two_rows": (
        "",
        "[0, 0, 500, 0, 0, 0]",
        "  - samples: {times: [0, 1.0], poses: [[0, 0, 500, 0, 0, 0], [0, 0, 540, 0, 0, 0]]}\n  - dwell: 0.1\n",
    ),
    "shared_spline": (
        "",
        "[0, 0, 500, 0, 0, 0]",
        "  - samples: {times: [0, 0.2, 0.4, 0.6], poses: [[0, 0, 500, 0, 0, 0], [0, 0, 502, 0, 0, 0],"
        " [0, 0, 506, 0, 0, 0], [0, 0, 510, 0, 0, 0]]}\n"
        "  - samples: {times: [0, 0.2, 0.4, 0.6, 0.8], poses: [[0, 0, 510, 0, 0, 0], [0, 0, 514, 0, 0, 0],"
        " [0, 0, 518, 0, 0, 0], [0, 0, 519, 0, 0, 0], [0, 0, 519, 0, 0, 0]]}\n  - dwell: 0.1\n",
    ),
    "turn_about_the_tcp": (
        "tool: [0, 0, 600, 0, 0, 0]\n",
        "[0, 0, 1100, 0, 0, 0]",
        "  - linear: {to: [0, 0, 1100, 8, 0, 0], angular_speed: 5}\n  - dwell: 0.1\n",
    ),
}
POINTS = 40  #: poses per period for the polyline


@pytest.mark.parametrize("case", sorted(CASES))
def test_no_period_travels_further_than_its_proven_length(case: str, tmp_path: Path) -> None:
    tool, start, body = CASES[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(HEAD.format(tool=tool, start=start) + body)
    samples = sample_trajectory(load_robot("hexapod"), load_trajectory(path))
    length_x, length_rot, _ = period_lengths(samples.pieces, samples.times, samples.tool)
    n = samples.times.size - 1
    t = (samples.times[:-1, None] + np.diff(samples.times)[:, None] * np.linspace(0, 1, POINTS + 1)).ravel()
    poses = programme_poses(samples, t).reshape(n, POINTS + 1, 6)  # the platform's poses
    travel = np.linalg.norm(np.diff(poses[:, :, :3], axis=1), axis=2).sum(axis=1)
    from scipy.spatial.transform import Rotation  # R = Rz(yaw) Ry(pitch) Rx(roll): intrinsic ZYX

    rpy = poses[:, :, 3:]
    R = Rotation.from_euler("ZYX", np.stack([rpy[..., 2], rpy[..., 1], rpy[..., 0]], axis=-1).reshape(-1, 3))
    ends = np.arange(R.__len__()).reshape(n, POINTS + 1)
    turn = (R[ends[:, :-1].ravel()].inv() * R[ends[:, 1:].ravel()]).magnitude().reshape(n, POINTS).sum(axis=1)
    rounding = 1e-12  # [m, rad]: differences of poses of about 1 m
    assert np.all(travel <= length_x * (1 + 1e-6) + rounding), float(np.max(travel - length_x))
    assert np.all(turn <= length_rot * (1 + 1e-6) + rounding), float(np.max(turn - length_rot))
    assert travel.max() > 1e-6  # the programme moves: the check is not empty
