"""Everything ``inspect`` says about a pose, computed once into typed results."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.index.measure import STATUS_TEXT, index_detail
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

NEAR_LIMIT_RAD = np.radians(5.0)  #: a joint closer than this to a limit is "near"
CLOSE_LAMBDA_RATIO = 0.5  #: lambda_1 / lambda_2 above this: two nearly equal smallest roots


@dataclass(frozen=True)
class PoseReport:
    """The index, leg state and limit margins at one pose (SI)."""

    pose: FloatArray  #: (6,) [m, rad]
    status: str  #: "ok" or why the index could not be evaluated
    reachable: bool
    within_limits: bool
    index: float | None  #: I [m]; None when not evaluable
    lambdas: FloatArray  #: (3,) [m^2], ascending
    least_constrained_twist: FloatArray  #: (6,) [omega; v]
    gradient: FloatArray  #: (6,) dI/dp [m/m, m/rad]
    joints: FloatArray  #: (6,) [rad]
    joint_margin: FloatArray  #: (6,) [rad] to the nearer active-joint limit
    universal_angle: FloatArray  #: (6,) [rad]
    spherical_angle: FloatArray  #: (6,) [rad]
    elbows: FloatArray  #: (6, 3) [m] base frame
    platform_joints: FloatArray  #: (6, 3) [m] base frame
    stop_threshold_m: float
    release_threshold_m: float

    @property
    def safe(self) -> bool:
        """Evaluable, within limits, and I above the stop threshold."""
        return self.index is not None and self.within_limits and self.index > self.stop_threshold_m

    @property
    def close_lambdas(self) -> int:
        """How many smallest lambda are nearly equal (1, 2 or 3): DOF the platform is near gaining."""
        lam = self.lambdas
        if not np.all(np.isfinite(lam)) or lam[1] <= 0:
            return 1
        count = 1
        if lam[0] / lam[1] > CLOSE_LAMBDA_RATIO:
            count = 2
            if lam[1] / lam[2] > CLOSE_LAMBDA_RATIO:
                count = 3
        return count

    def as_json(self) -> dict[str, object]:
        """The JSON object of ``inspect --json`` (SI units)."""
        return {
            "pose": _list(self.pose),
            "status": self.status,
            "index": self.index,
            "lambda": _list(self.lambdas),
            "least_constrained_twist": _list(self.least_constrained_twist),
            "gradient": _list(self.gradient),
            "joints": _list(self.joints),
            "elbows": _list(self.elbows),
            "platform_joints": _list(self.platform_joints),
            "reachable": self.reachable,
            "within_limits": self.within_limits,
            "joint_margin": _list(self.joint_margin),
            "universal_cone_angle": _list(self.universal_angle),
            "spherical_cone_angle": _list(self.spherical_angle),
            "stop_threshold": self.stop_threshold_m,
            "release_threshold": self.release_threshold_m,
            "safe": self.safe,
        }


def _list(array: FloatArray) -> object:
    """Nested lists with None for NaN (JSON has no NaN)."""
    return _clean(np.asarray(array).tolist())


def _clean(value: object) -> object:
    if isinstance(value, list):
        return [_clean(v) for v in value]
    if isinstance(value, float) and not np.isfinite(value):
        return None
    return value


def inspect_poses(robot: Robot, poses: FloatArray) -> list[PoseReport]:
    """One :class:`PoseReport` per SI pose of ``poses`` (N, 6)."""
    detail = index_detail(robot, poses, gradient=True)
    legs = solve_legs(robot, poses)
    within = legs.within_limits
    margin, universal, spherical = legs.joint_margin, legs.universal_angle, legs.spherical_angle  # once, not per pose
    reports = []
    for n in range(legs.poses.shape[0]):
        status = int(detail.status[n])
        evaluable = status in (kernels.STATUS_OK, kernels.STATUS_TRANSLATIONAL)
        reports.append(
            PoseReport(
                pose=legs.poses[n],
                status=STATUS_TEXT[status],
                reachable=status == kernels.STATUS_OK,
                within_limits=bool(within[n]),
                index=float(detail.index[n]) if evaluable else None,
                lambdas=detail.lambdas[n],
                least_constrained_twist=detail.least_constrained_twist[n],
                gradient=detail.gradient[n],
                joints=legs.joints[n],
                joint_margin=margin[n],
                universal_angle=universal[n],
                spherical_angle=spherical[n],
                elbows=legs.elbows[n],
                platform_joints=legs.platform_joints[n],
                stop_threshold_m=robot.stop_threshold_m,
                release_threshold_m=robot.release_threshold_m,
            )
        )
    return reports
