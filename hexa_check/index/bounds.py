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

Every function is vectorised over N poses; ``inf`` drops mean "not proven" (fail closed).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics.bounds_kernel import neighbourhood_kernel
from hexa_check.kinematics.poses import as_pose_array
from hexa_check.kinematics.threads import run_rows
from hexa_check.robot.model import Robot

FloatArray = NDArray[np.float64]

CONDITIONING_FLOOR = 1e-3  #: a leg counts as proven regular while g_i stays above this
BALL_ITERATIONS = 8  #: fixed-point steps on the platform's position and rotation lengths (stops)
BALL_SLACK = 1.05  #: the radius checked is the fixed point times this


@dataclass(frozen=True)
class PoseConstants:
    """What the bounds need at N base poses (SI)."""

    index: FloatArray  #: I (N,) [m]
    sigma_b: FloatArray  #: sqrt(lambda_min(C)) (N,)
    wa_norm: FloatArray  #: |W_a|_F (N,) [m]
    conditioning: FloatArray  #: g_i (N, 6)
    universal_margin: FloatArray  #: cone half angle minus the rod's angle (N, 6) [rad]
    spherical_margin: FloatArray  #: (N, 6) [rad]
    joint_margin: FloatArray  #: distance to the nearer active limit (N, 6) [rad]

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


@dataclass(frozen=True)
class Drops:
    """Largest change over a neighbourhood of each base pose (inf: not proven)."""

    index: FloatArray  #: largest fall of I (N,) [m]
    universal: FloatArray  #: largest fall of the universal-cone margin (N, 6) [rad]
    spherical: FloatArray  #: (N, 6) [rad]
    joints: FloatArray  #: largest joint travel (N, 6) [rad]


def pose_constants(robot: Robot, poses: FloatArray, index: FloatArray, limits: object) -> PoseConstants:
    """Base-pose constants at ``poses`` (N, 6), with I [m] and the LegLimits already computed there."""
    poses = as_pose_array(poses)
    n = poses.shape[0]
    sigma_b, wa, g = np.empty(n), np.empty(n), np.empty((n, 6))
    run_rows(neighbourhood_kernel, (poses,), robot.geometry, (sigma_b, wa, g))
    universal = robot.universal_cone_half_angle - limits.universal_angle  # type: ignore[attr-defined]
    spherical = robot.spherical_cone_half_angle - limits.spherical_angle  # type: ignore[attr-defined]
    return PoseConstants(index, sigma_b, wa, g, universal, spherical, limits.joint_margin)  # type: ignore[attr-defined]


def _geometry(robot: Robot) -> tuple[FloatArray, FloatArray, FloatArray]:
    g = robot.geometry
    return np.linalg.norm(g.platform_joints, axis=1), g.arm_lengths, g.rod_lengths


def _rod_turn(chord: FloatArray) -> FloatArray:
    """Angle [rad] between two unit vectors at distance ``chord`` (at most pi)."""
    return 2.0 * np.arcsin(np.minimum(chord / 2.0, 1.0))


def _drops(
    robot: Robot, base: PoseConstants, length_x: FloatArray, length_rot: FloatArray, length_q: FloatArray
) -> Drops:
    """Drops over every pose reachable along paths of these lengths: position [m], rotation [rad], joints (N, 6) [rad]."""
    c_norm, a, l = _geometry(robot)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        dC = length_x[:, None] + c_norm * length_rot[:, None]
        ds = (dC + a * length_q) / l
        dm = c_norm * (length_rot[:, None] + ds)
        ea = np.sqrt((dm * dm).sum(axis=1))
        eb = np.sqrt((ds * ds).sum(axis=1))
        room = base.sigma_b - eb
        v_max = (base.wa_norm + ea) / room
        ok = (room > 0) & (base.conditioning - ds - length_q > CONDITIONING_FLOOR).all(axis=1)
        index = np.where(ok, ea + eb * v_max, np.inf)
        turn = _rod_turn(ds)
        universal = np.where(ok[:, None], turn + length_q, np.inf)
        spherical = np.where(ok[:, None], turn + length_rot[:, None], np.inf)
        joints = np.where(ok[:, None], length_q, np.inf)
    return Drops(_nan_to_inf(index), _nan_to_inf(universal), _nan_to_inf(spherical), _nan_to_inf(joints))


def _nan_to_inf(x: FloatArray) -> FloatArray:
    return np.where(np.isnan(x), np.inf, x)


