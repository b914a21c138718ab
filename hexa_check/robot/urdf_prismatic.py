"""URDF export of the open kinematic tree of a 6-UPS (Gough-Stewart) or 6-PUS robot.

Same conventions and frame names as the Hexa's export (:mod:`hexa_check.robot.urdf`), so that
:func:`hexa_check.robot.urdf.loop_closures` and :mod:`hexa_check.robot.pinocchio_model` serve
every architecture:

- 6-UPS, per leg: a universal joint at the base joint A_i, ``leg{i}_u1`` (local z) + ``leg{i}_u2``
  (local y), mounted in a fixed frame M_i whose x is the leg's direction at the home pose; the
  cylinder; the actuator ``leg{i}_active``, prismatic along the cylinder's x, its value the leg
  length |C_i - A_i| [m] (stroke limits); the piston, whose origin is the frame ``leg{i}_rod_end``.
- 6-PUS, per leg: the actuator ``leg{i}_active``, prismatic along the rail direction u_i at the
  rail point A_i, its value the slider position q_i [m] (B_i = A_i + q_i u_i, slider limits); the
  universal joint ``leg{i}_u1`` + ``leg{i}_u2`` on the slider, mounted in M_i (x along the rod at
  home); the rod, ``leg{i}_rod_end`` at its local (l_i, 0, 0).

Leg 1 carries the platform through the spherical joint ``leg1_sph_z``, ``leg1_sph_y``,
``leg1_sph_x`` (mounted so that its angles are 0 at home, away from its gimbal lock); legs 2..6
end in ``leg{i}_rod_end`` that must coincide with ``platform_joint{i}`` (five loop closures).
With the universal angles 0 at home the universal joints are far from their own gimbal lock
(rod perpendicular to its home direction).
"""

from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.model import PusGeometry, Robot, UpsGeometry

FloatArray = NDArray[np.float64]


