"""An independent Pinocchio model of the robot (6-RUS, 6-UPS, 6-PUS): the check of the closed-form kinematics.

The model is the open tree of :func:`hexa_check.robot.urdf.urdf_text`, parsed by Pinocchio; the
five loop closures (:func:`hexa_check.robot.urdf.loop_closures`) become 3D
``RigidConstraintModel`` contacts. Given the closed-form solution at a pose (active angles, rod
directions), :func:`configuration` fills Pinocchio's configuration vector; Pinocchio's forward
kinematics then has to close every loop and put the platform at the pose. Arm frames and the
platform rotation are taken from Pinocchio (``data.oMi``, ``pin.rpy.rpyToMatrix``), not from
:mod:`hexa_check.kinematics`, so the check does not reuse the code it checks.

Pinocchio is imported inside the functions (heavy import; see STYLE.md, "Habits").
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import LegSolution, solve_legs
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.robot.model import Robot
from hexa_check.robot.urdf import SPHERICAL_JOINTS, loop_closures, urdf_text

if TYPE_CHECKING:
    import pinocchio as pin

FloatArray = NDArray[np.float64]


class PlatformPoseError(NamedTuple):
    """Pinocchio's platform frame against the commanded pose; NaN where a pose is unreachable."""

    position: FloatArray  #: |p_pin - p|, shape (N,) [m]
    rotation: FloatArray  #: |log3(R_pin^T R)|, shape (N,) [rad]


def build_model(robot: Robot) -> tuple[pin.Model, list[pin.RigidConstraintModel]]:
    """Pinocchio model of the open tree and the five loop closures as 3D contacts (LOCAL frame).

    Constraint k joins the parent joints of ``leg{k+2}_rod_end`` (joint1) and ``platform_joint{k+2}``
    (joint2), each with its frame's placement in that joint.
    """
    import pinocchio as pin

    model = pin.buildModelFromXML(urdf_text(robot))
    constraints = []
    for rod_end, platform_joint in loop_closures(robot):
        f1 = model.frames[model.getFrameId(rod_end)]
        f2 = model.frames[model.getFrameId(platform_joint)]
        rcm = pin.RigidConstraintModel(
            pin.ContactType.CONTACT_3D,
            model,
            f1.parentJoint,
            f1.placement,
            f2.parentJoint,
            f2.placement,
            pin.ReferenceFrame.LOCAL,
        )
        rcm.name = f"{rod_end}={platform_joint}"
        constraints.append(rcm)
    return model, constraints


def configuration(robot: Robot, model: pin.Model, legs: LegSolution, pose_index: int = 0) -> FloatArray:
    """Pinocchio configuration q_pin, shape (model.nq,) [rad], of the closed-form solution at one pose.

    ``legs`` is :func:`hexa_check.kinematics.inverse.solve_legs`'s result, ``pose_index`` its row.
    Active values are copied (angles [rad]; 6-UPS leg lengths, 6-PUS slider positions [m]); the
    universal angles (a1 about the mount's z, for the Hexa the arm's z = u, a2 about the cross's y)
    come from the rod direction in Pinocchio's universal-joint mount frame (parent joint's frame
    times the joint placement), d = (cos a1 cos a2, sin a1 cos a2, -sin a2); the spherical angles
    of leg 1 from R_mount^T R_platform (ZYX, i.e. R = Rz Ry Rx, ``pin.rpy.matrixToRpy``).
    Joints are addressed by name (``idx_q``).
    """
    import pinocchio as pin

    del robot  # everything needed is in the model and the leg solution
    data = model.createData()
    q = pin.neutral(model)

    def joint(name: str) -> tuple[int, int]:
        jid = model.getJointId(name)
        if jid >= model.njoints:
            raise KeyError(f"joint {name!r} not in the Pinocchio model")
        return jid, model.joints[jid].idx_q

    for i in range(6):
        q[joint(f"leg{i + 1}_active")[1]] = legs.joints[pose_index, i]
    pin.forwardKinematics(model, data, q)
    for i in range(6):
        u1_id, _ = joint(f"leg{i + 1}_u1")
        R_u = data.oMi[model.parents[u1_id]].rotation @ model.jointPlacements[u1_id].rotation
        d = R_u.T @ legs.rods[pose_index, i]
        q[joint(f"leg{i + 1}_u1")[1]] = math.atan2(d[1], d[0])
        q[joint(f"leg{i + 1}_u2")[1]] = -math.asin(max(-1.0, min(1.0, d[2])))
    pin.forwardKinematics(model, data, q)
    sph_id, _ = joint(SPHERICAL_JOINTS[0])
    R_mount = data.oMi[model.parents[sph_id]].rotation @ model.jointPlacements[sph_id].rotation
    platform = model.frames[model.getFrameId("platform")]
    R_platform = pin.rpy.rpyToMatrix(*legs.poses[pose_index, 3:])
    R_ball = R_platform @ platform.placement.rotation.T  # platform frame = ball frame * placement
    roll, pitch, yaw = pin.rpy.matrixToRpy(R_mount.T @ R_ball)
    for name, angle in zip(SPHERICAL_JOINTS, (yaw, pitch, roll), strict=True):
        q[joint(name)[1]] = angle
    return q


