"""Actuator torques along a trajectory: inverse dynamics of the closed-loop rigid-body model.

The model is Pinocchio's open tree of :func:`hexa_check.robot.pinocchio_model.build_model`
(21 revolute joints; masses from the robot file's ``dynamics``) with the five 3D loop closures
leg{i}_rod_end = platform_joint{i}, i = 2..6. Per sample, with S_a (6 x 21) selecting the active
joints and J_c (15 x 21) the closure Jacobian (differences of the two frames' world-aligned
linear Jacobians), the square matrix A = [S_a; J_c] gives

- tree velocity:      A v = [q_dot_act; 0]
- tree acceleration:  A a = [q_ddot_act; -J_c_dot v]  (J_c_dot v: relative classical
  acceleration of the closure points at a = 0)
- closed-loop torques: RNEA(q, v, a) = S_a^T tau_act + J_c^T lambda, i.e. A^T [tau_act; lambda] = RNEA

so v and a are exact given the actuator state; no differentiation of the 21 tree angles. A is
singular exactly at the robot's singularities (direct: J_x singular; inverse: a leg stretched
or folded), which is where the torques grow without bound.

Accuracy: exact (rounding only) for the given actuator rates. When the rates are not given they
are three-point central differences of the closed-form IK in time (second order, one-sided at
both ends): error O(dt^2 q'''), about 1e-6 relative at 1 kHz for motions of a few Hz.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from hexa_check.errors import HexaCheckError
from hexa_check.index.measure import singularity_index
from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import solve_legs
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.robot.model import Robot
from hexa_check.runs import true_runs

if TYPE_CHECKING:
    from hexa_check.sampling import SampledTrajectory

FloatArray = NDArray[np.float64]

#: Gravity in the base frame [m/s^2]: +z points from the base down to the platform (docs/domain.md,
#: the usual hanging mount), so gravity is +9.81 m/s^2 along +z.
GRAVITY_BASE = (0.0, 0.0, 9.81)
#: Samples whose A = [S_a; J_c] has a 2-norm condition number above this are not evaluated (NaN).
MAX_CONDITION = 1e12


@dataclass(frozen=True)
class TorqueResult:
    """Actuator torques at N samples (SI). NaN rows: pose unreachable or A singular (see ``valid``).

    On a robot with prismatic actuators (6-UPS, 6-PUS) every "torque" is the actuator's force along
    its slide [N] (``unit``); the maths is the same (the actuated joints' generalised forces).
    """

    times: FloatArray  #: (N,) [s]
    torques: FloatArray  #: total actuator torques, gravity and inertia, (N, 6) [N m]
    gravity_torques: FloatArray  #: the gravity part (robot held at rest at each pose), (N, 6) [N m]
    torque_limits: FloatArray | None  #: (6,) [N m], None when the robot file gives none
    over_limit: NDArray[np.bool_]  #: |tau| above its limit, or not evaluable (fail closed), (N, 6)
    valid: NDArray[np.bool_]  #: torques evaluated, (N,)
    index: FloatArray  #: singularity index I at each sample, (N,) [m]
    condition: FloatArray  #: condition number of A = [S_a; J_c], (N,) (inf where unreachable)
    unit: str = "N m"  #: of torques, gravity_torques and torque_limits: "N m", or "N" (prismatic actuators)


def actuator_torques(
    robot: Robot,
    poses: ArrayLike,
    times: ArrayLike,
    joint_velocity: ArrayLike | None = None,
    joint_acceleration: ArrayLike | None = None,
    gravity: ArrayLike = GRAVITY_BASE,
) -> TorqueResult:
    """Actuator torques [N m] (forces [N] on 6-UPS / 6-PUS robots) along ``poses`` (N, 6) [m, rad] at
    ``times`` (N,) [s].

    Args:
        robot: the robot; its file must have a ``dynamics`` block.
        poses: platform poses, one per sample, in time order.
        times: sample times, strictly increasing (N >= 3 when rates are not given) [s].
        joint_velocity: actuator rates (N, 6) [rad/s] ([m/s] prismatic); default central differences of the IK.
        joint_acceleration: actuator accelerations (N, 6) [rad/s^2] ([m/s^2]); default likewise.
        gravity: gravity vector in the base frame [m/s^2].
    Raises:
        HexaCheckError: no dynamics in the robot file, or inconsistent shapes.
    """
    import pinocchio as pin

    from hexa_check.robot.pinocchio_model import build_model, configuration

    if robot.dynamics is None:
        raise HexaCheckError(
            f"{robot.file}: the robot file has no 'dynamics' block (masses and inertias); "
            "torques need one, see robot/builtin/hexa.yaml"
        )
    poses = as_pose_array(poses)
    times = np.asarray(times, dtype=float).reshape(-1)
    n = poses.shape[0]
    if times.shape != (n,) or (n > 1 and np.any(np.diff(times) <= 0)):
        raise HexaCheckError(f"times: expected {n} strictly increasing values [s], got shape {times.shape}")
    legs = solve_legs(robot, poses)
    velocity, acceleration = _rates(legs.joints, times, joint_velocity, joint_acceleration)
    model, _ = build_model(robot)
    model.gravity = pin.Motion(np.asarray(gravity, dtype=float), np.zeros(3))
    data = model.createData()
    active = [model.joints[model.getJointId(f"leg{i + 1}_active")].idx_v for i in range(6)]
    pairs = [(model.getFrameId(f"leg{i}_rod_end"), model.getFrameId(f"platform_joint{i}")) for i in range(2, 7)]
    select = np.zeros((6, model.nv))
    select[np.arange(6), active] = 1.0
    torques, gravity_part = np.full((n, 6), np.nan), np.full((n, 6), np.nan)
    condition = np.full(n, np.inf)
    world = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
    zero = np.zeros(model.nv)
    for k in np.flatnonzero(legs.status == kernels.STATUS_OK):
        q = configuration(robot, model, legs, int(k))
        pin.computeJointJacobians(model, data, q)
        J_c = np.vstack(
            [
                pin.getFrameJacobian(model, data, f1, world)[:3] - pin.getFrameJacobian(model, data, f2, world)[:3]
                for f1, f2 in pairs
            ]
        )
        A = np.vstack([select, J_c])
        condition[k] = np.linalg.cond(A)
        if not condition[k] <= MAX_CONDITION:
            continue
        v = np.linalg.solve(A, np.concatenate([velocity[k], np.zeros(15)]))
        pin.forwardKinematics(model, data, q, v, zero)
        drift = np.concatenate(
            [
                pin.getFrameClassicalAcceleration(model, data, f1, world).linear
                - pin.getFrameClassicalAcceleration(model, data, f2, world).linear
                for f1, f2 in pairs
            ]
        )
        a = np.linalg.solve(A, np.concatenate([acceleration[k], -drift]))
        tree = np.column_stack([pin.rnea(model, data, q, v, a), pin.computeGeneralizedGravity(model, data, q)])
        multipliers = np.linalg.solve(A.T, tree)
        torques[k], gravity_part[k] = multipliers[:6, 0], multipliers[:6, 1]
    valid = np.all(np.isfinite(torques), axis=1)
    limits = robot.dynamics.torque_limits
    over = ~valid[:, None] if limits is None else ~(np.abs(torques) <= limits)
    return TorqueResult(
        times=times,
        torques=torques,
        gravity_torques=gravity_part,
        torque_limits=limits,
        over_limit=np.broadcast_to(over, (n, 6)).copy(),
        valid=valid,
        index=singularity_index(robot, poses),
        condition=condition,
        unit=robot.effort_unit,
    )


def sampled_torques(sampled: SampledTrajectory, gravity: ArrayLike = GRAVITY_BASE) -> TorqueResult:
    """:func:`actuator_torques` of a sampled trajectory, with its own (path-derivative) actuator rates."""
    return actuator_torques(
        sampled.robot, sampled.poses, sampled.times, sampled.joint_velocity, sampled.joint_acceleration, gravity
    )


def _rates(
    joints: FloatArray, times: FloatArray, velocity: ArrayLike | None, acceleration: ArrayLike | None
) -> tuple[FloatArray, FloatArray]:
    """Actuator (velocity, acceleration), each (N, 6): the given ones, else central differences."""
    n = joints.shape[0]
    if velocity is not None and acceleration is not None:
        out = np.asarray(velocity, dtype=float), np.asarray(acceleration, dtype=float)
        if out[0].shape != (n, 6) or out[1].shape != (n, 6):
            raise HexaCheckError(f"joint_velocity, joint_acceleration: expected shape ({n}, 6) each")
        return out
    if velocity is not None or acceleration is not None:
        raise HexaCheckError("joint_velocity and joint_acceleration: give both or neither")
    if n < 3:
        raise HexaCheckError(f"times: central differences need at least 3 samples, got {n}")
    q = np.unwrap(joints, axis=0)
    return np.gradient(q, times, axis=0, edge_order=2), _second_derivative(q, times)


def _second_derivative(q: FloatArray, t: FloatArray) -> FloatArray:
    """d^2q/dt^2 (N, 6) by three-point formulas on a non-uniform grid (interior second order)."""
    out = np.empty_like(q)
    h0, h1 = np.diff(t)[:-1, None], np.diff(t)[1:, None]
    out[1:-1] = 2.0 * (h0 * q[2:] - (h0 + h1) * q[1:-1] + h1 * q[:-2]) / (h0 * h1 * (h0 + h1))
    if q.shape[0] == 3:  # one interior value: constant (out[2] is not yet written)
        out[0] = out[2] = out[1]
        return out
    out[0], out[-1] = 2.0 * out[1] - out[2], 2.0 * out[-2] - out[-3]  # linear extrapolation
    return out


def torque_summary(result: TorqueResult, bands_m: tuple[float, ...] = (0.029, 0.031)) -> dict[str, object]:
    """A JSON-ready digest for reports: peaks per actuator, over-limit spans, peaks per index band.

    Keys: ``unit`` ("N m", or "N" for prismatic actuators), ``limits`` (6 or None), ``max_abs`` and
    ``time_of_max_s`` (6 each, None for an actuator never evaluated), ``gravity_max_abs`` (6),
    ``over_limit_spans`` (list of {actuator 1..6, start_s, end_s, peak_abs}; peak None where not evaluable),
    ``unevaluable_samples``, and ``by_index`` (max |tau| over samples whose index I [m] lies in
    each band cut at ``bands_m``, lowest band first, so the growth near the singular region shows).
    """
    absolute = np.abs(result.torques)
    finite = np.isfinite(absolute)
    masked = np.where(finite, absolute, -np.inf)
    peak_rows = np.argmax(masked, axis=0)
    evaluated = np.asarray(finite.any(axis=0), dtype=bool)
    spans = []
    for j in range(6):
        for start, stop in true_runs(result.over_limit[:, j]):
            values = absolute[start:stop, j][finite[start:stop, j]]
            spans.append(
                {
                    "actuator": j + 1,
                    "start_s": float(result.times[start]),
                    "end_s": float(result.times[stop - 1]),
                    "peak_abs": float(values.max()) if values.size == stop - start else None,
                }
            )
    edges = [-np.inf, *sorted(bands_m), np.inf]
    by_index = []
    for lo, hi in itertools.pairwise(edges):
        rows = (result.index >= lo) & (result.index < hi) & result.valid
        by_index.append(
            {
                "index_from_m": None if np.isinf(lo) else float(lo),
                "index_to_m": None if np.isinf(hi) else float(hi),
                "samples": int(rows.sum()),
                "max_abs": float(absolute[rows].max()) if rows.any() else None,
                "gravity_max_abs": float(np.abs(result.gravity_torques[rows]).max()) if rows.any() else None,
            }
        )
    return {
        "unit": result.unit,
        "limits": None if result.torque_limits is None else result.torque_limits.tolist(),
        "max_abs": [float(masked[peak_rows[j], j]) if evaluated[j] else None for j in range(6)],
        "time_of_max_s": [float(result.times[peak_rows[j]]) if evaluated[j] else None for j in range(6)],
        "gravity_max_abs": np.nanmax(np.abs(result.gravity_torques), axis=0, initial=0.0).tolist(),
        "over_limit_spans": spans,
        "unevaluable_samples": int((~result.valid).sum()),
        "by_index": by_index,
    }
