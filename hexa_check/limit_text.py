"""What exactly fails at a pose, in words a finding can carry: which leg, which joint, which limit.

- :func:`worst_excess`: the largest excursion beyond an active joint's range or a passive
  joint's cone (universal, spherical) over some poses, with its value and limit;
- :func:`reach_text`: which legs cannot close at a pose (|K| > sqrt(P^2 + Q^2), docs/domain.md "Leg
  inverse kinematics") or sit on a leg singularity. ``inspect`` reads the same quantities.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from hexa_check.kinematics import kernels
from hexa_check.kinematics.inverse import LegLimits
from hexa_check.robot.model import PusGeometry, Robot, UpsGeometry

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class LimitExcess:
    """One joint beyond its limit: at which of the poses, which leg and joint, by how much (SI)."""

    row: int  #: index into the poses examined
    leg: int  #: 0-based
    joint: str  #: "active", "universal" or "spherical"
    value_rad: float  #: the joint angle (active) or the rod's angle from the cone axis (passive)
    limit_rad: float  #: the range end passed (active) or the cone's half-angle (passive)
    excess_rad: float  #: how far beyond, > 0
    prismatic: bool = False  #: the active joint is a leg length [m] (6-UPS): its values are metres
    slider: bool = False  #: ... a slider's position on its rail [m] (6-PUS)

    def text(self, leg: bool = True) -> str:
        """E.g. "leg 5 active joint at 101.23 deg (limit 100 deg, 1.23 deg beyond)" (``leg``: name it);
        on a 6-UPS robot "leg 5 length 1101.20 mm (stroke end 1100 mm, 1.20 mm beyond)", on a 6-PUS
        robot "leg 1 slider at 450.12 mm (rail end 450 mm, 0.12 mm beyond)"."""
        who = f"leg {self.leg + 1} " if leg else ""
        if self.joint == "active" and self.prismatic:
            value, limit, excess = 1e3 * np.array([self.value_rad, self.limit_rad, self.excess_rad])
            if self.slider:
                return f"{who}slider at {value:.2f} mm (rail end {limit:.5g} mm, {excess:.2f} mm beyond)"
            return f"{who}length {value:.2f} mm (stroke end {limit:.5g} mm, {excess:.2f} mm beyond)"
        value, limit, excess = np.degrees([self.value_rad, self.limit_rad, self.excess_rad])
        if self.joint == "active":
            return f"{who}active joint at {value:.2f} deg (limit {limit:.4g} deg, {excess:.2f} deg beyond)"
        return (
            f"{who}{self.joint} joint {value:.2f} deg from its cone axis "
            f"({limit:.4g} deg cone, {excess:.2f} deg outside)"
        )


def worst_excess(robot: Robot, limits: LegLimits, rows: NDArray[np.intp] | None = None) -> LimitExcess | None:
    """The largest excursion beyond any joint limit over ``rows`` of ``limits`` (all rows: None);
    None when every examined, reachable pose is within its limits."""
    picked = np.arange(limits.joints.shape[0]) if rows is None else np.asarray(rows, dtype=np.intp)
    if picked.size == 0:
        return None
    lo, hi = robot.joint_limits[:, 0], robot.joint_limits[:, 1]
    q = limits.joints[picked]
    universal = limits.universal_angle[picked] - robot.universal_cone_half_angle
    spherical = limits.spherical_angle[picked] - robot.spherical_cone_half_angle
    active = np.maximum(lo - q, q - hi)
    excess = np.stack([active, universal, spherical])  # (3, R, 6), > 0 outside
    excess = np.where(np.isfinite(excess), excess, -np.inf)
    which, row, leg = np.unravel_index(int(np.argmax(excess)), excess.shape)
    amount = float(excess[which, row, leg])
    if not amount > 0:
        return None
    k = int(picked[row])
    if which == 0:
        angle = float(q[row, leg])
        bound = float(lo[leg] if angle < lo[leg] else hi[leg])
        slider = isinstance(robot.geometry, PusGeometry)
        return LimitExcess(k, int(leg), "active", angle, bound, amount, prismatic=robot.prismatic, slider=slider)
    name = "universal" if which == 1 else "spherical"
    half = robot.universal_cone_half_angle if which == 1 else robot.spherical_cone_half_angle
    return LimitExcess(k, int(leg), name, amount + half, half, amount)


def reach_text(robot: Robot, pose: FloatArray, status: int) -> str:
    """Why a pose of index ``status`` (kernels.STATUS_*) is out of reach: the legs that cannot
    close (|K| > sqrt(P^2 + Q^2)) or sit on a leg singularity, or a pose that is not finite."""
    from hexa_check.kinematics.rotation import rpy_to_matrix

    if status == kernels.STATUS_NOT_FINITE or not np.all(np.isfinite(pose)):
        return "the pose is not finite"
    if isinstance(robot.geometry, PusGeometry):  # (d.u)^2 - |d|^2 + l^2 < 0: the rod cannot reach the rail
        pus = robot.geometry
        d = pose[:3] + pus.platform_joints @ rpy_to_matrix(pose[3:]).T - pus.rail_points
        du = np.einsum("ij,ij->i", d, pus.rail_directions)
        disc = (du**2 - np.einsum("ij,ij->i", d, d)) / pus.rod_lengths**2 + 1.0
        if status == kernels.STATUS_LEG_SINGULAR:
            legs = np.flatnonzero(disc <= 1e3 * kernels.LEG_SINGULAR_MARGIN)
            return f"{_legs(legs, 'a leg')} on a leg (inverse) singularity (rod perpendicular to its rail)"
        return f"{_legs(np.flatnonzero(~(disc >= 0.0)), 'a leg')} cannot close"
    if isinstance(robot.geometry, UpsGeometry):  # closes at any length but zero (ups_kernels.MIN_LEG_LENGTH_M)
        ups = robot.geometry
        d = pose[:3] + ups.platform_joints @ rpy_to_matrix(pose[3:]).T - ups.base_joints
        return f"{_legs(np.flatnonzero(~(np.linalg.norm(d, axis=1) > 1e-9)), 'a leg')} has zero length"
    g = robot.hexa
    d = pose[:3] + g.platform_joints @ rpy_to_matrix(pose[3:]).T - g.base_joints
    P = 2.0 * g.arm_lengths * np.einsum("ij,ij->i", d, g.arm_zero)
    Q = 2.0 * g.arm_lengths * np.einsum("ij,ij->i", d, g.arm_normal)
    K = np.einsum("ij,ij->i", d, d) + g.arm_lengths**2 - g.rod_lengths**2
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio = np.abs(K) / np.hypot(P, Q)
    if status == kernels.STATUS_LEG_SINGULAR:
        legs = np.flatnonzero(np.abs(1.0 - ratio) < 1e3 * kernels.LEG_SINGULAR_MARGIN)
        return f"{_legs(legs, 'a leg')} on a leg (inverse) singularity"
    return f"{_legs(np.flatnonzero(~(ratio <= 1.0)), 'a leg')} cannot close"


def _legs(legs: NDArray[np.intp], fallback: str) -> str:
    if legs.size == 0:
        return fallback
    return f"leg{'s' if legs.size > 1 else ''} {', '.join(str(int(i) + 1) for i in legs)}"