def frame_with_x(x: NDArray[np.float64]) -> FloatArray:
    """A rotation matrix, shape (3, 3), whose first column is the unit vector ``x``.

    z is the base z made orthogonal to x (the base x when x is within ~25 deg of vertical), y = z cross x.
    """
    x = np.asarray(x, dtype=float) / np.linalg.norm(x)
    ref = np.array([0.0, 0.0, 1.0]) if abs(x[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    z = ref - (ref @ x) * x
    z /= np.linalg.norm(z)
    return np.column_stack([x, np.cross(z, x), z])


def home_leg_frames(robot: Robot) -> FloatArray:
    """M_i, shape (6, 3, 3): the universal joints' mount frames (base frame), x along leg i at home."""
    legs = solve_legs(robot, robot.home_pose)
    if not np.all(np.isfinite(legs.rods[0])):
        from hexa_check.errors import HexaCheckError

        raise HexaCheckError(f"robot {robot.name}: the home pose is not reachable, no URDF mount frames")
    return np.stack([frame_with_x(legs.rods[0, k]) for k in range(6)])


def spherical_mount_rotation(robot: Robot) -> FloatArray:
    """Fixed rotation, shape (3, 3), of leg 1's spherical joint in its rod frame: angles 0 at home.

    The rod (UPS: piston) frame at home is M_1 (universal angles 0; prismatic joints do not rotate).
    """
    return home_leg_frames(robot)[0].T @ rpy_to_matrix(robot.home_pose[3:])


def prismatic_urdf_text(robot: Robot) -> str:
    """The URDF (XML text) of a 6-UPS or 6-PUS ``robot``'s open tree, SI units (m, rad, kg, s)."""
    from hexa_check.robot import urdf_parts as u

    g = robot.geometry
    if not isinstance(g, UpsGeometry | PusGeometry):
        raise TypeError(f"robot {robot.name} is {robot.architecture}, not 6-UPS or 6-PUS")
    ups = isinstance(g, UpsGeometry)
    dyn = robot.dynamics
    pairs = "\n".join(f"       {a} == {b} (position, 3D)" for a, b in u.loop_closures(robot))
    actuator = (
        "leg1_active .. leg6_active: prismatic, the leg length |C_i - A_i| [m] (stroke limits)"
        if ups
        else "leg1_active .. leg6_active: prismatic along the rail, the slider position q_i [m] (slider limits)"
    )
    bodies = "cylinder and piston" if ups else "slider and rod"
    mass_note = (
        f"Inertial tags: masses from the robot file's dynamics ({bodies} in their own frames)."
        if dyn
        else f"Inertial tags: PLACEHOLDERS (mass {u.num(u.PLACEHOLDER_MASS_KG)} kg, inertia "
        f"{u.num(u.PLACEHOLDER_INERTIA_KG_M2)} kg m^2): the robot file has no leg dynamics; not physical."
    )
    forces = dyn.torque_limits if dyn is not None and dyn.torque_limits is not None else None
    base_body, platform_body = (dyn.arm, dyn.rod) if dyn is not None else (None, None)
    lines = [
        '<?xml version="1.0"?>',
        "<!--",
        f"  hexa-check URDF export of robot {u._comment(robot.name)} ({u._comment(robot.file)}).",
        f"  Source of the numbers: {u._comment(robot.source)}",
        f"  OPEN TREE of a closed-chain {robot.architecture} robot. Leg 1 carries the platform; the five",
        "  loop closures below are NOT in this file and must be added as constraints:",
        pairs,
        f"  {actuator}.",
        "  Passive joints carry limits [-pi, pi]; their real limits are cones (robot file).",
        "  Active joints: effort 0 means the robot file gives no force limit."
        if forces is None
        else "  Active joints: effort = the robot file's force limit [N].",
        f"  {mass_note}",
        "  Intermediate links of the universal and spherical joints are massless (no inertial).",
        "-->",
        f"<robot name={quoteattr(robot.name)}>",
        '  <link name="base"/>',
    ]
    M = home_leg_frames(robot)
    for k in range(6):
        i = k + 1
        lo, hi = robot.joint_limits[k]
        effort = 0.0 if forces is None else float(forces[k])
        active = (float(lo), float(hi), effort, float(robot.motion_limits.velocity[k]))
        if isinstance(g, UpsGeometry):
            lines += [
                u._joint(f"leg{i}_u1", "base", f"leg{i}_cross", g.base_joints[k], u.matrix_to_urdf_rpy(M[k]), "z"),
                f'  <link name="leg{i}_cross"/>',
                u._joint(f"leg{i}_u2", f"leg{i}_cross", f"leg{i}_cylinder", None, None, "y"),
                u._link(f"leg{i}_cylinder", base_body),
                _prismatic(f"leg{i}_active", f"leg{i}_cylinder", f"leg{i}_rod", None, None, active),
                u._link(f"leg{i}_rod", platform_body),
                u._joint(f"leg{i}_rod_end_mount", f"leg{i}_rod", f"leg{i}_rod_end", None, None),
                f'  <link name="leg{i}_rod_end"/>',
            ]
        else:
            R_rail = frame_with_x(g.rail_directions[k])
            lines += [
                _prismatic(
                    f"leg{i}_active", "base", f"leg{i}_slider", g.rail_points[k], u.matrix_to_urdf_rpy(R_rail), active
                ),
                u._link(f"leg{i}_slider", base_body),
                u._joint(
                    f"leg{i}_u1", f"leg{i}_slider", f"leg{i}_cross", None, u.matrix_to_urdf_rpy(R_rail.T @ M[k]), "z"
                ),
                f'  <link name="leg{i}_cross"/>',
                u._joint(f"leg{i}_u2", f"leg{i}_cross", f"leg{i}_rod", None, None, "y"),
                u._link(f"leg{i}_rod", platform_body, placeholder_com=(0.5 * g.rod_lengths[k], 0.0, 0.0)),
                u._joint(f"leg{i}_rod_end_mount", f"leg{i}_rod", f"leg{i}_rod_end", (g.rod_lengths[k], 0.0, 0.0), None),
                f'  <link name="leg{i}_rod_end"/>',
            ]
    parent = "leg1_rod_end"
    balls = ("leg1_ball_z", "leg1_ball_y", "leg1_ball")
    mount = spherical_mount_rotation(robot)
    for name, child, rpy in zip(u.SPHERICAL_JOINTS, balls, (u.matrix_to_urdf_rpy(mount), None, None), strict=True):
        lines += [u._joint(name, parent, child, None, rpy, name[-1]), f'  <link name="{child}"/>']
        parent = child
    c = g.platform_joints
    lines += [
        u._joint("platform_mount", "leg1_ball", "platform", -c[0], None),
        u._link("platform", dyn.platform if dyn else None),
    ]
    for k in range(6):
        lines += [
            u._joint(f"platform_joint{k + 1}_mount", "platform", f"platform_joint{k + 1}", c[k], None),
            f'  <link name="platform_joint{k + 1}"/>',
        ]
    if dyn is not None and dyn.payload is not None:
        lines += [u._joint("payload_mount", "platform", "payload", None, None), u._link("payload", dyn.payload)]
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def _prismatic(
    name: str,
    parent: str,
    child: str,
    xyz: NDArray[np.float64] | None,
    rpy: NDArray[np.float64] | None,
    limit: tuple[float, float, float, float],
) -> str:
    """One prismatic joint along its local x, limits (lower [m], upper [m], effort [N], velocity [m/s])."""
    from hexa_check.robot import urdf_parts as u

    text = u._joint(name, parent, child, xyz, rpy, "x", limit)
    return text.replace('type="revolute"', 'type="prismatic"', 1)
