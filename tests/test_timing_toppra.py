"""Move timing against TOPP-RA, the time-optimal parametrisation under joint velocity and acceleration limits.

TOPP-RA knows no jerk limit, so no jerk-limited timing within the same limits can be faster: its
duration is a lower bound for ours. Ours keeps a reserve and one bound on the path acceleration
for the whole move, so it is slower; the test also bounds how much, so that the timing does not
drift into a conservatism that would hide braking problems at the speeds the robot really runs.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hexa_check.kinematics.inverse import leg_limits
from hexa_check.robot.loader import load_robot
from hexa_check.sampling import sample_trajectory
from hexa_check.trajectory import load_trajectory

MOVES = [  # (start, target) [mm, deg]: translations, a tilt, a twist, mixed
    ("[0, 0, 420, 0, 0, 0]", "[80, 0, 420, 0, 0, 0]"),
    ("[0, 0, 420, 0, 0, 0]", "[-60, 40, 500, 0, 0, 30]"),
    ("[0, 0, 420, 0, 0, 0]", "[0, 0, 420, 15, -10, 20]"),
    ("[30, -20, 450, 5, 5, 0]", "[-40, 30, 380, -5, 10, 15]"),
    ("[0, 0, 380, 0, 0, 0]", "[0, 0, 520, 0, 0, 0]"),
]


def _toppra_duration(robot, q: np.ndarray, s: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    ta = pytest.importorskip("toppra")
    import toppra.algorithm as algo
    import toppra.constraint as constraint

    ta.setup_logging("WARNING")
    lim = robot.motion_limits
    constraints = [
        constraint.JointVelocityConstraint(np.column_stack([-lim.velocity, lim.velocity])),
        constraint.JointAccelerationConstraint(np.column_stack([-lim.acceleration, lim.acceleration])),
    ]
    instance = algo.TOPPRA(
        constraints,
        ta.SplineInterpolator(s, q),
        gridpoints=np.linspace(0, 1, 801),
        parametrizer="ParametrizeConstAccel",
    )
    trajectory = instance.compute_trajectory(0, 0)
    assert trajectory is not None, "TOPP-RA found no parametrisation"
    return float(trajectory.duration)


@pytest.mark.parametrize(("start", "target"), MOVES)
def test_a_move_at_the_robots_limits_is_never_faster_than_toppra(tmp_path: Path, start: str, target: str) -> None:
    robot = load_robot("hexa")
    path = tmp_path / "move.yaml"
    path.write_text(
        "version: 1\nrobot: hexa\nunits: {length: mm, angle: deg}\n"
        f"start: {start}\nsegments:\n  - linear: {{to: {target}, speed: 20000, angular_speed: 20000}}\n"
    )
    samples = sample_trajectory(robot, load_trajectory(path))
    piece = samples.pieces[0]
    s = np.linspace(0.0, 1.0, 401)
    q = np.unwrap(leg_limits(robot, piece.path.poses(s)).joints, axis=0)
    optimum = _toppra_duration(robot, q, s)
    assert piece.duration_s >= optimum * (1.0 - 2e-3)  # TOPP-RA's grid costs it a little
    assert piece.duration_s <= 2.0 * optimum  # measured 1.46 to 1.94
    lim = robot.motion_limits
    assert np.all(np.abs(samples.joint_velocity) <= lim.velocity * (1 + 1e-6))
    assert np.all(np.abs(samples.joint_acceleration) <= lim.acceleration * (1 + 1e-3))
