"""MJCF (MuJoCo XML) model of a 6-UPS (Gough-Stewart) or 6-PUS robot, generated from the robot file.

The tree mirrors :mod:`hexa_check.robot.urdf_prismatic` (same joint and site names as the Hexa's
model, :mod:`hexa_check.physics.mjcf`, so the MuJoCo backend drives every architecture alike):

- 6-UPS, per leg: a body ``leg{i}_cylinder`` at the base joint A_i in the mount frame M_i (x along
  the leg at the home pose, :func:`hexa_check.robot.urdf_prismatic.home_leg_frames`) with the
  universal joint as two hinges, ``leg{i}_u1`` about its z and ``leg{i}_u2`` about the rotated y
  (both 0 at home); a child body ``leg{i}_piston`` with the actuated slide ``leg{i}_active`` along
  x whose MuJoCo value is the leg length |C_i - A_i| [m] itself (``ref`` = the home length, the
  body placed there); the site ``leg{i}_rod_end`` at the piston's origin, the spherical joint.
- 6-PUS, per leg: a body ``leg{i}_slider`` on the rail (frame x along u_i) with the actuated slide
  ``leg{i}_active`` whose value is the slider position q_i [m] (B_i = A_i + q_i u_i; ``ref`` = q at
  home); a child body ``leg{i}_rod`` at B_i in the frame M_i with the universal hinges
  ``leg{i}_u1``, ``leg{i}_u2``; the site ``leg{i}_rod_end`` at local x = l_i.
- the platform, the six ``connect`` equalities (the spherical joints) and the servos as the Hexa's
  (:func:`hexa_check.physics.mjcf.platform_and_closures`). 6 legs x 3 tree DOF + 6 platform DOF -
  6 x 3 closure rows = the 6 actuated DOF.

The model at its reference configuration (qpos0) is the home pose, assembled: every loop closed.
Bodies carry the robot file's ``dynamics`` (6-UPS: cylinder and piston; 6-PUS: slider and rod, in
the frames above). Servos act along the slides: kp [N/m], kd [N s/m], the feed-forward and the
clamp ``actuators.force`` [N].
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.physics.mjcf_parts import (
    GRAVITY_M_S2,
    ModelOptions,
    _comment,
    _inertial,
    _n,
    _q,
    _quat,
    _torque_limits,
    _v,
    platform_and_closures,
)
from hexa_check.robot.model import PusGeometry, Robot, UpsGeometry

FloatArray = NDArray[np.float64]


def prismatic_mjcf_text(robot: Robot, options: ModelOptions | None = None) -> str:
    """The MJCF (XML text) of a 6-UPS or 6-PUS ``robot``, SI units. Raises HexaCheckError without ``dynamics``."""
    from hexa_check.kinematics import kernels
    from hexa_check.kinematics.inverse import solve_legs
    from hexa_check.robot.urdf_prismatic import frame_with_x, home_leg_frames

    options = options or ModelOptions()
    g = robot.geometry
    if not isinstance(g, UpsGeometry | PusGeometry):
        raise TypeError(f"robot {robot.name} is {robot.architecture}, not 6-UPS or 6-PUS")
    dyn = robot.dynamics
    if dyn is None:
        builtin = "hexapod" if isinstance(g, UpsGeometry) else "linear_hexa"
        raise HexaCheckError(
            f"{robot.file}: the robot file has no 'dynamics' block (masses and inertias); "
            f"a physics model needs one, see robot/builtin/{builtin}.yaml"
        )
    legs = solve_legs(robot, robot.home_pose)
    if legs.status[0] != kernels.STATUS_OK:
        raise HexaCheckError(f"robot {robot.name}: the home pose is not reachable, no MuJoCo model")
    q_home = legs.joints[0]
    kp = robot.servo.stiffness if options.stiffness is None else options.stiffness
    kd = robot.servo.damping if options.damping is None else options.damping
    limits = _torque_limits(robot, options)
    payload = dyn.payload if options.payload else None
    M = home_leg_frames(robot)
    what = "the leg length" if isinstance(g, UpsGeometry) else "the slider position"
    lines = [
        f"<mujoco model={_q(robot.name)}>",
        "  <!-- hexa-check MJCF export (hexa_check/physics/mjcf_prismatic.py): SI units; +z from the base towards",
        f"       the platform, gravity along +z. {robot.architecture} robot; leg{{i}}_active is a slide whose value is",
        f"       {what} [m]. Robot file: {_comment(robot.file)}. Payload: "
        f"{'welded' if payload is not None else 'none'}. Servo kp {_n(kp)} N/m, kd {_n(kd)} N s/m;",
        "       servo{i}_ff carries the force feed-forward hexa-check computes each cycle (0 when used alone). -->",
        '  <compiler angle="radian" autolimits="true"/>',
        f'  <option timestep="{_n(options.timestep_s)}" gravity="0 0 {_n(GRAVITY_M_S2)}" integrator="implicitfast"'
        ' jacobian="dense">',
        '    <flag contact="disable" limit="disable" frictionloss="disable"/>  <!-- none in this model -->',
        "  </option>",
        "  <worldbody>",
    ]
    for k in range(6):
        i = k + 1
        frc = "" if limits is None else f' actuatorfrcrange="{_n(-limits[k])} {_n(limits[k])}"'
        slide = f'<joint name="leg{i}_active" type="slide" axis="1 0 0" ref="{_n(q_home[k])}"{frc}/>'
        if isinstance(g, UpsGeometry):
            lines += [
                f'    <body name="leg{i}_cylinder" pos="{_v(g.base_joints[k])}" quat="{_v(_quat(M[k]))}">',
                f'      <joint name="leg{i}_u1" type="hinge" axis="0 0 1"/>',
                f'      <joint name="leg{i}_u2" type="hinge" axis="0 1 0"/>',
                f"      {_inertial(dyn.arm)}",
                f'      <body name="leg{i}_piston" pos="{_n(q_home[k])} 0 0">',
                f"        {slide}",
                f"        {_inertial(dyn.rod)}",
                f'        <site name="leg{i}_rod_end" pos="0 0 0"/>',
                "      </body>",
                "    </body>",
            ]
        else:
            R_rail = frame_with_x(g.rail_directions[k])
            slider_at_home = g.rail_points[k] + q_home[k] * g.rail_directions[k]
            lines += [
                f'    <body name="leg{i}_slider" pos="{_v(slider_at_home)}" quat="{_v(_quat(R_rail))}">',
                f"      {slide}",
                f"      {_inertial(dyn.arm)}",
                f'      <body name="leg{i}_rod" quat="{_v(_quat(R_rail.T @ M[k]))}">',
                f'        <joint name="leg{i}_u1" type="hinge" axis="0 0 1"/>',
                f'        <joint name="leg{i}_u2" type="hinge" axis="0 1 0"/>',
                f"        {_inertial(dyn.rod)}",
                f'        <site name="leg{i}_rod_end" pos="{_n(g.rod_lengths[k])} 0 0"/>',
                "      </body>",
                "    </body>",
            ]
    return "\n".join(lines + platform_and_closures(robot, options, kp, kd)) + "\n"


def universal_angles(robot: Robot, rods: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The MuJoCo universal angles (u1, u2) [rad], each shape (6,), of unit leg (rod) directions
    ``rods`` (6, 3) in the base frame: d = M_i^T s_i = (cos u1 cos u2, sin u1 cos u2, -sin u2)."""
    from hexa_check.robot.urdf_prismatic import home_leg_frames

    d = np.einsum("kji,kj->ki", home_leg_frames(robot), rods)
    return np.arctan2(d[:, 1], d[:, 0]), -np.arcsin(np.clip(d[:, 2], -1.0, 1.0))
