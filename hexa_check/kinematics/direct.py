"""Direct kinematics over N samples: Newton from joint angles, warm-started, staying on one branch.

Non-convergence and branch jumps are reported per sample (``DK_*`` status), never silently
returned as a pose.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.kinematics.architecture import kinematics_of
from hexa_check.kinematics.direct_kernel import (
    DK_BRANCH_JUMP,
    DK_NOT_CONVERGED,
    DK_NOT_FINITE,
    DK_OK,
)
from hexa_check.kinematics.threads import MIN_ROWS, run_rows
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

DK_STATUS_TEXT = {
    DK_OK: "ok",
    DK_NOT_CONVERGED: "direct kinematics did not converge",
    DK_BRANCH_JUMP: "direct kinematics jumped to another assembly mode",
    DK_NOT_FINITE: "joint angles are not finite",
}


@dataclass(frozen=True)
class DirectSolution:
    """Platform poses found from joint angles."""

    poses: FloatArray  #: shape (N, 6) [m, rad]; NaN where not converged
    status: NDArray[np.int8]  #: DK_* per sample, shape (N,)
    residual_m: FloatArray  #: max leg-length residual at the solution, shape (N,) [m]

    @property
    def ok(self) -> NDArray[np.bool_]:
        """Samples solved on the expected branch, shape (N,)."""
        return self.status == DK_OK


def direct_kinematics(
    robot: Robot,
    joints: ArrayLike,
    guess: ArrayLike | None = None,
    tol_m: float = 1e-12,
    max_iter: int = 30,
    jump_m: float = 5e-3,
) -> DirectSolution:
    """Platform poses for joint angles ``joints`` (N, 6) [rad], a trajectory in time order.

    Args:
        robot: the robot.
        joints: active joint angles, one sample per row [rad].
        guess: starting pose of the first sample (and after a failure) [m, rad]; home by default.
        tol_m: leg-length residual to reach [m].
        max_iter: Newton iterations per sample.
        jump_m: a step [m or rad, largest component] longer than jump_m plus three times the
            step before it is reported as a branch jump; so is a sign change of det(J).
    """
    q = np.ascontiguousarray(joints, dtype=np.float64)
    if q.ndim == 1:
        q = q.reshape(1, -1)
    if q.ndim != 2 or q.shape[1] != 6:
        raise HexaCheckError(f"joints: expected shape (N, 6) [rad], got {np.shape(joints)}")
    start = robot.home_pose if guess is None else np.asarray(guess, dtype=np.float64)
    n = q.shape[0]
    guesses = np.ascontiguousarray(np.broadcast_to(start, (n, 6)))
    restart = np.zeros(n, dtype=np.bool_)
    return direct_sequences(robot, q, guesses, restart, tol_m, max_iter, jump_m)


def direct_sequences(
    robot: Robot,
    joints: NDArray[np.float64],
    guesses: NDArray[np.float64],
    restart: NDArray[np.bool_],
    tol_m: float = 1e-12,
    max_iter: int = 30,
    jump_m: float = 5e-3,
    min_rows: int = MIN_ROWS,
    whole_sequences: bool = False,
) -> DirectSolution:
    """Direct kinematics of several sequences at once: each ``restart`` row begins a new one.

    A restart row (and any row after a failure) starts Newton from its own ``guesses`` row;
    the others are warm-started along their sequence. Shapes: joints, guesses (N, 6); restart (N,).
    ``min_rows``, ``whole_sequences``: as for :func:`hexa_check.kinematics.threads.run_rows` (with
    ``whole_sequences`` the threads' chunks begin at sequence starts where they can, so that many
    short sequences are not cut).
    """
    n = joints.shape[0]
    poses = np.empty((n, 6))
    status = np.empty(n, dtype=np.int8)
    residual = np.empty(n)
    restart = np.array(restart, dtype=np.bool_)  # a copy: chunk starts get marked
    run_rows(
        kinematics_of(robot).direct,
        (np.ascontiguousarray(joints, dtype=np.float64), np.ascontiguousarray(guesses, dtype=np.float64), restart),
        (*robot.geometry, tol_m, max_iter, jump_m),
        (poses, status, residual),
        restart=restart,
        min_rows=min_rows,
        whole_sequences=whole_sequences,
    )
    return DirectSolution(poses, status, residual)
