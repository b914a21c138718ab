"""Certified bounds: how far I, the passive-cone angles and the joints can move near a pose.

The maths (README, "What the verdict rests on"; docs/certified_bounds.md):

- I(p) = min over t = [w; v], |w| = 1, of |W(p) t|, W rows w_i = [(R c_i) x s_i ; s_i] (moments
  about the platform centre; I does not depend on the reference point). For any other pose p',
  with t*' = [w*'; v*'] its minimiser: I(p) <= |W t*'| <= I(p') + |dW_a| + |dW_b| |v*'|, and
  |v*'| <= |W_a'|_2 / sigma_min(W_b') (v*' = -pinv(W_b') W_a' w*'). Weyl bounds sigma_min(W_b')
  from below by sigma_min(W_b) - |dW_b|_2; Frobenius norms bound the spectral ones.
- |C_i - B_i| = l_i, so ds_i = (dC_i - dB_i) / l_i; |dB_i| <= a_i |dq_i| (an arc of the elbow
  circle), |dC_i| <= |dx| + |c_i| phi (phi the rotation angle of dR), |d((R c_i) x s_i)| <=
  |c_i| (phi + |ds_i|). Every displacement is a path length from the base pose (an integral of
  speed), so the bounds hold at every pose the path passes and grow linearly along it.
- Joints from a pose path: s_i . dC_i = a_i (s_i . t_i) dq_i, so |dq_i| <= |dC_i| / (a_i g_i)
  while the leg's conditioning g_i = |s_i . t_i| stays above a proven floor (|dt_i| <= |dq_i|).
- A pose path from joints (a stop): W t = J qdot with |J_ii| <= a_i, so the platform twist
  |t| <= |a * qdot| / sigma_min(W), and sigma_min(W) >= I sigma_b / sqrt((I + |W_a|)^2 + sigma_b^2)
  (from |W t| >= max(I |w|, sigma_b |v| - |W_a| |w|)); a fixed point on the ball radius proves
  the platform stays in a ball where W is regular, which also proves direct kinematics resolves.
- Cone angles: the universal joint's cone axis turns with the arm (by at most |dq_i|), the
  spherical joint's with the platform (by at most phi); the rod turns by 2 asin(|ds_i| / 2).

- Two ends: over a period the bound from each end alone holds; where every length grows with one
  fraction of the period (a linear move, a stop's time-based travel bound) the drops are
  1-homogeneous, so min over lambda of max(v0 - lambda k0, v1 - (1 - lambda) k1) holds; where
  they grow independently, the index drop is a sum of norms of non-negative linear maps of the
  lengths, so the two parts add to at most sqrt(2) times the whole (|u| + |w| <= sqrt(2) |u + w|
  for u, w >= 0), and the cone and joint drops are superadditive (convex, zero at zero).

The kernels are hexa_check.kinematics.bounds_kernel; -inf bounds mean "not proven" (fail closed).
On a 6-UPS robot the kernels are hexa_check.kinematics.ups_bounds_kernel (the same contracts, the
leg geometry of a Gough-Stewart leg; docs/certified_bounds.md, section 9); on a 6-PUS robot the
Hexa's period kernels with a_i = 1 and the constants of pus_bounds_kernel (section 10). On an architecture
without proven bounds (not in :data:`CERTIFIED_ARCHITECTURES`) every bound here is -inf, so the
gate reports each stretch ``uncertified`` instead of calling it safe without a proof.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.bounds_kernel import (
    GENERAL,
    PROPORTIONAL,
    SINGLE_ENDED,
    boundary_constants_kernel,
    joint_period_kernel,
    joint_windows_kernel,
    joint_windows_twist_kernel,
    neighbourhood_kernel,
    node_windows_twist_kernel,
    pose_period_kernel,
)
from hexa_check.kinematics.inverse import LegLimits
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.kinematics.threads import run_rows
from hexa_check.robot.model import PusGeometry, Robot

FloatArray = NDArray[np.float64]

CERTIFIED_ARCHITECTURES = ("6-RUS", "6-UPS", "6-PUS")  #: architectures with proven bounds; others are never certified


class _BoundKernels(NamedTuple):
    neighbourhood: Callable[..., Any]
    boundary_constants: Callable[..., Any]
    joint_period: Callable[..., Any]
    joint_windows: Callable[..., Any]
    pose_period: Callable[..., Any]


def _kernels(robot: Robot) -> _BoundKernels:
    """The bound kernels of ``robot``'s architecture (bounds_kernel: 6-RUS; ups_bounds_kernel: 6-UPS)."""
    if robot.architecture == "6-UPS":
        from hexa_check.kinematics import ups_bounds_kernel as ups

        return _BoundKernels(
            ups.neighbourhood_kernel,
            ups.boundary_constants_kernel,
            ups.joint_period_kernel,
            ups.joint_windows_kernel,
            ups.pose_period_kernel,
        )
    if robot.architecture == "6-PUS":  # the Hexa's period bounds with a_i = 1 (section 10)
        from hexa_check.kinematics import pus_bounds_kernel as pus

        return _BoundKernels(
            pus.neighbourhood_kernel,
            pus.boundary_constants_kernel,
            joint_period_kernel,
            joint_windows_kernel,
            pose_period_kernel,
        )
    return _BoundKernels(
        neighbourhood_kernel,
        boundary_constants_kernel,
        joint_period_kernel,
        joint_windows_kernel,
        pose_period_kernel,
    )