def closure_errors_at(model: pin.Model, data: Any, q: ArrayLike) -> FloatArray:
    """Distances |leg{i}_rod_end - platform_joint{i}| [m], shape (6,), column i-1 = leg i, at q_pin.

    Leg 1 closes by construction (the platform hangs on it): its entry is rounding only.
    """
    import pinocchio as pin

    pin.forwardKinematics(model, data, np.asarray(q, dtype=float))
    pin.updateFramePlacements(model, data)
    out = np.empty(6)
    for i in range(6):
        rod_end = data.oMf[model.getFrameId(f"leg{i + 1}_rod_end")].translation
        joint = data.oMf[model.getFrameId(f"platform_joint{i + 1}")].translation
        out[i] = float(np.linalg.norm(rod_end - joint))
    return out


def loop_closure_errors(robot: Robot, poses: ArrayLike, model: pin.Model | None = None) -> FloatArray:
    """Loop-closure distance [m] per leg at the closed-form solutions, shape (N, 6), column i-1 = leg i.

    ``poses`` shape (N, 6) [m, rad]; ``model`` from :func:`build_model` (built here when None).
    Poses whose status is not ``STATUS_OK`` give NaN rows.
    """
    if model is None:
        model, _ = build_model(robot)
    legs = solve_legs(robot, as_pose_array(poses))
    data = model.createData()
    out = np.full((legs.poses.shape[0], 6), np.nan)
    for n in np.flatnonzero(legs.status == kernels.STATUS_OK):
        out[n] = closure_errors_at(model, data, configuration(robot, model, legs, int(n)))
    return out


def platform_pose_error(robot: Robot, poses: ArrayLike, model: pin.Model | None = None) -> PlatformPoseError:
    """Pinocchio's ``platform`` frame at the closed-form solutions against ``poses`` (N, 6) [m, rad].

    Position error [m] and rotation error |log3(R_pin^T R_pose)| [rad], each shape (N,); NaN
    where the pose's status is not ``STATUS_OK``.
    """
    import pinocchio as pin

    if model is None:
        model, _ = build_model(robot)
    legs = solve_legs(robot, as_pose_array(poses))
    data = model.createData()
    frame_id = model.getFrameId("platform")
    n_poses = legs.poses.shape[0]
    position, rotation = np.full(n_poses, np.nan), np.full(n_poses, np.nan)
    for n in np.flatnonzero(legs.status == kernels.STATUS_OK):
        q = configuration(robot, model, legs, int(n))
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        placement = data.oMf[frame_id]
        pose = legs.poses[n]
        position[n] = float(np.linalg.norm(placement.translation - pose[:3]))
        R_pose = pin.rpy.rpyToMatrix(*pose[3:])
        rotation[n] = float(np.linalg.norm(pin.log3(placement.rotation.T @ R_pose)))
    return PlatformPoseError(position, rotation)