def drops_along_poses(robot: Robot, base: PoseConstants, length_x: FloatArray, length_rot: FloatArray) -> Drops:
    """Drops along a pose path from each base pose: position length [m] and rotation length [rad], (N,).

    The joint travel comes from |dq_i| <= |dC_i| / (a_i g_i) with g_i's floor proven by a
    fixed point (half of g_i at the base, else a quarter).
    """
    c_norm, a, l = _geometry(robot)
    dC = length_x[:, None] + c_norm * length_rot[:, None]
    length_q = np.full(dC.shape, np.inf)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for share in (0.5, 0.25):
            floor = share * base.conditioning
            trial = dC / (a * floor)
            ds = (dC + a * trial) / l
            holds = (base.conditioning - ds - trial >= floor) & (floor > 0)
            length_q = np.where(np.isinf(length_q) & holds, trial, length_q)
    return _drops(robot, base, length_x, length_rot, length_q)


def drops_along_joints(robot: Robot, base: PoseConstants, length_q: FloatArray) -> Drops:
    """Drops along a joint path from each base pose: each joint's travel (N, 6) [rad].

    The platform follows the joints (W t = J qdot, |J_ii| <= a_i): while I >= I_lo, sigma_b >=
    sigma_lo and |W_a| <= wa_hi hold, |omega| <= |J qdot| / I_lo and |v| <= (|J qdot| + wa_hi
    |omega|) / sigma_lo, so the rotation and position lengths are at most R / I_lo and
    (R + wa_hi Phi) / sigma_lo with R = |a * length_q| (Minkowski). A fixed point on (X, Phi)
    proves the hypotheses (continuation). Also valid for a joint displacement box (every joint
    state within ``length_q`` of the base, the path anywhere in it): the platform pose is then the
    lift of the straight joint segment from the base, by homotopy over the convex box (README).
    """
    _, a, _ = _geometry(robot)
    drive = np.sqrt(((a * length_q) ** 2).sum(axis=1))  # R [m]
    n = drive.size
    rot, pos = np.zeros(n), np.zeros(n)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        for _ in range(BALL_ITERATIONS):
            rot, pos = _ball_step(robot, base, drive, rot, pos, length_q)
        rot, pos = rot * BALL_SLACK, pos * BALL_SLACK
        rot_new, pos_new = _ball_step(robot, base, drive, rot, pos, length_q)
        ok = (rot_new <= rot) & (pos_new <= pos) & (rot >= 0) & (pos >= 0)
    rot, pos = np.where(ok, rot, np.inf), np.where(ok, pos, np.inf)
    return _drops(robot, base, pos, rot, np.where(ok[:, None], length_q, np.inf))


def _ball_step(
    robot: Robot, base: PoseConstants, drive: FloatArray, rot: FloatArray, pos: FloatArray, length_q: FloatArray
) -> tuple[FloatArray, FloatArray]:
    """One fixed-point step: the rotation [rad] and position [m] lengths the hypothesis (rot, pos) implies."""
    c_norm, a, l = _geometry(robot)
    dC = pos[:, None] + c_norm * rot[:, None]
    ds = (dC + a * length_q) / l
    dm = c_norm * (rot[:, None] + ds)
    ea = np.sqrt((dm * dm).sum(axis=1))
    eb = np.sqrt((ds * ds).sum(axis=1))
    room = base.sigma_b - eb
    index_lo = base.index - (ea + eb * (base.wa_norm + ea) / room)
    bad = ~((room > 0) & (index_lo > 0))
    rot_new = drive / index_lo
    pos_new = (drive + (base.wa_norm + ea) * rot_new) / room
    return np.where(bad, np.inf, rot_new), np.where(bad, np.inf, pos_new)


def period_minimum(v0: FloatArray, v1: FloatArray, k0: FloatArray, k1: FloatArray) -> FloatArray:
    """Proven lower bound over a period of a quantity with end values v0, v1 that falls at most
    k0 (k1) over the whole period from its start (end), linearly along the path's length.

    min over lambda in [0, 1] of max(v0 - lambda k0, v1 - (1 - lambda) k1); -inf when not proven.
    """
    with np.errstate(invalid="ignore", divide="ignore"):
        total = k0 + k1
        lam = np.clip(np.where(total > 0, (v0 - v1 + k1) / total, 0.5), 0.0, 1.0)
        out = np.maximum(v0 - lam * k0, v1 - (1.0 - lam) * k1)
    finite = np.isfinite(v0) & np.isfinite(v1) & np.isfinite(k0) & np.isfinite(k1)
    return np.where(finite, np.minimum(out, np.minimum(v0, v1)), -np.inf)