def certifiable(robot: Robot) -> bool:
    """Whether the bounds of this module are proven for ``robot``'s architecture."""
    return robot.architecture in CERTIFIED_ARCHITECTURES


def _unproven(n: int, count: int) -> tuple[FloatArray, ...]:
    return tuple(np.full(n, -np.inf) for _ in range(count))


__all__ = [
    "GENERAL",
    "PROPORTIONAL",
    "SINGLE_ENDED",
    "boundary_constants",
    "boundary_states",
    "joint_period_bounds",
    "joint_windows_bounds",
    "joint_windows_twist_bounds",
    "node_windows_bounds",
    "pose_constants",
    "pose_period_bounds",
]

#: rows from which the stop windows' kernels (microseconds a row, independent rows) run on
#: several threads (hexa_check.kinematics.threads.MIN_ROWS is for kernels of a few hundred ns a row)
COSTLY_ROWS = 4096


@dataclass(frozen=True)
class PoseConstants:
    """What the bounds need at N base poses (SI)."""

    index: FloatArray  #: I (N,) [m]
    sigma_b: FloatArray  #: sqrt(lambda_min(C)) (N,)
    wa_norm: FloatArray  #: |W_a|_F (N,) [m]
    conditioning: FloatArray  #: g_i (N, 6); on a 6-UPS robot the leg lengths L_i [m]
    universal_margin: FloatArray  #: cone half angle minus the rod's angle (N, 6) [rad]
    spherical_margin: FloatArray  #: (N, 6) [rad]
    joint_margin: FloatArray  #: distance to the nearer active limit (N, 6) [rad] (6-UPS: stroke end [m])

    def subset(self, rows: slice | NDArray[np.intp]) -> PoseConstants:
        """The constants of ``rows``."""
        return PoseConstants(
            self.index[rows],
            self.sigma_b[rows],
            self.wa_norm[rows],
            self.conditioning[rows],
            self.universal_margin[rows],
            self.spherical_margin[rows],
            self.joint_margin[rows],
        )


def pose_constants(robot: Robot, poses: FloatArray, index: FloatArray, limits: LegLimits) -> PoseConstants:
    """Base-pose constants at ``poses`` (N, 6), with I [m] and the LegLimits already computed there."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    sigma_b, wa, g = np.empty(n), np.empty(n), np.empty((n, 6))
    if certifiable(robot):
        run_rows(_kernels(robot).neighbourhood, (poses,), robot.geometry, (sigma_b, wa, g))
    else:  # no proven bound for this architecture: constants that prove nothing
        sigma_b[:], wa[:], g[:] = np.nan, np.nan, np.nan
    universal = robot.universal_cone_half_angle - limits.universal_angle
    spherical = robot.spherical_cone_half_angle - limits.spherical_angle
    return PoseConstants(index, sigma_b, wa, g, universal, spherical, limits.joint_margin)


def boundary_constants(robot: Robot, poses: FloatArray) -> tuple[PoseConstants, NDArray[np.int8]]:
    """Base-pose constants at ``poses`` (N, 6) with I and the cone margins computed there too, the
    legs solved once per pose (what index_with_status, leg_limits and pose_constants give
    separately), and each pose's kernels.STATUS_*."""
    base, status, _ = boundary_states(robot, poses, None, None)
    return base, status


