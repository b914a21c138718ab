"""URDF export of the Hexa's open kinematic tree; the five loop closures are listed separately.

The tree (docs/domain.md, "The robot"): per leg an active revolute ``leg{i}_active`` about the drive
axis (frame F_i = [e1_i, e2_i, u_i] at A_i), the arm along its local x, a universal joint
``leg{i}_u1`` (local z, parallel to the drive axis) + ``leg{i}_u2`` (local y) at the elbow, the
rod along its local x. Leg 1 alone carries the platform through a spherical joint made of three
revolutes ``leg1_sph_z``, ``leg1_sph_y``, ``leg1_sph_x`` (composed rotation Rz Ry Rx). The rods of
legs 2..6 end in fixed frames ``leg{i}_rod_end`` that must coincide in position with the platform
frames ``platform_joint{i}``: :func:`loop_closures`.

The spherical joint is mounted with a fixed rotation so that its three angles are zero at the
robot's home pose: mounted plainly on the rod, its Rz Ry Rx chain would sit at (or near) its own
gimbal lock (middle angle +-90 deg) whenever the rod's local z (about the drive axis) is
parallel to the platform's x axis, which the built-in layout gives for leg 1.
"""

from __future__ import annotations

import math
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np
from numpy.typing import NDArray

from hexa_check.atomic import write_text_atomic
from hexa_check.kinematics.inverse import arm_frames, solve_legs
from hexa_check.kinematics.rotation import rpy_to_matrix
from hexa_check.robot.model import Robot
from hexa_check.robot.urdf_parts import _AXIS as _AXIS
from hexa_check.robot.urdf_parts import (  # re-exported: shared with urdf_prismatic
    PLACEHOLDER_INERTIA_KG_M2 as PLACEHOLDER_INERTIA_KG_M2,
)
from hexa_check.robot.urdf_parts import PLACEHOLDER_MASS_KG as PLACEHOLDER_MASS_KG
from hexa_check.robot.urdf_parts import SPHERICAL_JOINTS as SPHERICAL_JOINTS
from hexa_check.robot.urdf_parts import _comment as _comment
from hexa_check.robot.urdf_parts import _joint as _joint
from hexa_check.robot.urdf_parts import _link as _link
from hexa_check.robot.urdf_parts import _vec as _vec
from hexa_check.robot.urdf_parts import loop_closures as loop_closures
from hexa_check.robot.urdf_parts import matrix_to_urdf_rpy as matrix_to_urdf_rpy
from hexa_check.robot.urdf_parts import num as num

FloatArray = NDArray[np.float64]


def spherical_mount_rotation(robot: Robot) -> FloatArray:
    """Fixed rotation, shape (3, 3), of the spherical joint in leg 1's rod frame: its angles are 0 at home.

    Equals R_rod1^T R_platform at the home pose, with the rod frame of the universal joint
    (arm frame Rz(a1) Ry(a2), see :mod:`hexa_check.robot.pinocchio_model`). 6-UPS and 6-PUS:
    :func:`hexa_check.robot.urdf_prismatic.spherical_mount_rotation`.
    """
    if robot.architecture in ("6-UPS", "6-PUS"):
        from hexa_check.robot import urdf_prismatic

        return urdf_prismatic.spherical_mount_rotation(robot)
    legs = solve_legs(robot, robot.home_pose)
    x_arm, y_arm, z_arm = (v[0, 0] for v in arm_frames(robot, legs.elbows))
    R_arm = np.column_stack([x_arm, y_arm, z_arm])
    d = R_arm.T @ legs.rods[0, 0]
    a1, a2 = math.atan2(d[1], d[0]), -math.asin(max(-1.0, min(1.0, d[2])))
    R_rod = R_arm @ rpy_to_matrix([0.0, a2, a1])
    return R_rod.T @ rpy_to_matrix(robot.home_pose[3:])


