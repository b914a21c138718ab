"""The MuJoCo backend: simulated seconds per wall second on the shipped programmes (target >= 5x):
the Hexa's four, and the 6-UPS hexapod's and 6-PUS linear Hexa's safe programmes on their robots.

Each programme runs in-process under the supervisor with ``--backend mujoco`` (the model compiled
once beforehand, numba kernels warm): best of three runs, for the supervised loop alone (physics
and the supervisor's per-cycle direct kinematics and index) and for the whole ``simulate`` call
(sampling, loop, physics analysis and findings). The kinematic backend is timed the same way.
The machine is shared: the loop is also timed in CPU seconds of this process (``process_time``),
which other processes' load changes much less than the wall clock.
"""

from __future__ import annotations

import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PROGRAMMES = ("fig3_escape", "braking_fast_approach", "singular_crossing", "pick_place_safe")
#: the other architectures' shipped safe programmes, each on its built-in robot (6-UPS, 6-PUS)
OTHER_ARCHITECTURES = (("hexapod", "hexapod_safe"), ("linear_hexa", "linear_hexa_safe"))
TARGET = 5.0
REPEATS = 3


def main() -> None:
    from hexa_check.backends.mujoco_backend import compiled_model
    from hexa_check.physics.mjcf import TIMESTEP_S
    from hexa_check.robot.loader import load_robot
    from hexa_check.sampling import sample_trajectory
    from hexa_check.simulation import make_backend, simulate_trajectory
    from hexa_check.supervisor import Supervisor
    from hexa_check.trajectory import load_trajectory
    from hexa_check.validation import ValidationOptions

    start = time.perf_counter()
    for robot_name in ("hexa", *(r for r, _ in OTHER_ARCHITECTURES)):
        compiled_model(load_robot(robot_name))
    compiled_ms = (time.perf_counter() - start) * 1e3
    print(f"MuJoCo models (hexa, hexapod, linear_hexa) compiled in {compiled_ms:.0f} ms; step {TIMESTEP_S * 1e3:g} ms")
    print(f"{'programme':24} {'sim [s]':>8} {'loop x':>8} {'loop x CPU':>11} {'simulate x':>11} {'kinematic x':>12}")
    ratios = []
    for robot_name, name in [("hexa", p) for p in PROGRAMMES] + list(OTHER_ARCHITECTURES):
        robot = load_robot(robot_name)
        trajectory = load_trajectory(str(ROOT / "trajectories" / f"{name}.yaml"))
        simulate_trajectory(robot, trajectory, ValidationOptions(backend="mujoco"))  # warm-up
        samples = sample_trajectory(robot, trajectory)
        loop, cpu, whole, kinematic, simulated = [], [], [], [], 0.0
        for _ in range(REPEATS):
            backend = make_backend(robot, "mujoco", samples.period_s)
            t0, c0 = time.perf_counter(), time.process_time()
            run = Supervisor(robot, backend, robot.escape_locks).run(
                samples.times, samples.joints, samples.joint_velocity, samples.joint_acceleration, samples.poses[0]
            )
            loop.append(time.perf_counter() - t0)
            cpu.append(time.process_time() - c0)
            simulated = float(run.log["t"][-1])
            t0 = time.perf_counter()
            simulate_trajectory(robot, trajectory, ValidationOptions(backend="mujoco"))
            whole.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            simulate_trajectory(robot, trajectory, ValidationOptions(backend="kinematic"))
            kinematic.append(time.perf_counter() - t0)
        ratios.append(simulated / min(whole))
        print(
            f"{name:24} {simulated:8.2f} {simulated / min(loop):7.1f}x {simulated / min(cpu):10.1f}x "
            f"{simulated / min(whole):10.1f}x "
            f"{simulated / min(kinematic):11.1f}x"
        )
    verdict = "meets" if min(ratios) >= TARGET else "MISSES"
    print(f"lowest end-to-end ratio {min(ratios):.1f}x real time: {verdict} the target of {TARGET:g}x")


if __name__ == "__main__":
    main()