def boundary_states(
    robot: Robot, poses: FloatArray, velocity: FloatArray | None, acceleration: FloatArray | None
) -> tuple[PoseConstants, NDArray[np.int8], FloatArray]:
    """boundary_constants, and with joint velocities and accelerations (N, 6) [rad/s, rad/s^2]
    the platform twist there, (N, 4): |omega| [rad/s] and the speed of the platform centre [m/s]
    of t with W t = J qdot, then the same of t' with W t' = J qddot (NaN: not solved, or no
    joint rates given)."""
    poses = np.ascontiguousarray(as_pose_array(poses))
    n = poses.shape[0]
    if not certifiable(robot):
        from hexa_check.index.measure import index_with_status
        from hexa_check.kinematics.inverse import leg_limits

        index_u, status_u = index_with_status(robot, poses)
        limits = leg_limits(robot, poses)
        return pose_constants(robot, poses, index_u, limits), status_u, np.full((n, 4), np.nan)
    none = velocity is None or acceleration is None
    rates = np.empty((0, 6)) if none else np.ascontiguousarray(velocity, dtype=np.float64)
    accels = np.empty((0, 6)) if none else np.ascontiguousarray(acceleration, dtype=np.float64)
    index, status, sigma_b, wa = np.empty(n), np.empty(n, dtype=np.int8), np.empty(n), np.empty(n)
    g, universal, spherical, joint = np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6)), np.empty((n, 6))
    twist = np.empty((n, 4))
    args = (
        *robot.geometry,
        np.ascontiguousarray(robot.joint_limits[:, 0]),
        np.ascontiguousarray(robot.joint_limits[:, 1]),
        np.ascontiguousarray(robot.universal_cone_axes),
        float(robot.universal_cone_half_angle),
        np.ascontiguousarray(robot.spherical_cone_axes),
        float(robot.spherical_cone_half_angle),
    )
    if robot.architecture != "6-RUS":  # no twist: the joint-box rule alone (joint_windows_twist_bounds)
        run_rows(
            _kernels(robot).boundary_constants,
            (poses,),
            args,
            (index, status, sigma_b, wa, g, universal, spherical, joint),
        )
        return PoseConstants(index, sigma_b, wa, g, universal, spherical, joint), status, np.full((n, 4), np.nan)
    outs = (index, status, sigma_b, wa, g, universal, spherical, joint, twist)
    run_rows(boundary_constants_kernel, (poses, rates, accels), args, outs, min_rows=COSTLY_ROWS)  # empty rates: empty
    return PoseConstants(index, sigma_b, wa, g, universal, spherical, joint), status, twist


def _geometry(robot: Robot) -> tuple[FloatArray, ...]:
    """|c_i| [m], a_i [m], l_i [m], each (6,); |c_i| alone on a 6-UPS robot."""
    if robot.architecture == "6-UPS":
        return (np.ascontiguousarray(np.linalg.norm(robot.geometry.platform_joints, axis=1)),)
    if isinstance(robot.geometry, PusGeometry):  # a slider moves exactly |dq|: a_i = 1
        pus = robot.geometry
        return (
            np.ascontiguousarray(np.linalg.norm(pus.platform_joints, axis=1)),
            np.ones(6),
            np.ascontiguousarray(pus.rod_lengths, dtype=np.float64),
        )
    g = robot.hexa
    return (
        np.ascontiguousarray(np.linalg.norm(g.platform_joints, axis=1)),
        np.ascontiguousarray(g.arm_lengths, dtype=np.float64),
        np.ascontiguousarray(g.rod_lengths, dtype=np.float64),
    )


def _ends(base: PoseConstants) -> tuple[NDArray[np.generic], ...]:
    return tuple(
        np.ascontiguousarray(x, dtype=np.float64)
        for x in (
            base.index,
            base.sigma_b,
            base.wa_norm,
            base.conditioning,
            base.universal_margin,
            base.spherical_margin,
        )
    )


def joint_period_bounds(
    robot: Robot, start: PoseConstants, end: PoseConstants, travel_start: FloatArray, travel_end: FloatArray, mode: int
) -> tuple[FloatArray, FloatArray]:
    """Proven lower bounds over N periods of joint motion (stops): of I [m] and of the smallest
    passive-cone margin [rad], (N,) each; -inf where not proven.

    ``travel_start`` / ``travel_end`` (N, 6) [rad]: joint travel from each end (path lengths for
    ``PROPORTIONAL``, joint boxes for ``SINGLE_ENDED``).
    """
    n = start.index.shape[0]
    if not certifiable(robot):
        index, cone = _unproven(n, 2)
        return index, cone
    index, cone = np.empty(n), np.empty(n)
    rows: tuple[NDArray[np.generic], ...] = (
        *_ends(start),
        np.ascontiguousarray(travel_start),
        *_ends(end),
        np.ascontiguousarray(travel_end),
    )
    run_rows(_kernels(robot).joint_period, rows, (mode, *_geometry(robot)), (index, cone))
    return _fail_closed(index), _fail_closed(cone)