def urdf_text(robot: Robot) -> str:
    """The URDF (XML text) of ``robot``'s open tree, SI units (m, rad, kg, s).

    6-UPS and 6-PUS robots: :func:`hexa_check.robot.urdf_prismatic.prismatic_urdf_text`.
    """
    if robot.architecture in ("6-UPS", "6-PUS"):
        from hexa_check.robot.urdf_prismatic import prismatic_urdf_text

        return prismatic_urdf_text(robot)
    g = robot.hexa
    dyn = robot.dynamics
    arm_body = dyn.arm if dyn else None
    rod_body = dyn.rod if dyn else None
    pairs = "\n".join(f"       {a} == {b} (position, 3D)" for a, b in loop_closures(robot))
    mass_note = (
        "Inertial tags: masses from the robot file's dynamics (arm and rod in their own frames)."
        if dyn
        else f"Inertial tags: PLACEHOLDERS (mass {num(PLACEHOLDER_MASS_KG)} kg, inertia "
        f"{num(PLACEHOLDER_INERTIA_KG_M2)} kg m^2): the robot file has no dynamics; not physical."
    )
    torques = dyn.torque_limits if dyn is not None and dyn.torque_limits is not None else None
    lines = [
        '<?xml version="1.0"?>',
        "<!--",
        f"  hexa-check URDF export of robot {_comment(robot.name)} ({_comment(robot.file)}).",
        f"  Source of the numbers: {_comment(robot.source)}",
        "  OPEN TREE of a closed-chain 6-RUS robot. Leg 1 carries the platform; the five",
        "  loop closures below are NOT in this file and must be added as constraints:",
        pairs,
        "  Passive joints carry limits [-pi, pi]; their real limits are cones (robot file).",
        "  Active joints: effort 0 means the robot file gives no torque limit." if torques is None else "",
        f"  {mass_note}",
        "  Intermediate links of the universal and spherical joints are massless (no inertial).",
        "-->",
        f"<robot name={quoteattr(robot.name)}>",
        '  <link name="base"/>',
    ]
    lines = [line for line in lines if line]
    mount = spherical_mount_rotation(robot)
    for k in range(6):
        i = k + 1
        F = np.column_stack([g.arm_zero[k], g.arm_normal[k], g.drive_axes[k]])
        lo, hi = robot.joint_limits[k]
        effort = 0.0 if torques is None else float(torques[k])
        lines += [
            _joint(
                f"leg{i}_active",
                "base",
                f"leg{i}_arm",
                g.base_joints[k],
                matrix_to_urdf_rpy(F),
                "z",
                (lo, hi, effort, robot.motion_limits.velocity[k]),
            ),
            _link(f"leg{i}_arm", arm_body, placeholder_com=(0.5 * g.arm_lengths[k], 0.0, 0.0)),
            _joint(f"leg{i}_u1", f"leg{i}_arm", f"leg{i}_cross", (g.arm_lengths[k], 0.0, 0.0), None, "z"),
            f'  <link name="leg{i}_cross"/>',
            _joint(f"leg{i}_u2", f"leg{i}_cross", f"leg{i}_rod", None, None, "y"),
            _link(f"leg{i}_rod", rod_body, placeholder_com=(0.5 * g.rod_lengths[k], 0.0, 0.0)),
            _joint(f"leg{i}_rod_end_mount", f"leg{i}_rod", f"leg{i}_rod_end", (g.rod_lengths[k], 0.0, 0.0), None),
            f'  <link name="leg{i}_rod_end"/>',
        ]
    parent = "leg1_rod_end"
    balls = ("leg1_ball_z", "leg1_ball_y", "leg1_ball")
    for name, child, rpy in zip(SPHERICAL_JOINTS, balls, (matrix_to_urdf_rpy(mount), None, None), strict=True):
        lines += [_joint(name, parent, child, None, rpy, name[-1]), f'  <link name="{child}"/>']
        parent = child
    c = g.platform_joints
    lines += [
        _joint("platform_mount", "leg1_ball", "platform", -c[0], None),
        _link("platform", dyn.platform if dyn else None, placeholder_com=(0.0, 0.0, 0.0)),
    ]
    for k in range(6):
        lines += [
            _joint(f"platform_joint{k + 1}_mount", "platform", f"platform_joint{k + 1}", c[k], None),
            f'  <link name="platform_joint{k + 1}"/>',
        ]
    if dyn is not None and dyn.payload is not None:
        lines += [_joint("payload_mount", "platform", "payload", None, None), _link("payload", dyn.payload)]
    lines.append("</robot>")
    return "\n".join(lines) + "\n"


def write_urdf(robot: Robot, path: str | Path) -> Path:
    """Write :func:`urdf_text` to ``path`` atomically (temp file in the same folder, then os.replace).

    Raises :class:`hexa_check.errors.InputError` when the file cannot be written.
    """
    return write_text_atomic(path, urdf_text(robot))
