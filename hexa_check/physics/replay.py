"""``replay --backend mujoco``: drive the simulated Hexa with a recorded joint log as servo targets.

Each logged row is one controller cycle's setpoint (the log's period, which must be even within
1 %: a controller logs at its cycle; only the last interval may be shorter); the MuJoCo backend
follows them with its servos, starting at rest at the first row. The *simulated* joints are then
audited like a log from the robot, and compared with the log: the tracking error (platform and
joints), torques, saturation and loop closure of the simulation.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from hexa_check.errors import InputError
from hexa_check.joint_log import JointLog
from hexa_check.physics.analysis import PhysicsResult, analyse
from hexa_check.robot.model import Robot

#: Largest relative deviation of a log interval from the median one.
EVEN_TOLERANCE = 0.01


def simulate_log(robot: Robot, log: JointLog, model_options: Any = None) -> tuple[JointLog, PhysicsResult]:
    """The joint log the simulated robot produces when ``log`` drives its servos, and the physics digest."""
    from hexa_check.backends.mujoco_backend import MujocoBackend, compiled_model
    from hexa_check.kinematics.direct import direct_kinematics

    steps = np.diff(log.times)
    period = float(np.median(steps))
    off = np.abs(steps - period) > EVEN_TOLERANCE * period
    if off.size and steps[-1] < period:
        off[-1] = False  # a last, shorter interval (the log ends mid-cycle) runs as a full cycle
    uneven = np.flatnonzero(off)
    if uneven.size:
        row = int(uneven[0]) + 1
        raise InputError(
            f"replay --backend mujoco: the log's interval {steps[row - 1]:.6g} s differs from its median "
            f"{period:.6g} s by more than {EVEN_TOLERANCE:.0%}; expected one row per controller cycle",
            log.file,
            int(log.lines[row]),
        )
    backend = MujocoBackend(robot, period, compiled_model(robot, model_options))
    measured = [backend.start(log.joints[0])]
    measured += [backend.cycle(q) for q in log.joints[1:]]
    joints = np.array(measured)
    poses = direct_kinematics(robot, joints).poses
    cycles: dict[str, np.ndarray] = {"t": log.times, "state": np.zeros(log.times.size, dtype=np.int8), "pose": poses,
              "index": np.full(log.times.size, np.nan)}  # fmt: skip
    physics = analyse(robot, cycles, backend.log.arrays(), backend.compiled.torque_limits, backend.compiled.timestep_s)
    return JointLog(log.file, log.times, joints, log.lines), physics