def joint_windows_bounds(
    robot: Robot, boundaries: PoseConstants, position: FloatArray, low: FloatArray, high: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """Proven lower bounds over N stops cut into K windows each: of I [m] and of the smallest
    passive-cone margin [rad] over all the windows of a stop, (N,) each; -inf where not proven.

    ``boundaries``: the constants at the N (K + 1) window boundaries, stop by stop;
    ``position`` (N, K+1, 6): the boundary displacements, ``low`` / ``high`` (N, K, 6): each
    window's exact excursion [rad]. Each window is bounded from each end alone with its joint
    box from that end (SINGLE_ENDED); the same as joint_period_bounds on every window, in one pass.
    """
    n, k1 = position.shape[0], position.shape[1]
    if not certifiable(robot):
        index, cone = _unproven(n, 2)
        return index, cone
    index, cone = np.empty(n), np.empty(n)

    def per_stop(x: NDArray[np.generic], shape: tuple[int, ...]) -> NDArray[np.generic]:
        return np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(shape))

    rows: tuple[NDArray[np.generic], ...] = (
        per_stop(boundaries.index, (n, k1)),
        per_stop(boundaries.sigma_b, (n, k1)),
        per_stop(boundaries.wa_norm, (n, k1)),
        per_stop(boundaries.conditioning, (n, k1, 6)),
        per_stop(boundaries.universal_margin, (n, k1, 6)),
        per_stop(boundaries.spherical_margin, (n, k1, 6)),
        np.ascontiguousarray(position, dtype=np.float64),
        np.ascontiguousarray(low, dtype=np.float64),
        np.ascontiguousarray(high, dtype=np.float64),
    )
    run_rows(_kernels(robot).joint_windows, rows, _geometry(robot), (index, cone))
    return _fail_closed(index), _fail_closed(cone)


