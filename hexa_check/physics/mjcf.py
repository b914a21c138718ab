"""MJCF (MuJoCo XML) model of the Hexa, generated from the robot file.

The tree mirrors :mod:`hexa_check.robot.urdf` (docs/domain.md, "The robot"), closed the MuJoCo way:

- per leg a body ``leg{i}_arm`` at A_i with frame F_i = [e1_i, e2_i, u_i] and a hinge
  ``leg{i}_active`` about its local z (the drive axis): the MuJoCo angle is q_i itself;
- a body ``leg{i}_rod`` at the elbow (local x = a_i) with the universal joint as two hinges,
  ``leg{i}_u1`` about the arm's z and ``leg{i}_u2`` about the cross's y (the URDF's R-U-S
  convention: rod frame = arm frame Rz(a1) Ry(a2), x along the rod). The body frame is the rod
  frame at the home pose, so both hinge angles are zero there; the site ``leg{i}_rod_end`` sits
  at local x = l_i;
- the platform a free body (``platform``, freejoint) with sites ``platform_joint{i}`` at c_i;
  the payload, when used, is a child body welded to it;
- the six spherical joints as ``connect`` equalities between ``leg{i}_rod_end`` and
  ``platform_joint{i}`` (site form: no reliance on the reference configuration). 6 legs x 3
  tree DOF + 6 platform DOF - 6 x 3 closure rows = the 6 actuated DOF: no redundant rows.

Constraint softness: ``solref`` = (2 timesteps, damping ratio 1), the stiffest MuJoCo accepts
without disabling its safety clamp, and ``solimp`` = (0.9999, 0.9999, 0.001): impedance 0.9999
at any violation, i.e. the constraint force is 99.99 % of the force that removes the violation
in one time constant. The closure error this leaves is measured along every run (JSON
``loop_closure_error_max_m``; tests: below 1e-4 m on every shipped programme).

Servos: a ``position`` actuator (kp), a ``velocity`` actuator (kd) and a ``motor`` (the torque
feed-forward) per arm, driven by the backend; the joint's ``actuatorfrcrange`` clamps their sum to
``actuators.torque`` (no clamp when the file has none). Gravity is 9.81 m/s^2 along +z: +z
points from the base towards the platform (down for the hanging robot, docs/domain.md). The
integrator is ``implicitfast`` (velocity-dependent forces, here the kd term, implicit).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.physics.mjcf_parts import (  # re-exported: the backend and tests read them here
    GRAVITY_M_S2,
    SOLIMP,
    SOLREF_DAMPING,
    SOLREF_STEPS,
    TIMESTEP_S,
    ModelOptions,
    _comment,
    _inertial,
    _n,
    _q,
    _quat,
    _ry,
    _rz,
    _torque_limits,
    _v,
    platform_and_closures,
)
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

__all__ = ["GRAVITY_M_S2", "SOLIMP", "SOLREF_DAMPING", "SOLREF_STEPS", "TIMESTEP_S", "ModelOptions", "mjcf_text",
           "rod_frame_offsets", "write_mjcf"]  # fmt: skip


def rod_frame_offsets(robot: Robot) -> tuple[FloatArray, FloatArray]:
    """Universal angles (a1, a2) [rad], each shape (6,), at the home pose: rod = arm Rz(a1) Ry(a2)."""
    from hexa_check.kinematics.inverse import arm_frames, solve_legs

    legs = solve_legs(robot, robot.home_pose)
    return _universal_angles(legs.rods[0], arm_frames(robot, legs.elbows))


def _universal_angles(rods: FloatArray, frames: tuple[FloatArray, ...]) -> tuple[FloatArray, FloatArray]:
    """(a1, a2) [rad] of rod directions ``rods`` (6, 3) in arm frames (x, y, z), each (1, 6, 3)."""
    x, y, z = (f[0] for f in frames)
    d = np.stack([np.sum(rods * x, -1), np.sum(rods * y, -1), np.sum(rods * z, -1)], -1)
    return np.arctan2(d[:, 1], d[:, 0]), -np.arcsin(np.clip(d[:, 2], -1.0, 1.0))


def mjcf_text(robot: Robot, options: ModelOptions | None = None) -> str:
    """The MJCF (XML text) of ``robot``, SI units. Raises HexaCheckError without ``dynamics``.

    6-UPS and 6-PUS robots: :func:`hexa_check.physics.mjcf_prismatic.prismatic_mjcf_text`.
    """
    options = options or ModelOptions()
    if robot.prismatic:
        from hexa_check.physics.mjcf_prismatic import prismatic_mjcf_text

        return prismatic_mjcf_text(robot, options)
    g = robot.hexa
    dyn = robot.dynamics
    if dyn is None:
        raise HexaCheckError(
            f"{robot.file}: the robot file has no 'dynamics' block (masses and inertias); "
            "a physics model needs one, see robot/builtin/hexa.yaml"
        )
    kp = robot.servo.stiffness if options.stiffness is None else options.stiffness
    kd = robot.servo.damping if options.damping is None else options.damping
    limits = _torque_limits(robot, options)
    a1, a2 = rod_frame_offsets(robot)
    payload = dyn.payload if options.payload else None
    lines = [
        f"<mujoco model={_q(robot.name)}>",
        "  <!-- hexa-check MJCF export (hexa_check/physics/mjcf.py): SI units; +z from the base towards the",
        f"       platform, gravity along +z. Robot file: {_comment(robot.file)}. Payload: "
        f"{'welded' if payload is not None else 'none'}. Servo kp {_n(kp)} N m/rad, kd {_n(kd)} N m s/rad;",
        "       servo{i}_ff carries the torque feed-forward hexa-check computes each cycle (0 when used alone). -->",
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{_n(options.timestep_s)}" gravity="0 0 {_n(GRAVITY_M_S2)}" integrator="implicitfast"'
        ' jacobian="dense">',
        '    <flag contact="disable" limit="disable" frictionloss="disable"/>  <!-- none in this model -->',
        "  </option>",
        "  <worldbody>",
    ]
    for k in range(6):
        i = k + 1
        F = np.column_stack([g.arm_zero[k], g.arm_normal[k], g.drive_axes[k]])
        R_rod = _rz(a1[k]) @ _ry(a2[k])
        axis_u1 = _ry(a2[k]).T @ np.array([0.0, 0.0, 1.0])
        frc = "" if limits is None else f' actuatorfrcrange="{_n(-limits[k])} {_n(limits[k])}"'
        lines += [
            f'    <body name="leg{i}_arm" pos="{_v(g.base_joints[k])}" quat="{_v(_quat(F))}">',
            f'      <joint name="leg{i}_active" type="hinge" axis="0 0 1"{frc}/>',
            f"      {_inertial(dyn.arm)}",
            f'      <body name="leg{i}_rod" pos="{_n(g.arm_lengths[k])} 0 0" quat="{_v(_quat(R_rod))}">',
            f'        <joint name="leg{i}_u1" type="hinge" axis="{_v(axis_u1)}"/>',
            f'        <joint name="leg{i}_u2" type="hinge" axis="0 1 0"/>',
            f"        {_inertial(dyn.rod)}",
            f'        <site name="leg{i}_rod_end" pos="{_n(g.rod_lengths[k])} 0 0"/>',
            "      </body>",
            "    </body>",
        ]
    return "\n".join(lines + platform_and_closures(robot, options, kp, kd)) + "\n"


def write_mjcf(robot: Robot, path: str | Path, options: ModelOptions | None = None) -> Path:
    """Write :func:`mjcf_text` to ``path`` atomically."""
    from hexa_check.atomic import write_text_atomic

    return write_text_atomic(path, mjcf_text(robot, options))
