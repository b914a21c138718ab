"""The power-inspired index over N poses: I, the three lambda, the least-constrained twist, dI/dp.

I is in metres (docs/domain.md): always computed with SI poses. Poses the index cannot be computed
at carry a status other than ``STATUS_OK`` and an index that fails closed: NaN where the pose is
unreachable, 0 at a translational singularity.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.kinematics import kernels
from hexa_check.kinematics.architecture import kinematics_of
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.kinematics.threads import run_rows
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

STATUS_TEXT = {
    kernels.STATUS_OK: "ok",
    kernels.STATUS_UNREACHABLE: "unreachable",
    kernels.STATUS_LEG_SINGULAR: "leg (inverse) singularity",
    kernels.STATUS_TRANSLATIONAL: "translational singularity (all rods parallel to a plane)",
    kernels.STATUS_NOT_FINITE: "pose is not finite",
}


@dataclass(frozen=True)
class IndexDetail:
    """The index and what comes with it at N poses."""

    index: FloatArray  #: I = sqrt(lambda_min), shape (N,) [m]
    lambdas: FloatArray  #: the three finite roots of det(M - lambda D) = 0, ascending, (N, 3) [m^2]
    least_constrained_twist: FloatArray  #: S_min = [omega*; v*], |omega*| = 1, (N, 6) [1, m]
    gradient: FloatArray  #: dI/d[x y z roll pitch yaw], (N, 6) [m/m, m/rad]; NaN where undefined
    status: NDArray[np.int8]  #: kernels.STATUS_* per pose, (N,)

    @property
    def evaluable(self) -> NDArray[np.bool_]:
        """Poses whose index is trustworthy (reachable, not singular in the legs), (N,)."""
        return self.status == kernels.STATUS_OK


def singularity_index(robot: Robot, poses: ArrayLike) -> FloatArray:
    """I = sqrt(lambda_min) [m], shape (N,), for SI poses of shape (N, 6) (or one pose, (6,)).

    NaN marks an unreachable pose, 0 a translational singularity; use :func:`index_status` or
    :func:`index_detail` to tell them apart. Example::

        >>> robot = hexa_check.load_robot("hexa")
        >>> hexa_check.singularity_index(robot, [[0, 0, 0.4, 0, 0, 0]])
        array([0.0589...])
    """
    index, _ = index_with_status(robot, poses)
    return index


def index_with_status(robot: Robot, poses: ArrayLike) -> tuple[FloatArray, NDArray[np.int8]]:
    """I [m], shape (N,), and the kernels.STATUS_* of each pose."""
    poses = as_pose_array(poses)
    index = np.empty(poses.shape[0])
    status = np.empty(poses.shape[0], dtype=np.int8)
    run_rows(kinematics_of(robot).index, (poses,), robot.geometry, (index, status))
    return index, status


def index_detail(robot: Robot, poses: ArrayLike, gradient: bool = True) -> IndexDetail:
    """I, lambda, S_min and (when ``gradient``) the analytic dI/dp at SI poses (N, 6)."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    index = np.empty(n)
    lambdas = np.empty((n, 3))
    twist = np.empty((n, 6))
    grad = np.full((n, 6), np.nan)
    status = np.empty(n, dtype=np.int8)
    outs = (index, lambdas, twist, grad, status)
    run_rows(kinematics_of(robot).index_detail, (poses,), (*robot.geometry, gradient), outs)
    return IndexDetail(index, lambdas, twist, grad, status)