def joint_windows_twist_bounds(
    robot: Robot,
    boundaries: PoseConstants,
    twist: FloatArray,
    velocity: FloatArray,
    position: FloatArray,
    low: FloatArray,
    high: FloatArray,
    durations: FloatArray,
    acceleration: FloatArray,
    jerk: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """joint_windows_bounds with the direction-aware drop as well (the smaller drop per window end):
    ``twist`` (N (K + 1), 4) the twist norms at the boundaries (boundary_states), ``velocity``
    (N, K+1, 6) the joint rates there [rad/s], ``durations`` (N, K) the windows' lengths [s],
    ``acceleration`` (N, 6) a bound of each stop's |joint accelerations| [rad/s^2], ``jerk`` (6)
    a bound of its |jerks| [rad/s^3]. The direction-aware drop is proven for the Hexa (6-RUS); on
    other architectures this is joint_windows_bounds (the joint-box rule alone)."""
    if robot.architecture != "6-RUS":
        return joint_windows_bounds(robot, boundaries, position, low, high)
    n, k1 = position.shape[0], position.shape[1]
    index, cone = np.empty(n), np.empty(n)

    def per_stop(x: NDArray[np.generic], shape: tuple[int, ...]) -> NDArray[np.generic]:
        return np.ascontiguousarray(np.asarray(x, dtype=np.float64).reshape(shape))

    rows: tuple[NDArray[np.generic], ...] = (
        per_stop(boundaries.index, (n, k1)),
        per_stop(boundaries.sigma_b, (n, k1)),
        per_stop(boundaries.wa_norm, (n, k1)),
        per_stop(boundaries.conditioning, (n, k1, 6)),
        per_stop(boundaries.universal_margin, (n, k1, 6)),
        per_stop(boundaries.spherical_margin, (n, k1, 6)),
        per_stop(twist, (n, k1, 4)),
        per_stop(velocity, (n, k1, 6)),
        per_stop(position, (n, k1, 6)),
        per_stop(low, (n, k1 - 1, 6)),
        per_stop(high, (n, k1 - 1, 6)),
        per_stop(durations, (n, k1 - 1)),
        per_stop(acceleration, (n, 6)),
    )
    jerks = np.ascontiguousarray(jerk, dtype=np.float64)
    run_rows(joint_windows_twist_kernel, rows, (jerks, *_geometry(robot)), (index, cone))
    return _fail_closed(index), _fail_closed(cone)


def node_windows_bounds(
    robot: Robot,
    boundaries: PoseConstants,
    twist: FloatArray,
    velocity: FloatArray,
    position: FloatArray,
    time: FloatArray,
    left: NDArray[np.intp],
    right: NDArray[np.intp],
    stop: NDArray[np.intp],
    low: FloatArray,
    high: FloatArray,
    acceleration: FloatArray,
    jerk: FloatArray,
    wanted: FloatArray | None = None,
) -> tuple[FloatArray, FloatArray]:
    """joint_windows_twist_bounds per window, the windows given by their end boundaries: window
    w runs from boundary ``left[w]`` to ``right[w]`` (W,) of stop ``stop[w]``, with its excursion
    ``low``, ``high`` (W, 6) [rad]. Per boundary (B of them): ``boundaries``, ``twist`` (B, 4),
    ``velocity`` (B, 6) [rad/s], ``position`` (B, 6) [rad], ``time`` (B,) [s]; per stop
    ``acceleration`` (N, 6) [rad/s^2]; ``jerk`` (6) [rad/s^3]. Returns each window's bounds of I
    [m] and of the smallest cone margin [rad], (W,) each; -inf where not proven.

    ``wanted`` (W,) [m], optional: a window whose two halves (each from its own end) prove
    I >= wanted and its cone margins >= 0 gets their bound (at most the full rule's, still proven;
    the whole-window drops are not computed). None: the full rule everywhere."""
    w = left.shape[0]
    if robot.architecture != "6-RUS":  # one window per stop through the joint-box rule
        ends = np.stack([left, right], axis=1).ravel()
        return joint_windows_twist_bounds(
            robot,
            boundaries.subset(ends),
            twist[ends],
            velocity[ends].reshape(w, 2, 6),
            position[ends].reshape(w, 2, 6),
            low.reshape(w, 1, 6),
            high.reshape(w, 1, 6),
            (time[right] - time[left]).reshape(w, 1),
            acceleration[stop],
            jerk,
        )
    index, cone = np.empty(w), np.empty(w)
    enough = np.full(w, np.inf) if wanted is None else np.asarray(wanted, dtype=np.float64)
    rows: tuple[NDArray[np.generic], ...] = tuple(
        np.ascontiguousarray(x) for x in (left, right, stop, low, high, enough)
    )
    nodes = tuple(
        np.ascontiguousarray(x, dtype=np.float64)
        for x in (
            boundaries.index,
            boundaries.sigma_b,
            boundaries.wa_norm,
            boundaries.conditioning,
            boundaries.universal_margin,
            boundaries.spherical_margin,
            twist,
            velocity,
            position,
            time,
            acceleration,
            jerk,
        )
    )
    run_rows(node_windows_twist_kernel, rows, (*nodes, *_geometry(robot)), (index, cone), min_rows=COSTLY_ROWS)
    return _fail_closed(index), _fail_closed(cone)


def pose_period_bounds(
    robot: Robot,
    start: PoseConstants,
    end: PoseConstants,
    length_x: FloatArray,
    length_rot: FloatArray,
    mode: NDArray[np.int8],
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Proven lower bounds over N periods of the programmed path, whose pose travels at most
    ``length_x`` [m] and ``length_rot`` [rad]: of I [m], the smallest cone margin and the
    smallest joint margin [rad], (N,) each; -inf where not proven."""
    n = start.index.shape[0]
    if not certifiable(robot):
        index, cone, joint = _unproven(n, 3)
        return index, cone, joint
    index, cone, joint = np.empty(n), np.empty(n), np.empty(n)
    rows: tuple[NDArray[np.generic], ...] = (
        *_ends(start),
        np.ascontiguousarray(start.joint_margin, dtype=np.float64),
        *_ends(end),
        np.ascontiguousarray(end.joint_margin, dtype=np.float64),
        np.ascontiguousarray(length_x, dtype=np.float64),
        np.ascontiguousarray(length_rot, dtype=np.float64),
        np.ascontiguousarray(mode, dtype=np.int8),
    )
    run_rows(_kernels(robot).pose_period, rows, _geometry(robot), (index, cone, joint))
    return _fail_closed(index), _fail_closed(cone), _fail_closed(joint)


def _fail_closed(x: FloatArray) -> FloatArray:
    return np.where(np.isnan(x), -np.inf, x)
